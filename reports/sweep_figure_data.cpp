#include "reports/sweep_figure_data.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/analysis/box_summary.hpp"
#include "core/metrics/metric_columns.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// The provenance's tuned sections whose gains the runs of `sweep` ran with.
std::vector<const Json*> tuned_sections_of(const Json& report, const std::string& sweep) {
  std::vector<const Json*> found;
  const Json* provenance = report.contains("provenance") ? &report.at("provenance") : nullptr;
  if (provenance == nullptr || !provenance->is_object() || !provenance->contains("tuned")) {
    return found;
  }
  const Json& tuned = provenance->at("tuned");
  if (!tuned.is_object() || !tuned.contains("sections") || !tuned.at("sections").is_array()) {
    return found;
  }
  const Json& sections = tuned.at("sections");
  for (const auto& section : sections) {
    if (!section.is_object()) continue;
    const Json sweeps = section.value("sweeps", Json::array());
    const bool applies =
        sections.size() == 1 ||  // a file of one section applies to every run of its controllers
        std::any_of(sweeps.begin(), sweeps.end(), [&](const Json& s) {
          return s.is_string() && s.get_ref<const std::string&>() == sweep;
        });
    if (applies) found.push_back(&section);
  }
  return found;
}

}  // namespace

std::vector<MetricColumn> sweep_figure_columns(const Json& report, const std::string& sweep) {
  std::vector<MetricColumn> columns = parse_metric_columns(default_metric_list(), "--metrics");
  for (const Json* section : tuned_sections_of(report, sweep)) {
    const Json objective = section->value("objective", Json::array());
    for (const auto& metric : objective) {
      if (!metric.is_string()) continue;
      const std::string& name = metric.get_ref<const std::string&>();
      const bool shown = std::any_of(columns.begin(), columns.end(),
                                     [&](const MetricColumn& c) { return c.name == name; });
      // A name this ctrlbench does not know (a newer file) is not drawn rather than refused.
      if (auto column = find_metric_column(name); column && !shown) {
        columns.push_back(std::move(*column));
      }
    }
  }
  return columns;
}

Json sweep_figure_data(const Json& report, const std::vector<MetricColumn>& columns) {
  std::map<std::string, const Json*> runs;
  for (const auto& run : report.at("runs")) runs.emplace(run.at("id").get<std::string>(), &run);
  Json sweeps = Json::array();
  std::set<std::string> drawn;
  for (const auto& grouping : report.value("aggregates", Json::array())) {
    const std::string sweep = grouping.at("sweep").get<std::string>();
    if (!drawn.insert(sweep).second) continue;  // the first grouping is the one the suite names
    const std::vector<MetricColumn> shown =
        columns.empty() ? sweep_figure_columns(report, sweep) : columns;
    Json labels = Json::array(), run_counts = Json::array(), finished = Json::array();
    std::vector<std::vector<const Json*>> members;
    for (const auto& group : grouping.at("groups")) {
      labels.push_back(group.at("label"));
      std::vector<const Json*> in_group;
      long long ok = 0;
      for (const auto& id : group.value("run_ids", Json::array())) {
        const auto it = runs.find(id.get<std::string>());
        if (it == runs.end()) continue;
        in_group.push_back(it->second);
        if (it->second->value("status", std::string()) == "ok") ++ok;
      }
      run_counts.push_back(in_group.size());
      finished.push_back(ok);
      members.push_back(std::move(in_group));
    }
    Json panels = Json::array();
    for (const MetricColumn& column : shown) {
      Json values = Json::array(), settled = Json::array(), boxes = Json::array();
      for (const auto& group : members) {
        std::vector<double> group_values;
        for (const Json* run : group) {
          if (run->value("status", std::string()) != "ok") continue;
          const Json metrics = run->value("metrics", Json());
          if (!metrics.is_object()) continue;
          if (const auto v = column.read(metrics).number()) group_values.push_back(*v);
        }
        settled.push_back(group_values.size());
        // The page's box statistics, so that both figures draw the same box.
        boxes.push_back(group_values.empty() ? Json() : box_summary(group_values).to_json());
        values.push_back(std::move(group_values));
      }
      Json panel = {{"name", column.name},         {"label", column.label},
                    {"unit", column.unit},         {"settling", column.is_settling_time},
                    {"values", std::move(values)}, {"boxes", std::move(boxes)}};
      if (column.is_settling_time) panel["settled"] = std::move(settled);
      panels.push_back(std::move(panel));
    }
    sweeps.push_back({{"sweep", sweep},
                      {"by", grouping.at("by")},
                      {"groups", std::move(labels)},
                      {"runs", std::move(run_counts)},
                      {"finished", std::move(finished)},
                      {"panels", std::move(panels)}});
  }
  return sweeps;
}

}  // namespace ctrlbench
