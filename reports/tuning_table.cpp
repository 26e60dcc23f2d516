#include "reports/tuning_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "reports/budget_front.hpp"
#include "reports/table_formats.hpp"
#include "tuning/tuned_document.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// A number in running text: its shortest form ("0.5", "1e-05", "200").
std::string compact(double value) { return fmt::format("{:g}", value); }

/// "mean itae [rad s^2]" for one term, "0.5 mean itae + 1 max peak_torque" for several: what
/// the objective columns hold.
std::string objective_name(const Json& section) {
  const Json& terms = section.at("objective");
  if (terms.size() == 1) {
    const std::string metric = terms[0].at("metric").get<std::string>();
    const std::string unit = metric_column(metric, "objective").unit;
    return fmt::format("{} {}{}", terms[0].at("aggregate").get<std::string>(), metric,
                       unit.empty() ? std::string() : " [" + unit + "]");
  }
  std::vector<std::string> parts;
  for (const auto& term : terms) {
    parts.push_back(fmt::format("{} {} {}", compact(term.at("weight").get<double>()),
                                term.at("aggregate").get<std::string>(),
                                term.at("metric").get<std::string>()));
  }
  return fmt::format("{}", fmt::join(parts, " + "));
}

/// The gains column: "tuned", with the parameters that ended on a bound of their range, and
/// whether the replicates disagreed.
std::string gains_text(const Json& controller) {
  std::string text = "tuned";
  const Json& at_bound = controller.value("at_bound", Json::array());
  if (!at_bound.empty()) {
    text += fmt::format("; at bound: {}, widen the range", fmt::join(at_bound, ", "));
  }
  if (controller.value("converged", Json()) == false) {
    const Json& spread = controller.value("replicate_spread", Json());
    text += spread.is_number()
                ? fmt::format("; not converged: {} replicates' test objectives {:.3g} % apart",
                              controller.value("replicates", Json::array()).size(),
                              100.0 * spread.get<double>())
                : std::string("; not converged: a replicate failed on the test cases");
  }
  return text;
}

/// "16 training cases (sweep train, seed 1; initial_state.q uniform [-0.5, 0.5] added, ...)".
std::string cases_text(const Json& cases, const char* role) {
  std::vector<std::string> axes;
  const Json random = cases.value("random", Json::array());
  for (const auto& axis : random) {
    const std::string how = axis.value("apply", "") == "scale" ? "scaling" : "added";
    if (axis.contains("low") && axis.contains("high")) {
      axes.push_back(fmt::format("{} {} [{}, {}] {}", axis.at("path").get<std::string>(),
                                 axis.at("distribution").get<std::string>(),
                                 compact(axis.at("low").get<double>()),
                                 compact(axis.at("high").get<double>()), how));
    } else if (axis.contains("mean") && axis.contains("std")) {
      axes.push_back(fmt::format(
          "{} normal (mean {}, std {}) {}", axis.at("path").get<std::string>(),
          compact(axis.at("mean").get<double>()), compact(axis.at("std").get<double>()), how));
    } else {
      axes.push_back(fmt::format("{} {}", axis.at("path").get<std::string>(),
                                 axis.at("distribution").get<std::string>()));
    }
  }
  const Json& seed = cases.value("seed", Json());
  return fmt::format("{} {} cases (sweep {}{}{}{})", cases.value("cases", 0), role,
                     cases.value("sweep", ""), seed.is_null() ? "" : ", seed " + seed.dump(),
                     axes.empty() ? "" : "; ", fmt::join(axes, ", "));
}

}  // namespace

std::vector<std::string> tuning_statement(const Json& section) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("Cases per controller: {}; {}.",
                              cases_text(section.at("training"), "training"),
                              cases_text(section.at("test"), "test")));
  std::vector<std::string> budgets;
  for (const auto& b : section.at("budget")) {
    budgets.push_back(
        b.contains("at_most_per_joint")
            ? fmt::format("{} {} <= [{}] per joint", b.at("aggregate").get<std::string>(),
                          b.at("metric").get<std::string>(),
                          fmt::join(b.at("at_most_per_joint").get<std::vector<double>>(), ", "))
            : fmt::format("{} {} <= {}", b.at("aggregate").get<std::string>(),
                          b.at("metric").get<std::string>(),
                          compact(b.at("at_most").get<double>())));
  }
  lines.push_back(fmt::format(
      "Objective (minimised): {}. Budget on the training cases: {}.", objective_name(section),
      budgets.empty() ? "none" : fmt::format("{}", fmt::join(budgets, "; "))));
  std::vector<std::string> ranges;
  const Json search = section.value("search", Json::object());
  for (const auto& [type, free] : search.items()) {
    std::vector<std::string> parameters;
    for (const auto& p : free) {
      parameters.push_back(fmt::format(
          "{} [{}, {}]{}", p.at("name").get<std::string>(), compact(p.at("low").get<double>()),
          compact(p.at("high").get<double>()), p.at("scale") == "log" ? " log" : ""));
    }
    ranges.push_back(fmt::format("{}: {}", type, fmt::join(parameters, ", ")));
  }
  if (!ranges.empty()) lines.push_back(fmt::format("Search ranges: {}.", fmt::join(ranges, "; ")));
  const Json& o = section.at("optimizer");
  if (section.contains("replicate_ranking")) {
    const Json& ranking = section.at("replicate_ranking");
    // Counts of a file: unsigned, so that the last seed of a huge one wraps rather than
    // overflowing a signed integer.
    const auto replicates = ranking.at("replicates").get<std::uint64_t>();
    const auto seed = o.at("seed").get<std::uint64_t>();
    lines.push_back(fmt::format(
        "Replicates: each controller tuned {} times (seeds {} to {}), the best feasible by "
        "training objective kept; replicates whose test objectives differ by more than {} % "
        "are marked not converged. The ranking by test objective is {} under every replicate{}.",
        replicates, seed, seed + replicates - 1,
        compact(100.0 * o.at("replicate_tolerance").get<double>()),
        ranking.at("same_ranking").get<bool>() ? "the same" : "not the same",
        ranking.at("same_ranking").get<bool>() ? "" : " (docs/tuning.md, Replicates)"));
  }
  lines.push_back(fmt::format(
      "Optimizer: {} {} + {} {} evaluations per controller{}, seed {}.",
      o.at("global").get<std::string>(), o.at("global_evaluations").get<std::uint64_t>(),
      o.at("local").get<std::string>(), o.at("local_evaluations").get<std::uint64_t>(),
      section.value("early_stopping", true) ? " (early stopping in the global stage)" : "",
      o.at("seed").dump()));
  return lines;
}

long long cases_held(const Json& test, const Json& budget) {
  // Counts as a file holds them (up to 2^64 - 1): none held when the others exceed the cases.
  const auto cases = test.at("cases").get<std::uint64_t>();
  const auto over = budget.at("cases_over").get<std::uint64_t>();
  const auto failed = test.value("failed_cases", std::uint64_t{0});
  if (over > cases || failed > cases - over) return 0;
  return static_cast<long long>(
      std::min<std::uint64_t>(cases - over - failed, std::numeric_limits<long long>::max()));
}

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
  // The reader of every document (depth and memory bounded); what is not JSON is for the
  // report's reader to refuse. Memory that would run out is an error here already.
  const std::string text = read_text_file(file, FileKind::kReport);
  Json document;
  try {
    document = parse_json_text(text, file.string());
  } catch (const InputError&) {
    return std::nullopt;
  }
  if (!is_tuning_result(document)) return std::nullopt;
  // A tuned.json: its version and shape are checked before any table looks inside.
  return checked_tuned_document(std::move(document), text, file);
}

ComparisonTable tuning_comparison_table(const Json& section) {
  ComparisonTable table;
  const std::string objective = objective_name(section);
  table.columns = {{"controller", "", false},
                   {"gains", "", false},
                   {"feasible on training cases", "", false},
                   {"train objective: " + objective, "", true},
                   {"test objective: " + objective, "", true},
                   {"failed test cases", "", false}};
  for (const auto& b : section.at("budget")) {
    // A budget per joint bounds each joint's value over its limit: its excess is a fraction.
    const std::string name =
        b.at("metric").get<std::string>() + (b.contains("at_most_per_joint") ? "/limit" : "");
    table.columns.push_back({fmt::format("{} held on test cases", name), "", false});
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
          {is_tuned ? gains_text(controller) : "default"},
          {is_tuned ? (controller.at("feasible").get<bool>() ? "yes" : "no") : ""},
          is_tuned ? json_number_cell(controller.at("training").at("objective")) : TableCell{""},
          json_number_cell(test.at("objective")),
          {fmt::format("{}/{}", test.at("failed_cases").get<std::uint64_t>(),
                       test.at("cases").get<std::uint64_t>())}};
      for (const auto& b : test.at("budget")) {
        row.push_back(
            {fmt::format("{}/{}", cases_held(test, b), test.at("cases").get<std::uint64_t>())});
        row.push_back(json_number_cell(b.at("worst_excess")));
      }
      for (const auto& entry : test.at("metrics")) {
        TableCell cell = json_number_cell(entry.at("mean"));
        if (entry.contains("settled")) {
          cell.text += fmt::format(" ({}/{})", entry.at("settled").get<std::uint64_t>(),
                                   entry.at("cases").get<std::uint64_t>());
        }
        row.push_back(std::move(cell));
      }
      table.rows.push_back(std::move(row));
      // A row whose test cases failed has its means over fewer cases: never the best.
      tuned_row.push_back(is_tuned && controller.at("feasible").get<bool>() &&
                          test.at("failed_cases").get<std::uint64_t>() == 0);
    }
  }
  // The best of each numeric column among the tuned rows that met the budget and finished every
  // test case: the comparison the table is for (the least violating gains of an infeasible
  // tuning are not a contender, nor a mean over the cases that did not fail).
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
  // A section's table, after the statement of what was tuned (Markdown and HTML).
  const auto with_statement = [&](const Json& section) {
    std::string text;
    for (const auto& line : tuning_statement(section)) {
      if (format == TableFormat::kMarkdown) text += line + "\n\n";
      if (format == TableFormat::kHtml) text += "<p>" + html_escape(line) + "</p>\n";
    }
    return text + render_table(tuning_comparison_table(section), format);
  };
  if (!section_id.empty()) {
    for (const auto& section : sections) {
      if (section.at("id") == section_id) return with_statement(section);
    }
    if (std::find(fronts.begin(), fronts.end(), section_id) != fronts.end()) {
      return render_table(budget_front_table(tuned, section_id), format);
    }
    throw InputError("", "--section",
                     fmt::format("no section or front '{}' in the tuning; allowed: {}", section_id,
                                 fmt::join(allowed, ", ")));
  }
  if (sections.size() == 1) return with_statement(sections[0]);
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
    out += with_statement(section);
    if (&section != &sections.back()) out += "\n";
  }
  return out;
}

}  // namespace ctrlbench
