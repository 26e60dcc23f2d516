#include "core/analysis/paired_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/metrics/sample_statistics.hpp"
#include "core/statistics/holm_adjustment.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// A run's value for the comparison: the metric, an unsettled settling time at the horizon, and
/// +infinity for a run that did not finish.
struct PairedValue {
  double value = 0.0;
  bool censored = false;
  bool failed = false;
};

PairedValue paired_value(const Json& run, const MetricColumn& metric) {
  if (run.value("status", std::string()) != "ok") {
    return {std::numeric_limits<double>::infinity(), false, true};
  }
  const MetricValue value = metric.read(run.at("metrics"));
  if (value.kind == MetricValue::Kind::kUnsettled) {
    return {run.at("horizon").get<double>(), true, false};
  }
  if (value.kind == MetricValue::Kind::kMissing) {
    throw InputError("", "",
                     fmt::format("run '{}' has no value of '{}'; allowed: a metric every "
                                 "finished run of the report has",
                                 run.value("id", std::string()), metric.name));
  }
  return {value.value, false, false};
}

/// The case a sweep run belongs to: its sweep, its sample and its grid point without the
/// controller axes. Empty for a run outside a sweep.
std::string case_key(const Json& run) {
  const Json& sweep = run.value("sweep", Json());
  if (!sweep.is_object()) return {};
  Json point = sweep.value("point", Json::object());
  for (const char* axis : {"controller", "controller.type"}) point.erase(axis);
  return fmt::format("{}|{}|{}", sweep.value("id", std::string()),
                     sweep.value("sample", Json()).dump(), point.dump());
}

}  // namespace

/// What the report's provenance says against the tuned gains of `type`: gains that never met
/// their budget on the training cases, gains on a bound of their range, replicates that
/// disagreed. Empty when the runs' gains were not tuned, or were tuned well.
std::vector<std::string> tuned_gain_problems(const nlohmann::json& report,
                                             const std::string& type) {
  std::vector<std::string> out;
  const nlohmann::json& tuned =
      report.value("provenance", nlohmann::json::object()).value("tuned", nlohmann::json());
  if (!tuned.is_object() || !tuned.contains("sections") || !tuned.at("sections").is_array()) {
    return out;
  }
  const auto add = [&](const std::string& problem) {
    if (std::find(out.begin(), out.end(), problem) == out.end()) out.push_back(problem);
  };
  for (const auto& section : tuned.at("sections")) {
    const nlohmann::json& controllers = section.value("controllers", nlohmann::json::object());
    if (!controllers.is_object() || !controllers.contains(type)) continue;
    const nlohmann::json& status = controllers.at(type);
    if (status.value("feasible", true) == false) {
      add("tuned gains infeasible (never met the budget on the training cases)");
    }
    if (status.value("converged", nlohmann::json()) == false) {
      add("tuning not converged (its replicates disagree)");
    }
    if (status.contains("at_bound") && status.at("at_bound").is_array() &&
        !status.at("at_bound").empty()) {
      add("tuned gains at a bound of their range");
    }
  }
  return out;
}

std::vector<PairedComparison> paired_comparisons(const Json& report,
                                                 const PairedComparisonOptions& options) {
  // case -> controller type -> run; controllers in the order they first appear.
  std::map<std::string, std::map<std::string, const Json*>> cases;
  std::vector<std::string> controllers;
  for (const Json& run : report.at("runs")) {
    const std::string key = case_key(run);
    if (key.empty()) continue;
    const std::string type = run.at("controller").at("type").get<std::string>();
    if (std::find(controllers.begin(), controllers.end(), type) == controllers.end()) {
      controllers.push_back(type);
    }
    if (!cases[key].emplace(type, &run).second) {
      throw InputError("", "",
                       fmt::format("run '{}' shares its case with another run of '{}': the sweep "
                                   "varies the controller beyond its type, so runs cannot be "
                                   "paired by type; allowed: a report whose cases have one run "
                                   "per controller",
                                   run.value("id", std::string()), type));
    }
  }
  if (std::find(controllers.begin(), controllers.end(), options.baseline) == controllers.end()) {
    throw InputError(
        "", "--baseline",
        fmt::format("no sweep run of '{}' in the report; allowed: {}", options.baseline,
                    controllers.empty() ? std::string("(the report has no sweep)")
                                        : fmt::format("{}", fmt::join(controllers, ", "))));
  }
  std::vector<PairedComparison> out;
  for (const std::string& controller : controllers) {
    if (controller == options.baseline) continue;
    for (const MetricColumn& metric : options.metrics) {
      PairedComparison c;
      c.controller = controller;
      c.metric = metric;
      for (const auto& [key, runs] : cases) {
        const auto base = runs.find(options.baseline);
        const auto other = runs.find(controller);
        if (base == runs.end() || other == runs.end()) continue;
        const PairedValue x = paired_value(*other->second, metric);
        const PairedValue y = paired_value(*base->second, metric);
        ++c.pairs;
        c.censored += (x.censored || y.censored) ? 1 : 0;
        c.failed += (x.failed || y.failed) ? 1 : 0;
        // Two runs that did not finish tie: infinity - infinity is a zero difference here.
        const double d = (x.failed && y.failed) ? 0.0 : x.value - y.value;
        c.differences.push_back(d);
      }
      if (c.pairs == 0) continue;
      const double better = metric.direction == MetricDirection::kLowerIsBetter ? -1.0 : 1.0;
      for (const double d : c.differences) {
        if (better * d > 0.0) ++c.wins;
        if (better * d < 0.0) ++c.losses;
        if (d == 0.0) ++c.ties;
      }
      std::vector<double> sorted = c.differences;
      std::sort(sorted.begin(), sorted.end());
      c.median_difference = quantile_of_sorted(sorted, 0.5);
      c.interval =
          bootstrap_median_interval(c.differences, options.level, options.resamples, options.seed);
      c.test = wilcoxon_signed_rank(c.differences);
      c.better = better * c.test.rank_biserial > 0.0;
      for (const std::string& type : {controller, options.baseline}) {
        const std::string role = type == options.baseline ? "baseline" : "controller";
        for (const std::string& problem : tuned_gain_problems(report, type)) {
          c.warnings.push_back(fmt::format("{} {}: {}", role, type, problem));
        }
      }
      out.push_back(std::move(c));
    }
  }
  if (out.empty()) {
    throw InputError("", "--baseline",
                     fmt::format("no case of the report has a run of '{}' and of another "
                                 "controller; allowed: a sweep over controllers",
                                 options.baseline));
  }
  std::vector<double> p;
  for (const auto& c : out) p.push_back(c.test.p_value);
  const std::vector<double> adjusted = holm_adjusted(p);
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k].holm_p = adjusted[k];
    out[k].significant = adjusted[k] <= options.alpha;
  }
  return out;
}

}  // namespace ctrlbench
