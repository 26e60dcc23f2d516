// The price of a declared bound on a hand-written report whose every number is known: the worst
// settling time at each bound as a fraction of it, the largest and median peak torque, the
// failed and unsettled runs counted, and a controller at one bound left out.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "reports/figures/bound_check_figure.hpp"
#include "reports/figures/price_of_bound_figure.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

Json bound_run(const std::string& type, double bound, const Json& settling, double peak,
               const std::string& status = "ok") {
  Json run = {{"id", type + std::to_string(bound)},
              {"status", status},
              {"controller", {{"type", type}, {"declared_bound", {{"seconds", bound}}}}}};
  if (status == "ok") {
    run["metrics"] = {{"settling_time", {{{"band", 0.01}, {"max", settling}}}},
                      {"peak_torque", {{"max", peak}}}};
  } else {
    run["metrics"] = nullptr;
  }
  return run;
}

}  // namespace

TEST_CASE("the price of the bound: worst settling over the bound and the torque it took",
          "[reports][figures]") {
  Json report = {{"runs", Json::array()}};
  auto& runs = report["runs"];
  // "a" at T = 1: settles at 0.5 and 0.8 with peaks 10, 20 and 30 (the third never settles).
  runs.push_back(bound_run("a", 1.0, 0.5, 10.0));
  runs.push_back(bound_run("a", 1.0, 0.8, 20.0));
  runs.push_back(bound_run("a", 1.0, nullptr, 30.0));
  // "a" at T = 2: settles at 2.5, a violation; another run diverged.
  runs.push_back(bound_run("a", 2.0, 2.5, 8.0));
  runs.push_back(bound_run("a", 2.0, nullptr, 0.0, "diverged"));
  // "b" at T = 0.5 and 2: settles at 0.25 and 1.
  runs.push_back(bound_run("b", 0.5, 0.25, 50.0));
  runs.push_back(bound_run("b", 2.0, 1.0, 5.0));
  // "c" declares one bound only: not swept, not drawn.
  runs.push_back(bound_run("c", 3.0, 1.0, 1.0));
  const auto figure = price_of_bound_figure(report);
  REQUIRE(figure);
  const Chart& settling = figure->settling;
  CHECK(settling.x == std::vector<double>{0.5, 1.0, 2.0});
  REQUIRE(settling.series.size() == 2);
  CHECK(settling.series[0].label == "a");
  CHECK(std::isnan(settling.series[0].values[0]));
  CHECK(settling.series[0].values[1] == Approx(0.8));
  CHECK(settling.series[0].values[2] == Approx(1.25));
  CHECK(settling.series[1].values[0] == Approx(0.5));
  CHECK(std::isnan(settling.series[1].values[1]));
  CHECK(settling.series[1].values[2] == Approx(0.5));
  REQUIRE(settling.guides.size() == 1);
  CHECK(settling.guides[0].value == 1.0);
  const Chart& torque = figure->torque;
  REQUIRE(torque.series.size() == 2);
  CHECK(torque.series[0].label == "a");
  CHECK(torque.series[0].values[1] == 30.0);
  CHECK(torque.series[0].values[2] == 8.0);
  CHECK(torque.series[1].values[0] == 50.0);
  CHECK(torque.series[1].values[2] == 5.0);
  CHECK(torque.log_y);
  CHECK_THAT(figure->caption, Catch::EndsWith("no marker: a 2."));
  // Nobody at two bounds: no figure.
  runs.erase(runs.begin(), runs.begin() + 7);
  CHECK_FALSE(price_of_bound_figure(report));
}

TEST_CASE("the bound check draws each run over its own bound when a controller has several",
          "[reports][figures]") {
  // "a" declares 1 s and 2 s, "b" 4 s: each run's settling time over its bound, one line at 1.
  Json report = {{"runs", Json::array()}};
  const auto checked_run = [](const std::string& type, double bound, double norm, double time) {
    return Json{{"id", type + std::to_string(norm)},
                {"status", "ok"},
                {"controller", {{"type", type}}},
                {"metrics",
                 {{"bound_check",
                   {{"declared_bound", bound}, {"settling_time", time}, {"verdict", "respected"}}},
                  {"initial_error", {{"norm", norm}}}}}};
  };
  report["runs"].push_back(checked_run("a", 1.0, 0.1, 0.5));
  report["runs"].push_back(checked_run("a", 2.0, 1.0, 2.5));
  report["runs"].push_back(checked_run("b", 4.0, 10.0, 1.0));
  const auto relative = bound_check_figure(report);
  REQUIRE(relative);
  const Chart& chart = relative->chart;
  CHECK(chart.y_label == "settling time / declared bound");
  CHECK(chart.x == std::vector<double>{0.1, 1.0, 10.0});
  REQUIRE(chart.series.size() == 2);
  CHECK(chart.series[0].values[0] == 0.5);   // 0.5 s of 1 s
  CHECK(chart.series[0].values[1] == 1.25);  // 2.5 s of 2 s: a violation
  CHECK(chart.series[1].values[2] == 0.25);  // 1 s of 4 s
  REQUIRE(chart.guides.size() == 1);
  CHECK(chart.guides[0].value == 1.0);
  // One bound per controller: the seconds themselves, each bound its line.
  report["runs"].erase(1);
  const auto absolute = bound_check_figure(report);
  REQUIRE(absolute);
  CHECK(absolute->chart.y_label == "settling time [s]");
  CHECK(absolute->chart.series[0].values[0] == 0.5);
  CHECK(absolute->chart.guides.size() == 2);
}
