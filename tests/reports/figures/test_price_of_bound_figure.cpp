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

TEST_CASE("the bound check leaves out a controller run at several bounds", "[reports][figures]") {
  // "a" declares 1 s and 2 s, "b" 3 s only: the bound check has one line to draw for "b".
  Json report = {{"runs", Json::array()}};
  const auto checked_run = [](const std::string& type, double bound, double norm) {
    return Json{{"id", type + std::to_string(norm)},
                {"status", "ok"},
                {"controller", {{"type", type}}},
                {"metrics",
                 {{"bound_check",
                   {{"declared_bound", bound}, {"settling_time", 0.5}, {"verdict", "respected"}}},
                  {"initial_error", {{"norm", norm}}}}}};
  };
  report["runs"].push_back(checked_run("a", 1.0, 0.1));
  report["runs"].push_back(checked_run("a", 2.0, 1.0));
  report["runs"].push_back(checked_run("b", 3.0, 0.1));
  report["runs"].push_back(checked_run("b", 3.0, 10.0));
  const auto figure = bound_check_figure(report);
  REQUIRE(figure);
  REQUIRE(figure->chart.series.size() == 1);
  CHECK(figure->chart.series[0].label == "b");
  CHECK(figure->chart.x == std::vector<double>{0.1, 10.0});
  REQUIRE(figure->chart.guides.size() == 1);
  CHECK(figure->chart.guides[0].value == 3.0);
  // With "b" gone too, nothing is left to draw.
  report["runs"].erase(3);
  report["runs"].erase(2);
  CHECK_FALSE(bound_check_figure(report));
}
