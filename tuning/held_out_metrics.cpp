#include "tuning/held_out_metrics.hpp"

#include "core/metrics/metric_declarations.hpp"
#include "core/metrics/sample_statistics.hpp"
#include "core/params/range.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

}  // namespace

std::vector<std::string> held_out_column_names(const std::vector<double>& settling_bands) {
  std::vector<std::string> names;
  for (const double band : settling_bands) names.push_back("settling_time@" + format_number(band));
  for (const char* name : {"rms_error_steady", "peak_torque", "torque_energy", "total_variation"}) {
    names.emplace_back(name);
  }
  return names;
}

Json held_out_metrics(const std::vector<std::string>& columns,
                      const std::vector<RunResult>& results) {
  Json out = Json::array();
  for (const std::string& name : columns) {
    const MetricColumn column = metric_column(name, "held-out metrics");
    std::vector<double> values;
    long long cases = 0;
    for (const RunResult& result : results) {
      if (result.status != RunStatus::kOk) continue;
      ++cases;
      if (const auto value = column.read(result.metrics).number()) values.push_back(*value);
    }
    Json entry = {
        {"metric", name}, {"label", column.label}, {"unit", column.unit}, {"cases", cases}};
    if (column.is_settling_time) entry["settled"] = values.size();
    if (values.empty()) {
      entry["mean"] = entry["median"] = entry["max"] = nullptr;
    } else {
      const SampleStatistics s = sample_statistics(values);
      entry["mean"] = s.mean;
      entry["median"] = s.median;
      entry["max"] = s.max;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace ctrlbench
