#include "reports/tuning_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "reports/budget_front.hpp"
#include "reports/table_formats.hpp"
#include "tuning/tuned_document.hpp"
#include "tuning/tuned_file.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// A number in running text: its shortest form ("0.5", "1e-05", "200").
std::string compact(double value) { return fmt::format("{:g}", value); }

/// "mean itae [rad s^2]" for one term, "0.5 mean itae + 1 max peak_torque" for several: what
/// the objective columns hold.
std::string objective_name(const TunedSection& section) {
  const auto& terms = section.objective;
  if (terms.size() == 1) {
    const std::string unit = metric_column(terms[0].metric, "objective").unit;
    return fmt::format("{} {}{}", terms[0].aggregate, terms[0].metric,
                       unit.empty() ? std::string() : " [" + unit + "]");
  }
  std::vector<std::string> parts;
  for (const auto& term : terms) {
    parts.push_back(fmt::format("{} {} {}", compact(term.weight), term.aggregate, term.metric));
  }
  return fmt::format("{}", fmt::join(parts, " + "));
}

/// The gains column: "tuned", with the parameters that ended on a bound of their range, and
/// whether the replicates disagreed.
std::string gains_text(const TunedController& controller) {
  std::string text = "tuned";
  if (!controller.at_bound.empty()) {
    text += fmt::format("; at bound: {}, widen the range", fmt::join(controller.at_bound, ", "));
  }
  if (controller.converged == false) {
    text += controller.replicate_spread
                ? fmt::format("; not converged: {} replicates' test objectives {:.3g} % apart",
                              controller.replicates.size(), 100.0 * *controller.replicate_spread)
                : std::string("; not converged: a replicate failed on the test cases");
  }
  return text;
}

/// "16 training cases (sweep train, seed 1; initial_state.q uniform [-0.5, 0.5] added, ...)".
std::string cases_text(const TunedCases& cases, const char* role) {
  std::vector<std::string> axes;
  for (const auto& axis : cases.random) {
    const std::string how = axis.apply == "scale" ? "scaling" : "added";
    if (axis.low && axis.high) {
      axes.push_back(fmt::format("{} {} [{}, {}] {}", axis.path, axis.distribution,
                                 compact(*axis.low), compact(*axis.high), how));
    } else if (axis.mean && axis.std) {
      axes.push_back(fmt::format("{} normal (mean {}, std {}) {}", axis.path, compact(*axis.mean),
                                 compact(*axis.std), how));
    } else {
      axes.push_back(fmt::format("{} {}", axis.path, axis.distribution));
    }
  }
  return fmt::format("{} {} cases (sweep {}{}{}{})", cases.cases, role, cases.sweep,
                     cases.seed ? fmt::format(", seed {}", *cases.seed) : std::string(),
                     axes.empty() ? "" : "; ", fmt::join(axes, ", "));
}

}  // namespace

std::vector<std::string> tuning_statement(const TunedSection& section) {
  std::vector<std::string> lines;
  if (!section.variant_of.empty()) {
    lines.push_back(
        fmt::format("A variant of section {}: its cases, tuned with other settings; "
                    "ctrlbench run applies these gains only with --section {}.",
                    section.variant_of, section.id));
  }
  lines.push_back(fmt::format("Cases per controller: {}; {}.",
                              cases_text(section.training, "training"),
                              cases_text(section.test, "test")));
  std::vector<std::string> budgets;
  for (const auto& b : section.budget) {
    budgets.push_back(b.per_joint()
                          ? fmt::format("{} {} <= [{}] per joint", b.aggregate, b.metric,
                                        fmt::join(b.at_most_per_joint, ", "))
                          : fmt::format("{} {} <= {}", b.aggregate, b.metric, compact(b.at_most)));
  }
  lines.push_back(fmt::format(
      "Objective (minimised): {}. Budget on the training cases: {}.", objective_name(section),
      budgets.empty() ? "none" : fmt::format("{}", fmt::join(budgets, "; "))));
  std::vector<std::string> ranges;
  for (const auto& [type, free] : section.search) {
    std::vector<std::string> parameters;
    for (const auto& p : free) {
      parameters.push_back(fmt::format("{} [{}, {}]{}", p.name, compact(p.low), compact(p.high),
                                       p.scale == "log" ? " log" : ""));
    }
    ranges.push_back(fmt::format("{}: {}", type, fmt::join(parameters, ", ")));
  }
  if (!ranges.empty()) lines.push_back(fmt::format("Search ranges: {}.", fmt::join(ranges, "; ")));
  const TunedOptimizer& o = section.optimizer;
  if (section.ranked_replicates) {
    // Counts of a file: unsigned, so that the last seed of a huge one wraps rather than
    // overflowing a signed integer.
    const std::uint64_t replicates = *section.ranked_replicates;
    const bool same = section.same_ranking.value_or(false);
    lines.push_back(fmt::format(
        "Replicates: each controller tuned {} times (seeds {} to {}), the best feasible by "
        "training objective kept; replicates whose test objectives differ by more than {} % "
        "are marked not converged. The ranking by test objective is {} under every replicate{}.",
        replicates, o.seed, o.seed + replicates - 1,
        compact(100.0 * o.replicate_tolerance.value_or(0.0)), same ? "the same" : "not the same",
        same ? "" : " (docs/tuning.md, Replicates)"));
  }
  lines.push_back(fmt::format("Optimizer: {} {} + {} {} evaluations per controller{}, seed {}.",
                              o.global, o.global_evaluations, o.local, o.local_evaluations,
                              section.early_stopping ? " (early stopping in the global stage)" : "",
                              o.seed));
  return lines;
}

TableCell number_cell(const std::optional<double>& value) {
  return value ? TableCell{round_for_table(*value), *value, false} : TableCell{"-"};
}

bool is_tuning_result(const Json& document) {
  return document.is_object() && document.contains("schema_version") &&
         document.contains("sections") && document.contains("suite");
}

std::optional<TunedFile> load_tuning_result(const std::filesystem::path& file) {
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
  return tuned_file_of(checked_tuned_document(std::move(document), text, file));
}

namespace {

/// "58.8 at initial_state.q = [-1, 1], plant.true.m1 = 1.1 (broken)": a certificate's worst case.
std::string certificate_text(const TunedCertificate& certificate) {
  if (!certificate.worst_margin) return "no case ran";
  std::vector<std::string> inputs;
  for (const auto& [path, value] : certificate.worst_inputs.items()) {
    if (value.is_array()) {
      std::vector<std::string> numbers;
      for (const auto& v : value)
        numbers.push_back(v.is_number() ? round_for_table(v.get<double>()) : v.dump());
      inputs.push_back(fmt::format("{} = [{}]", path, fmt::join(numbers, ", ")));
    } else {
      inputs.push_back(
          fmt::format("{} = {}", path,
                      value.is_number() ? round_for_table(value.get<double>()) : value.dump()));
    }
  }
  return fmt::format("{} at {}{}",
                     certificate.worst_value ? round_for_table(*certificate.worst_value) : "failed",
                     fmt::join(inputs, ", "), certificate.violated ? " (broken)" : "");
}

/// "2 rounds, no violation found; held-out violations 14 -> 0".
std::string robust_text(const TunedRobust& robust) {
  std::vector<std::string> changes;
  for (std::size_t b = 0; b < robust.first_violations.size() && b < robust.last_violations.size();
       ++b) {
    changes.push_back(
        fmt::format("{} -> {}", robust.first_violations[b], robust.last_violations[b]));
  }
  return fmt::format("{} round{}, {}; held-out violations {}", robust.rounds,
                     robust.rounds == 1 ? "" : "s", robust.ended, fmt::join(changes, ", "));
}

}  // namespace

ComparisonTable tuning_comparison_table(const TunedSection& section) {
  ComparisonTable table;
  const std::string objective = objective_name(section);
  table.columns = {{"controller", "", false},
                   {"gains", "", false},
                   {"feasible on training cases", "", false},
                   {"train objective: " + objective, "", true},
                   {"test objective: " + objective, "", true},
                   {"failed test cases", "", false}};
  for (const auto& b : section.budget) {
    // A budget per joint bounds each joint's value over its limit: its excess is a fraction.
    const std::string name = b.metric + (b.per_joint() ? "/limit" : "");
    table.columns.push_back({fmt::format("{} held on test cases", name), "", false});
    table.columns.push_back({fmt::format("worst excess of {}", name), "", true});
  }
  const auto& controllers = section.controllers;
  if (controllers.empty()) return table;
  // With "certify": per certified budget, the worst case the search found and the bound on the
  // violation probability from the held-out cases; with "robust", its rounds.
  std::vector<std::size_t> certified;
  bool robust = false;
  for (const auto& controller : controllers) {
    for (const auto& c : controller.certificates) {
      if (c.budget < section.budget.size() &&
          std::find(certified.begin(), certified.end(), c.budget) == certified.end()) {
        certified.push_back(c.budget);
      }
    }
    robust = robust || controller.robust.has_value();
  }
  std::sort(certified.begin(), certified.end());
  for (const std::size_t b : certified) {
    const std::string name =
        section.budget[b].metric + (section.budget[b].per_joint() ? "/limit" : "");
    table.columns.push_back({fmt::format("{} worst found by search", name), "", false});
    table.columns.push_back({fmt::format("{} violation probability at most", name), "", false});
  }
  if (robust) table.columns.push_back({"robust rounds", "", false});
  for (const auto& entry : controllers.front().tuned.metrics) {
    table.columns.push_back({"mean " + entry.label, entry.unit, true});
  }
  std::vector<bool> tuned_row;  ///< per row: a tuned row of a feasible tuning
  for (const auto& controller : controllers) {
    for (const bool is_tuned : {true, false}) {
      const TunedHeldOut& test = is_tuned ? controller.tuned : controller.untuned;
      std::vector<TableCell> row{
          {controller.type},
          {is_tuned ? gains_text(controller) : "default"},
          {is_tuned ? (controller.feasible ? "yes" : "no") : ""},
          is_tuned ? number_cell(controller.training_objective) : TableCell{""},
          number_cell(test.objective),
          {fmt::format("{}/{}", test.failed_cases, test.cases)}};
      for (std::size_t b = 0; b < test.budget.size(); ++b) {
        row.push_back({fmt::format("{}/{}", test.cases_held(b), test.cases)});
        row.push_back(number_cell(test.budget[b].worst_excess));
      }
      for (const std::size_t b : certified) {
        const auto found =
            std::find_if(controller.certificates.begin(), controller.certificates.end(),
                         [&](const TunedCertificate& c) { return c.budget == b; });
        if (!is_tuned || found == controller.certificates.end()) {
          row.push_back({""});
          row.push_back({""});
          continue;
        }
        row.push_back({certificate_text(*found)});
        row.push_back({fmt::format("{} ({:g} % confidence)", round_for_table(found->upper_bound),
                                   100.0 * found->confidence)});
      }
      if (robust) {
        row.push_back({is_tuned && controller.robust ? robust_text(*controller.robust) : ""});
      }
      for (const auto& entry : test.metrics) {
        TableCell cell = number_cell(entry.mean);
        if (entry.settled) cell.text += fmt::format(" ({}/{})", *entry.settled, entry.cases);
        row.push_back(std::move(cell));
      }
      table.rows.push_back(std::move(row));
      // A row whose test cases failed has its means over fewer cases: never the best.
      tuned_row.push_back(is_tuned && controller.feasible && test.failed_cases == 0);
    }
  }
  // The best of each numeric column among the tuned rows that met the budget and finished every
  // test case: the comparison the table is for (the least violating gains of an infeasible
  // tuning are not a contender, nor a mean over the cases that did not fail).
  // Every column here is better when lower.
  mark_best(table, std::vector<bool>(table.columns.size(), false), tuned_row);
  return table;
}

std::string render_tuning_tables(const TunedFile& tuned, TableFormat format,
                                 const std::string& section_id) {
  const auto& sections = tuned.sections;
  std::vector<std::string> ids;
  for (const auto& section : sections) ids.push_back(section.id);
  const std::vector<std::string> fronts = budget_front_ids(tuned);
  std::vector<std::string> allowed = fronts;  // what --section may name
  allowed.insert(allowed.end(), ids.begin(), ids.end());
  // A section's table, after the statement of what was tuned (Markdown and HTML).
  const auto with_statement = [&](const TunedSection& section) {
    std::string text;
    for (const auto& line : tuning_statement(section)) {
      if (format == TableFormat::kMarkdown) text += line + "\n\n";
      if (format == TableFormat::kHtml) text += "<p>" + html_escape(line) + "</p>\n";
    }
    return text + render_table(tuning_comparison_table(section), format);
  };
  if (!section_id.empty()) {
    if (const TunedSection* section = tuned.section(section_id)) return with_statement(*section);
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
    const std::string& id = section.id;
    const std::string& description = section.description;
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
