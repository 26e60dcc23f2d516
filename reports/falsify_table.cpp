#include "reports/falsify_table.hpp"

#include <fmt/format.h>

#include "reports/table_formats.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

TableCell number_cell(const Json& value) {
  if (!value.is_number()) return {"-"};
  return {round_for_table(value.get<double>()), value.get<double>()};
}

TableCell text_cell(const Json& value) {
  return {value.is_string() ? value.get<std::string>() : std::string("-")};
}

}  // namespace

ComparisonTable falsify_table(const Json& section) {
  ComparisonTable table;
  table.columns = {{"run", "", false},           {"requirement", "", false},
                   {"violated", "", false},      {"search found", "", false},
                   {"worst margin", "", true},   {"value", "", true},
                   {"bound", "", true},          {"found by", "", false},
                   {"random found", "", false},  {"random worst margin", "", true},
                   {"counterexample", "", false}};
  for (const auto& job : section.at("jobs")) {
    const Json worst = job.value("worst", Json::object());
    const Json random = job.value("random", Json::object());
    table.rows.push_back(
        {text_cell(job.value("run", Json())),
         text_cell(job.value("requirement", Json())),
         {job.value("violated", false) ? "yes" : "no"},
         text_cell(job.value("success", Json())),
         number_cell(worst.value("margin", Json())),
         number_cell(worst.value("value", Json())),
         number_cell(worst.value("bound", Json())),
         text_cell(worst.value("found_by", Json())),
         text_cell(random.value("success", Json())),
         number_cell(random.value("worst", Json::object()).value("margin", Json())),
         text_cell(worst.value("counterexample", Json()))});
  }
  table.legend =
      "margin: (bound - value) / bound, negative when broken; search found and random found: the "
      "replicates (seeds) that found a violation, with the same number of runs each";
  return table;
}

std::string falsify_tables_markdown(const Json& falsified) {
  std::string out;
  for (const auto& section : falsified.at("sections")) {
    out += fmt::format("## {}\n\n", section.value("id", std::string()));
    out += render_table(falsify_table(section), TableFormat::kMarkdown) + "\n";
  }
  return out;
}

}  // namespace ctrlbench
