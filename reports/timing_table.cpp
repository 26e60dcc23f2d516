#include "reports/timing_table.hpp"

#include <fmt/format.h>

namespace ctrlbench {

ComparisonTable build_timing_table(const nlohmann::json& report) {
  ComparisonTable table;
  table.columns = {{"controller", "", false}, {"run", "", false},    {"median", "ns", true},
                   {"p90", "ns", true},       {"p99", "ns", true},   {"p99.9", "ns", true},
                   {"max", "ns", true},       {"CV", "%", true},     {"instructions", "", true},
                   {"allocations", "", true}, {"verdict", "", false}};
  if (!report.contains("timing") || !report.at("timing").is_object()) return table;
  const auto number = [](const nlohmann::json& t, const char* key, double scale = 1.0) {
    const nlohmann::json& v = t.value(key, nlohmann::json());
    if (!v.is_number()) return TableCell{"not available"};
    const double value = v.get<double>() * scale;
    return TableCell{round_for_table(value), value, false};
  };
  for (const auto& [controller, t] : report.at("timing").items()) {
    if (!t.is_object()) continue;
    const bool plugin = t.value("origin", "built-in") != "built-in";
    const bool optimized = t.value("optimized", true);
    std::string name = controller + (plugin ? " (plugin)" : "");
    if (!optimized) name += " (NOT optimised)";
    table.rows.push_back({TableCell{name}, TableCell{t.value("run", "")}, number(t, "median_ns"),
                          number(t, "p90_ns"), number(t, "p99_ns"), number(t, "p999_ns"),
                          number(t, "max_ns"), number(t, "cv", 100.0),
                          number(t, "instructions_per_update"), number(t, "allocations"),
                          TableCell{t.value("verdict", "")}});
  }
  table.legend =
      "Each controller's compute() replayed over the states of the named run after warm-up "
      "passes, every update timed alone, less the clock's own cost; CV over the passes' means "
      "(above 10 %: a busy machine); the verdict judges p99.9 against the control period.";
  return table;
}

}  // namespace ctrlbench
