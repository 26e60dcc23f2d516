#include "reports/figures/sweep_figure_columns.hpp"

#include <algorithm>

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

}  // namespace ctrlbench
