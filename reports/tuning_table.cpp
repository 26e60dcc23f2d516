#include "reports/tuning_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/text_file.hpp"
#include "reports/budget_front.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

}  // namespace

double json_number_or_nan(const Json& value) {
  return value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

TableCell json_number_cell(const Json& value) {
  const double v = json_number_or_nan(value);
  return std::isnan(v) ? TableCell{"-"} : TableCell{round_for_table(v), v, false};
}

bool is_tuning_result(const Json& document) {
  return document.is_object() && document.contains("schema_version") &&
         document.contains("sections") && document.contains("suite");
}

std::optional<Json> load_tuning_result(const std::filesystem::path& file) {
  Json document = Json::parse(read_text_file(file, FileKind::kReport), nullptr, false);
  if (document.is_discarded() || !is_tuning_result(document)) return std::nullopt;
  return document;
}

ComparisonTable tuning_comparison_table(const Json& section) {
  ComparisonTable table;
  table.columns = {{"controller", "", false},
                   {"gains", "", false},
                   {"feasible", "", false},
                   {"train objective", "", true},
                   {"test objective", "", true}};
  for (const auto& b : section.at("budget")) {
    // A budget per joint bounds each joint's value over its limit: its excess is a fraction.
    const std::string name =
        b.at("metric").get<std::string>() + (b.contains("at_most_per_joint") ? "/limit" : "");
    table.columns.push_back({fmt::format("test cases over {}", name), "", false});
    table.columns.push_back({fmt::format("worst excess of {}", name), "", true});
  }
  const Json& controllers = section.at("controllers");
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
          is_tuned ? json_number_cell(controller.at("training").at("objective")) : TableCell{""},
          json_number_cell(test.at("objective"))};
      for (const auto& b : test.at("budget")) {
        row.push_back({fmt::format("{}/{}", b.at("cases_over").get<long long>(),
                                   test.at("cases").get<long long>())});
        row.push_back(json_number_cell(b.at("worst_excess")));
      }
      for (const auto& entry : test.at("metrics")) {
        TableCell cell = json_number_cell(entry.at("mean"));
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

std::string render_tuning_tables(const Json& tuned, TableFormat format,
                                 const std::string& section_id) {
  const Json& sections = tuned.at("sections");
  std::vector<std::string> ids;
  for (const auto& section : sections) ids.push_back(section.at("id").get<std::string>());
  const std::vector<std::string> fronts = budget_front_ids(tuned);
  std::vector<std::string> allowed = fronts;  // what --section may name
  allowed.insert(allowed.end(), ids.begin(), ids.end());
  if (!section_id.empty()) {
    for (const auto& section : sections) {
      if (section.at("id") == section_id) {
        return render_table(tuning_comparison_table(section), format);
      }
    }
    if (std::find(fronts.begin(), fronts.end(), section_id) != fronts.end()) {
      return render_table(budget_front_table(tuned, section_id), format);
    }
    throw InputError("", "--section",
                     fmt::format("no section or front '{}' in the tuning; allowed: {}", section_id,
                                 fmt::join(allowed, ", ")));
  }
  if (sections.size() == 1) return render_table(tuning_comparison_table(sections[0]), format);
  if (format == TableFormat::kCsv || format == TableFormat::kJson) {
    throw InputError(
        "", "--section",
        fmt::format("the tuning has {} sections, and a {} file holds one table; "
                    "allowed: --section with one of {}",
                    sections.size(), name_of(kTableFormatNames, format), fmt::join(allowed, ", ")));
  }
  std::string out;
  // A front's table first: the curve its points make, then each point's own comparison.
  for (const auto& front : fronts) {
    if (format == TableFormat::kMarkdown) {
      out += fmt::format("#### Front `{}`\n\n", front);
    } else if (format == TableFormat::kHtml) {
      out += fmt::format("<h3>Front <code>{}</code></h3>\n", html_escape(front));
    } else {
      out += fmt::format("% front {}\n", front);
    }
    out += render_table(budget_front_table(tuned, front), format) + "\n";
  }
  for (const auto& section : sections) {
    const std::string id = section.at("id").get<std::string>();
    const std::string description = section.value("description", std::string());
    if (format == TableFormat::kMarkdown) {
      out += fmt::format("#### Section `{}`\n\n{}", id,
                         description.empty() ? std::string() : description + "\n\n");
    } else if (format == TableFormat::kHtml) {
      out += fmt::format(
          "<h3>Section <code>{}</code></h3>\n{}", html_escape(id),
          description.empty() ? std::string() : "<p>" + html_escape(description) + "</p>\n");
    } else {
      out += fmt::format("% section {}\n", id);
    }
    out += render_table(tuning_comparison_table(section), format);
    if (&section != &sections.back()) out += "\n";
  }
  return out;
}

}  // namespace ctrlbench
