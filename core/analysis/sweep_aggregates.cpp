#include "core/analysis/sweep_aggregates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/metrics/metric_columns.hpp"
#include "core/params/range.hpp"
#include "core/report/report_writer.hpp"
#include "core/sweep/parameter_path.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

/// A grouping value as people read it: a grid value's label, or the run's value at the path.
std::string key_text(const Json& run, const std::string& path) {
  const Json& point = run.at("sweep").at("point");
  if (point.contains(path)) return point.at(path).get<std::string>();
  const Json* value = ParameterPath::parse(path, "group_by").find(run);
  if (value == nullptr) return "-";
  return value->is_string() ? value->get<std::string>() : value->dump();
}

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(); }

Json statistics_json(const std::vector<double>& values, const std::vector<const Json*>& runs) {
  if (values.empty()) {
    return {{"count", 0},        {"mean", nullptr}, {"std", nullptr}, {"min", nullptr},
            {"median", nullptr}, {"p95", nullptr},  {"max", nullptr}, {"worst", nullptr}};
  }
  const SampleStatistics s = sample_statistics(values);
  return {{"count", s.count},
          {"mean", s.mean},
          {"std", number_or_null(s.deviation)},
          {"min", s.min},
          {"median", s.median},
          {"p95", s.p95},
          {"max", s.max},
          {"worst", {{"value", s.max}, {"run", runs[s.worst]->at("id")}}}};
}

/// The metrics aggregated: a settling time for each band of the sweep's runs, then every
/// other column a table can show.
std::vector<MetricColumn> aggregated_metrics(const std::vector<const Json*>& runs) {
  std::string list;
  for (const Json* run : runs) {
    const Json& metrics = run->at("metrics");
    if (metrics.is_null() || !metrics.contains("settling_time")) continue;
    for (const auto& entry : metrics.at("settling_time")) {
      list += "settling_time@" + format_number(entry.at("band").get<double>()) + ",";
    }
    break;
  }
  for (const auto& name : metric_column_names()) {
    if (name.find('@') == std::string::npos) list += name + ",";
  }
  return parse_metric_columns(list, "metrics");
}

Json group_json(const std::vector<std::string>& by, const std::vector<const Json*>& members,
                const std::vector<MetricColumn>& metrics) {
  Json key = Json::object();
  std::string label;
  for (const auto& path : by) {
    const std::string text = key_text(*members.front(), path);
    key[path] = text;
    label += (label.empty() ? "" : " ") + text;
  }
  std::size_t finished = 0, diverged = 0, timeouts = 0, errors = 0;
  Json ids = Json::array();
  for (const Json* run : members) {
    const std::string status = run->at("status").get<std::string>();
    finished += status == "ok" ? 1 : 0;
    diverged += status == "diverged" ? 1 : 0;
    timeouts += status == "timeout" ? 1 : 0;
    errors += status == "error" ? 1 : 0;
    ids.push_back(run->at("id"));
  }
  Json metric_json = Json::object();
  for (const auto& column : metrics) {
    std::vector<double> values;
    std::vector<const Json*> from;
    std::size_t unsettled = 0;
    for (const Json* run : members) {
      if (run->at("status") != "ok") continue;
      const MetricValue v = column.read(run->at("metrics"));
      if (v.kind == MetricValue::Kind::kUnsettled) ++unsettled;
      if (v.kind != MetricValue::Kind::kValue) continue;
      values.push_back(v.value);
      from.push_back(run);
    }
    Json entry = statistics_json(values, from);
    entry["unit"] = column.unit;
    if (column.is_settling_time) {
      entry["settled"] = values.size();
      entry["unsettled"] = unsettled;
      entry["fraction_settled"] =
          finished == 0 ? Json()
                        : Json(static_cast<double>(values.size()) / static_cast<double>(finished));
    }
    metric_json[column.name] = std::move(entry);
  }
  return {{"key", key},
          {"label", label.empty() ? "all" : label},
          {"runs", members.size()},
          {"finished", finished},
          {"diverged", diverged},
          {"timeouts", timeouts},
          {"errors", errors},
          {"metrics", metric_json},
          {"run_ids", ids}};
}

Json grouping_json(const std::string& sweep, const std::vector<std::string>& by,
                   const std::vector<const Json*>& runs, const std::vector<MetricColumn>& metrics) {
  // Groups in the order their first run appears.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Json*>> groups;
  for (const Json* run : runs) {
    Json key = Json::array();
    for (const auto& path : by) key.push_back(key_text(*run, path));
    const std::string text = key.dump();
    if (groups.find(text) == groups.end()) order.push_back(text);
    groups[text].push_back(run);
  }
  Json out = Json::array();
  for (const auto& text : order) out.push_back(group_json(by, groups.at(text), metrics));
  return {{"sweep", sweep}, {"by", by}, {"groups", out}};
}

}  // namespace

Json sweep_aggregates(const Json& report) {
  Json out = Json::array();
  if (!report.contains("sweeps")) return out;
  for (const auto& sweep : report.at("sweeps")) {
    const std::string id = sweep.at("id").get<std::string>();
    std::vector<const Json*> runs;
    for (const auto& run : report.at("runs")) {
      if (run.contains("sweep") && run.at("sweep").at("id") == id) runs.push_back(&run);
    }
    if (runs.empty()) continue;
    const std::vector<MetricColumn> metrics = aggregated_metrics(runs);
    const auto by = sweep.at("group_by").get<std::vector<std::string>>();
    out.push_back(grouping_json(id, by, runs, metrics));
    const bool by_controller = std::any_of(by.begin(), by.end(), [](const std::string& p) {
      return p == "controller" || p == "controller.type";
    });
    if (!by_controller) out.push_back(grouping_json(id, {"controller.type"}, runs, metrics));
  }
  return out;
}

nlohmann::json report_with_aggregates(const nlohmann::json& header,
                                      const std::vector<nlohmann::json>& entries) {
  nlohmann::json report = build_report(header, entries);
  if (report.contains("sweeps")) report["aggregates"] = sweep_aggregates(report);
  return report;
}

}  // namespace ctrlbench
