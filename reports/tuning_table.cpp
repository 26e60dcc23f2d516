#include "reports/tuning_table.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/io/text_file.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

double number_of(const Json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

TableCell number_cell(const Json& value) {
  const double v = number_of(value);
  return std::isnan(v) ? TableCell{"-"} : TableCell{round_for_table(v), v, false};
}

}  // namespace

bool is_tuning_result(const Json& document) {
  return document.is_object() && document.contains("optimizer") &&
         document.contains("controllers") && document.contains("training");
}

std::optional<Json> load_tuning_result(const std::filesystem::path& file) {
  Json document = Json::parse(read_text_file(file, FileKind::kReport), nullptr, false);
  if (document.is_discarded() || !is_tuning_result(document)) return std::nullopt;
  return document;
}

ComparisonTable tuning_comparison_table(const Json& tuned) {
  ComparisonTable table;
  table.columns = {{"controller", "", false},
                   {"gains", "", false},
                   {"feasible", "", false},
                   {"train objective", "", true},
                   {"test objective", "", true}};
  const Json& budget = tuned.at("budget");
  for (const auto& b : budget) {
    table.columns.push_back(
        {fmt::format("test cases over {}", b.at("metric").get<std::string>()), "", false});
    table.columns.push_back(
        {fmt::format("worst excess of {}", b.at("metric").get<std::string>()), "", true});
  }
  const Json& controllers = tuned.at("controllers");
  if (controllers.empty()) return table;
  const Json& first_metrics = controllers.front().at("test").at("tuned").at("metrics");
  for (const auto& entry : first_metrics) {
    table.columns.push_back({"mean " + entry.at("label").get<std::string>(),
                             entry.at("unit").get<std::string>(), true});
  }
  std::vector<bool> tuned_row;  ///< per row: a tuned row of a feasible tuning
  for (const auto& controller : controllers) {
    for (const char* gains : {"tuned", "untuned"}) {
      const Json& test = controller.at("test").at(gains);
      const bool is_tuned = std::string(gains) == "tuned";
      std::vector<TableCell> row{
          {controller.at("type").get<std::string>()},
          {is_tuned ? "tuned" : "default"},
          {is_tuned ? (controller.at("feasible").get<bool>() ? "yes" : "no") : ""},
          is_tuned ? number_cell(controller.at("training").at("objective")) : TableCell{""},
          number_cell(test.at("objective"))};
      for (const auto& b : test.at("budget")) {
        row.push_back({fmt::format("{}/{}", b.at("cases_over").get<long long>(),
                                   test.at("cases").get<long long>())});
        row.push_back(number_cell(b.at("worst_excess")));
      }
      for (const auto& entry : test.at("metrics")) {
        TableCell cell = number_cell(entry.at("mean"));
        if (entry.contains("settled")) {
          cell.text += fmt::format(" ({}/{})", entry.at("settled").get<long long>(),
                                   entry.at("cases").get<long long>());
        }
        row.push_back(std::move(cell));
      }
      table.rows.push_back(std::move(row));
      tuned_row.push_back(is_tuned && controller.at("feasible").get<bool>());
    }
  }
  // The best of each numeric column among the tuned rows that met the budget: the comparison
  // the table is for (the least violating gains of an infeasible tuning are not a contender).
  // Every column here is better when lower.
  mark_best(table, std::vector<bool>(table.columns.size(), false), tuned_row);
  return table;
}

}  // namespace ctrlbench
