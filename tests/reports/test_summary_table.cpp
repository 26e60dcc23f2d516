// The tables printed after a run (reports/summary_table.hpp): their columns are the metric
// declarations' default columns, titled by the declarations' labels and units, and a sweep's
// table shows only the columns the sweep aggregated.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "reports/summary_table.hpp"

using Json = nlohmann::json;

namespace {

/// The cells of each line of a fixed-width table (columns are two or more spaces apart); the
/// rule under the header is left out.
std::vector<std::vector<std::string>> table_cells(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  const std::regex gap(" {2,}");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.find_first_not_of('-') == std::string::npos) continue;
    if (line.back() == ' ') line.erase(line.find_last_not_of(' ') + 1);
    std::vector<std::string> cells(std::sregex_token_iterator(line.begin(), line.end(), gap, -1),
                                   std::sregex_token_iterator());
    lines.push_back(cells);
  }
  return lines;
}

}  // namespace

TEST_CASE("the run table shows the declared default columns, rounded as the tables round") {
  const Json report = Json::parse(R"({"runs": [
    {"id": "step", "status": "ok",
     "metrics": {"settling_time": [{"band": 0.01, "max": 1.25}, {"band": 0.05, "max": null}],
                 "rms_error_steady": {"per_joint": [1e-4, 3e-4]},
                 "peak_torque": {"max": 12.5}, "torque_energy": {"total": 345.5}}},
    {"id": "blown", "status": "diverged", "metrics": null, "diverged": {"time": 0.5}},
    {"id": "mc-1", "status": "ok", "sweep": {"id": "mc"}, "metrics": null}
  ]})");
  std::ostringstream out;
  ctrlbench::print_summary_table(report, out);
  const auto lines = table_cells(out.str());
  REQUIRE(lines.size() == 3);  // a sweep's run is left to the aggregate table
  CHECK(lines[0] == std::vector<std::string>{"run", "status", "Ts@0.01 [s]", "Ts@0.05 [s]",
                                             "steady RMS e, worst joint [rad]", "peak |u| [N m]",
                                             "torque energy [N^2 m^2 s]"});
  CHECK(lines[1] == std::vector<std::string>{"step", "ok", "1.250", "unsettled", "3.000e-04",
                                             "12.50", "345.5"});
  CHECK(lines[2] ==
        std::vector<std::string>{"blown", "diverged", "-", "-", "-", "-", "diverged at t = 0.5 s"});
}

TEST_CASE("a sweep's table shows the default columns it aggregated, with the run of each max") {
  const Json report = Json::parse(R"({
    "runs": [{"id": "mc-1", "status": "ok", "sweep": {"id": "mc"},
              "metrics": {"settling_time": [{"band": 0.01, "max": 1.0}]}}],
    "aggregates": [{"sweep": "mc", "by": ["controller.type"], "groups": [
      {"label": "pd", "runs": 4, "finished": 3, "diverged": 1, "errors": 0,
       "metrics": {
         "settling_time@0.01": {"settled": 2, "median": 1.0, "p95": 2.0, "max": null,
                                "worst": null},
         "peak_torque": {"median": 10.0, "p95": 20.0, "max": 30.0,
                         "worst": {"value": 30.0, "run": "mc-3"}}}}]}]})");
  std::ostringstream out;
  ctrlbench::print_aggregate_table(report, out);
  const auto lines = table_cells(out.str());
  REQUIRE(lines.size() == 3);
  CHECK(lines[0].front().rfind("sweep mc by controller.type: median / p95 / max", 0) == 0);
  // No steady RMS error or torque energy: the sweep did not aggregate them.
  CHECK(lines[1] == std::vector<std::string>{"group", "runs", "stopped", "settled", "Ts@0.01 [s]",
                                             "peak |u| [N m]"});
  CHECK(lines[2] == std::vector<std::string>{"pd", "4", "1", "2/3", "1.000 / 2.000 / unsettled",
                                             "10.00 / 20.00 / 30.00 (mc-3)"});
}
