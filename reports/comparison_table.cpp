#include "reports/comparison_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

TableCell text_cell(std::string text) { return {std::move(text)}; }

TableCell value_cell(double v) { return {round_for_table(v), v, false}; }

bool higher_is_better_metric(const MetricColumn& column) {
  return column.direction == MetricDirection::kHigherIsBetter;
}

ComparisonTable by_run(const Json& report, const std::vector<MetricColumn>& metrics) {
  ComparisonTable table;
  table.columns = {{"run", "", false}, {"controller", "", false}, {"status", "", false}};
  for (const auto& m : metrics) table.columns.push_back({m.label, m.unit, true});
  for (const auto& run : report.at("runs")) {
    std::vector<TableCell> row{text_cell(run.at("id").get<std::string>()),
                               text_cell(run.at("controller").value("type", "?")),
                               text_cell(run.at("status").get<std::string>())};
    const Json& values = run.at("metrics");
    for (const auto& m : metrics) {
      if (values.is_null()) {
        row.push_back(text_cell("-"));
        continue;
      }
      const MetricValue v = m.read(values);
      row.push_back(v.kind == MetricValue::Kind::kValue       ? value_cell(v.value)
                    : v.kind == MetricValue::Kind::kUnsettled ? text_cell("unsettled")
                                                              : text_cell("-"));
    }
    table.rows.push_back(std::move(row));
  }
  std::vector<bool> higher_is_better(3, false);
  for (const auto& m : metrics) higher_is_better.push_back(higher_is_better_metric(m));
  mark_best(table, higher_is_better);
  return table;
}

/// The name of a run's row: its controller type, or (by group) its group, else its type.
std::string row_key(const Json& run, bool by_group) {
  const std::string type = run.at("controller").value("type", "?");
  if (!by_group) return type;
  const Json& group = run.value("group", Json());
  return group.is_string() && !group.get<std::string>().empty() ? group.get<std::string>() : type;
}

/// One row per controller (or per run group): the runs aggregated. The legend lists the runs each
/// row merges, and says where runs with different controller parameters share a row.
ComparisonTable by_controller(const Json& report, const std::vector<MetricColumn>& metrics,
                              bool by_group = false) {
  // Rows in the order they first appear.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Json*>> runs;
  for (const auto& run : report.at("runs")) {
    const std::string key = row_key(run, by_group);
    if (runs.find(key) == runs.end()) order.push_back(key);
    runs[key].push_back(&run);
  }
  ComparisonTable table;
  std::vector<bool> higher_is_better;
  table.columns = {
      {by_group ? "group" : "controller", "", false}, {"runs", "", false}, {"finished", "", true}};
  higher_is_better = {false, false, true};
  for (const auto& m : metrics) {
    table.columns.push_back({m.label + " mean", m.unit, true});
    table.columns.push_back({m.label + " worst", m.unit, true});
    higher_is_better.insert(higher_is_better.end(), 2, higher_is_better_metric(m));
    if (m.is_settling_time) {
      table.columns.push_back({m.label + " settled", "", true});
      higher_is_better.push_back(true);
    }
  }
  // `ctrlbench timing --report DIR` adds each controller's update latency (core/timing).
  const Json* timing = report.contains("timing") ? &report.at("timing") : nullptr;
  if (timing != nullptr) {
    table.columns.push_back({"update median", "ns", true});
    table.columns.push_back({"update p99.9", "ns", true});
    higher_is_better.insert(higher_is_better.end(), 2, false);
  }
  for (const auto& type : order) {
    const auto& group = runs.at(type);
    const auto total = static_cast<double>(group.size());
    std::size_t finished = 0;
    for (const Json* run : group) finished += run->at("metrics").is_null() ? 0 : 1;
    std::vector<TableCell> row{text_cell(type),
                               text_cell(fmt::format("{}", group.size())),
                               {fmt::format("{}/{}", finished, group.size()),
                                static_cast<double>(finished) / total, false}};
    for (const auto& m : metrics) {
      // The worst run is the largest value of a lower-is-better metric, the smallest otherwise.
      const double sign = higher_is_better_metric(m) ? -1.0 : 1.0;
      double sum = 0.0, worst = -sign * std::numeric_limits<double>::infinity();
      std::size_t counted = 0, unsettled = 0;
      for (const Json* run : group) {
        if (run->at("metrics").is_null()) continue;
        const MetricValue v = m.read(run->at("metrics"));
        if (v.kind == MetricValue::Kind::kUnsettled) ++unsettled;
        if (v.kind != MetricValue::Kind::kValue) continue;
        sum += v.value;
        worst = sign * std::max(sign * worst, sign * v.value);
        ++counted;
      }
      // The mean is over the runs with a value; the worst case is the worst run, so one
      // unsettled or diverged run makes it so.
      row.push_back(counted > 0 ? value_cell(sum / static_cast<double>(counted)) : text_cell("-"));
      if (finished < group.size()) {
        row.push_back(text_cell("diverged"));
      } else if (unsettled > 0) {
        row.push_back(text_cell("unsettled"));
      } else {
        row.push_back(counted > 0 ? value_cell(worst) : text_cell("-"));
      }
      if (m.is_settling_time) {
        row.push_back({fmt::format("{}/{}", counted, group.size()),
                       static_cast<double>(counted) / total, false});
      }
    }
    if (timing != nullptr) {
      const bool timed = timing->contains(type) && timing->at(type).is_object();
      for (const char* key : {"median_ns", "p999_ns"}) {
        const Json* value = timed ? &timing->at(type)[key] : nullptr;
        row.push_back(value != nullptr && value->is_number() ? value_cell(value->get<double>())
                                                             : text_cell("-"));
      }
    }
    table.rows.push_back(std::move(row));
  }
  mark_best(table, higher_is_better);
  std::vector<std::string> merged, mixed;
  for (const auto& key : order) {
    const auto& group = runs.at(key);
    if (group.size() < 2) continue;
    std::vector<std::string> ids;
    bool same_parameters = true;
    const Json& first = group.front()->at("controller").value("params", Json());
    for (const Json* run : group) {
      ids.push_back(run->at("id").get<std::string>());
      same_parameters = same_parameters && run->at("controller").value("params", Json()) == first;
    }
    // A long list (a sweep's runs) is summarised by its count.
    merged.push_back(ids.size() <= 8 ? fmt::format("{}: {}", key, fmt::join(ids, ", "))
                                     : fmt::format("{}: {} runs", key, ids.size()));
    if (!same_parameters && !by_group) mixed.push_back(key);
  }
  if (!merged.empty()) {
    table.legend = fmt::format("Rows merge these runs: {}.", fmt::join(merged, "; "));
    if (!mixed.empty()) {
      table.legend += fmt::format(
          " {} merge{} runs with different controller parameters: give the runs different "
          "\"group\" names and use --rows groups to keep them apart.",
          fmt::join(mixed, ", "), mixed.size() == 1 ? "s" : "");
    }
  }
  return table;
}

/// The aggregate of `column` in a group's metrics; a settling time is found by its band's value,
/// however the band was written ("settling_time@1e-2" finds "settling_time@0.01").
const Json* aggregate_of(const Json& metrics, const MetricColumn& column) {
  if (metrics.contains(column.name)) return &metrics.at(column.name);
  if (!column.is_settling_time) return nullptr;
  // The names come from a file: a band that is not a number matches nothing.
  const auto band_of = [](const std::string& name) {
    const std::string text = name.substr(name.find('@') + 1);
    char* end = nullptr;
    const double band = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && !text.empty()
               ? band
               : std::numeric_limits<double>::quiet_NaN();
  };
  const double band = band_of(column.name);
  for (const auto& [name, value] : metrics.items()) {
    if (name.rfind("settling_time@", 0) == 0 && band_of(name) == band) return &value;
  }
  return nullptr;
}

ComparisonTable by_group(const Json& report, const std::vector<MetricColumn>& metrics) {
  ComparisonTable table;
  table.columns = {{"sweep", "", false},
                   {"grouping", "", false},
                   {"group", "", false},
                   {"runs", "", false},
                   {"finished", "", true}};
  std::vector<bool> higher_is_better = {false, false, false, false, true};
  static const char* kStatistics[] = {"mean", "std", "median", "p95", "max"};
  for (const auto& m : metrics) {
    for (const char* statistic : kStatistics) {
      table.columns.push_back({m.label + " " + statistic, m.unit, true});
      // A smaller spread is better whichever way the metric points.
      higher_is_better.push_back(std::string_view(statistic) != "std" &&
                                 higher_is_better_metric(m));
    }
    if (m.is_settling_time) {
      table.columns.push_back({m.label + " settled", "", true});
      higher_is_better.push_back(true);
    }
  }
  if (!report.contains("aggregates")) return table;
  for (const auto& grouping : report.at("aggregates")) {
    std::string by;
    for (const auto& path : grouping.at("by"))
      by += (by.empty() ? "" : ", ") + path.get<std::string>();
    for (const auto& group : grouping.at("groups")) {
      const auto runs = group.at("runs").get<std::size_t>();
      const auto finished = group.at("finished").get<std::size_t>();
      std::vector<TableCell> row{
          text_cell(grouping.at("sweep").get<std::string>()),
          text_cell(by.empty() ? "all" : by),
          text_cell(group.at("label").get<std::string>()),
          text_cell(fmt::format("{}", runs)),
          {fmt::format("{}/{}", finished, runs),
           runs == 0 ? 0.0 : static_cast<double>(finished) / static_cast<double>(runs), false}};
      for (const auto& m : metrics) {
        const Json* aggregate = aggregate_of(group.at("metrics"), m);
        const auto settled =
            aggregate == nullptr ? std::size_t{0} : aggregate->value("settled", std::size_t{0});
        for (const char* statistic : kStatistics) {
          const Json& v = aggregate == nullptr ? Json() : aggregate->value(statistic, Json());
          // The statistics are over the runs that settled; the worst of the group is not a
          // number when one run never settled (or never finished), and says so.
          const bool is_max = std::string_view(statistic) == "max";
          if (is_max && finished < runs) {
            row.push_back(text_cell("diverged"));
          } else if (is_max && m.is_settling_time && settled < finished) {
            row.push_back(text_cell("unsettled"));
          } else {
            row.push_back(v.is_number() ? value_cell(v.get<double>()) : text_cell("-"));
          }
        }
        if (m.is_settling_time) {
          row.push_back(
              {fmt::format("{}/{}", settled, finished),
               finished == 0 ? 0.0 : static_cast<double>(settled) / static_cast<double>(finished),
               false});
        }
      }
      table.rows.push_back(std::move(row));
    }
  }
  mark_best(table, higher_is_better);
  return table;
}

}  // namespace

void mark_best(ComparisonTable& table, const std::vector<bool>& higher_is_better,
               const std::vector<bool>& contenders) {
  const auto contends = [&](std::size_t r) { return contenders.empty() || contenders[r]; };
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (!table.columns[c].numeric) continue;
    double best = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      const double v = table.rows[r][c].value;
      if (!contends(r) || std::isnan(v)) continue;
      if (std::isnan(best) || (higher_is_better[c] ? v > best : v < best)) best = v;
    }
    if (std::isnan(best)) continue;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      table.rows[r][c].best = contends(r) && table.rows[r][c].value == best;
    }
  }
}

std::string round_for_table(double value) {
  const double a = std::abs(value);
  if (value == 0.0) return "0";
  if (!std::isfinite(value)) return fmt::format("{}", value);  // a mean that overflowed
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.3e}", value);
  // Four significant digits in fixed notation.
  const int digits = std::max(0, 3 - static_cast<int>(std::floor(std::log10(a))));
  return fmt::format("{:.{}f}", value, digits);
}

std::string metric_value_text(const MetricValue& value) {
  switch (value.kind) {
    case MetricValue::Kind::kValue:
      return round_for_table(value.value);
    case MetricValue::Kind::kUnsettled:
      return "unsettled";
    case MetricValue::Kind::kMissing:
      break;
  }
  return "-";
}

ComparisonTable build_comparison_table(const Json& report, const std::vector<MetricColumn>& metrics,
                                       TableRows rows) {
  switch (rows) {
    case TableRows::kRuns:
      return by_run(report, metrics);
    case TableRows::kControllers:
      return by_controller(report, metrics);
    case TableRows::kGroups:
      // A suite's sweeps have their aggregates; a suite without sweeps groups its runs by their
      // "group" (a run without one by its controller).
      return report.contains("aggregates") ? by_group(report, metrics)
                                           : by_controller(report, metrics, true);
  }
  return by_run(report, metrics);
}

TableRows automatic_table_rows(const Json& report) {
  if (report.contains("aggregates")) return TableRows::kGroups;
  std::set<std::string> controllers;
  for (const auto& run : report.at("runs")) {
    controllers.insert(run.at("controller").value("type", ""));
  }
  return controllers.size() > 1 ? TableRows::kControllers : TableRows::kRuns;
}

}  // namespace ctrlbench
