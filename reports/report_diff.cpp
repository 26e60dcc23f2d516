#include "reports/report_diff.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/support/printable_text.hpp"
#include "reports/comparison_table.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// The change from `a` to `b`, or nothing when they are the same. A number got worse when it
/// moved the wrong way for its direction by more than the tolerance. A value that became
/// unsettled or disappeared is worse whatever the tolerance: a gate must not pass on a metric it
/// can no longer see.
std::optional<MetricChange> compare(const MetricValue& a, const MetricValue& b,
                                    MetricDirection direction, double tolerance) {
  using Kind = MetricValue::Kind;
  MetricChange change{"", "", metric_value_text(a), metric_value_text(b), 0.0, false, ""};
  if (a.kind == Kind::kValue && b.kind == Kind::kValue) {
    if (a.value == b.value) return std::nullopt;
    change.relative_change =
        (b.value - a.value) / std::max(std::abs(a.value), std::numeric_limits<double>::min());
    const double worsening = direction == MetricDirection::kLowerIsBetter ? change.relative_change
                                                                          : -change.relative_change;
    change.worse = worsening > tolerance;
    change.verdict = change.worse ? "WORSE" : worsening < 0.0 ? "better" : "within tolerance";
    return change;
  }
  if (a.kind == b.kind) return std::nullopt;
  change.worse = b.kind == Kind::kMissing || (a.kind == Kind::kValue && b.kind == Kind::kUnsettled);
  change.verdict = change.worse ? "WORSE" : a.kind == Kind::kMissing ? "new" : "better";
  return change;
}

/// A relative change in percent, bounded in length whatever its size.
std::string percent_text(double relative_change) {
  const double percent = 100.0 * relative_change;
  return std::abs(percent) < 1e6 ? fmt::format("{:+.2f} %", percent)
                                 : fmt::format("{:+.3e} %", percent);
}

}  // namespace

ReportDiff diff_reports(const Json& old_report, const Json& new_report,
                        const std::vector<MetricColumn>& metrics, double tolerance) {
  ReportDiff diff;
  std::map<std::string, const Json*> fresh;
  for (const auto& run : new_report.at("runs")) fresh[run.at("id").get<std::string>()] = &run;
  for (const auto& old_run : old_report.at("runs")) {
    const std::string id = old_run.at("id").get<std::string>();
    const auto it = fresh.find(id);
    if (it == fresh.end()) {
      diff.only_in_old.push_back(id);
      ++diff.regressions;
      continue;
    }
    const Json& new_run = *it->second;
    fresh.erase(it);
    const std::string old_status = old_run.at("status").get<std::string>();
    const std::string new_status = new_run.at("status").get<std::string>();
    if (old_status != new_status) {
      const bool worse = old_status == "ok";
      diff.changes.push_back({id, "status", old_status, new_status, 0.0, worse,
                              worse                ? "WORSE"
                              : new_status == "ok" ? "better"
                                                   : "within tolerance"});
      diff.regressions += worse ? 1 : 0;
    }
    if (old_run.at("metrics").is_null() || new_run.at("metrics").is_null()) continue;
    for (const auto& m : metrics) {
      const MetricValue a = m.read(old_run.at("metrics"));
      const MetricValue b = m.read(new_run.at("metrics"));
      if (auto change = compare(a, b, m.direction, tolerance)) {
        change->run = id;
        change->metric = m.name;
        diff.regressions += change->worse ? 1 : 0;
        diff.changes.push_back(std::move(*change));
      }
    }
  }
  for (const auto& [id, run] : fresh) diff.only_in_new.push_back(id);
  return diff;
}

std::string render_diff(const ReportDiff& diff, double tolerance) {
  std::string out;
  if (!diff.changes.empty()) {
    out += "| run | metric | old | new | change | verdict |\n";
    out += "| :--- | :--- | ---: | ---: | ---: | :--- |\n";
    for (const auto& c : diff.changes) {
      const bool both_values = c.relative_change != 0.0;
      out +=
          fmt::format("| {} | {} | {} | {} | {} | {} |\n", markdown_cell(c.run),
                      markdown_cell(c.metric), markdown_cell(c.old_text), markdown_cell(c.new_text),
                      both_values ? percent_text(c.relative_change) : std::string("-"), c.verdict);
    }
  }
  for (const auto& id : diff.only_in_old) {
    out += fmt::format("run {} is missing from NEW\n", printable(id));
  }
  for (const auto& id : diff.only_in_new) out += fmt::format("run {} is new\n", printable(id));
  out += diff.regressions == 0
             ? fmt::format("no metric got worse by more than {:g} %\n", 100.0 * tolerance)
             : fmt::format("{} regression(s) beyond {:g} %\n", diff.regressions, 100.0 * tolerance);
  return out;
}

}  // namespace ctrlbench
