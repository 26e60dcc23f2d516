// Budget fronts (docs/tuning.md, Fronts) against a front known in closed form. In
// tests/data/tuning_known_front.json computed torque drives one link of constant inertia
// I = 0.5 kg m^2 with no gravity or Coriolis torque, so its error obeys e'' + kd e' + kp e = 0
// and its torque is u = I e''. From rest, |e''| is largest at t = 0 (checked here on the closed
// form), so the peak torque over the training cases is I kp max|e0| and the bound B admits
// kp <= B / (I max|e0|). The ITAE, mean|e0| f(zeta, sqrt(kp)), falls with kp, so the optimum
// sits on the bound with the ITAE-optimal damping at that kp: computed here from the
// closed-form response (support/second_order_response.hpp), without a simulation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/second_order_response.hpp"
#include "support/test_paths.hpp"
#include "tuning/tuning_api.hpp"

using namespace ctrlbench;

using Json = nlohmann::json;

namespace {

const std::string kFrontSuite = test::data_path("tuning_known_front.json").string();
constexpr double kOneLinkInertia = 0.5;  // izz of tests/data/one_link_vertical.urdf
constexpr double kFrontHorizon = 5.0;

/// The front tuned once, shared by the test cases that read it.
const std::filesystem::path& tuned_front() {
  static const std::filesystem::path dir = [] {
    const auto out = test::scratch_directory("front-whole") / "out";
    const auto result = test::ctrlbench_command({"tune", kFrontSuite, "--out", out.string(), "-q"});
    REQUIRE(result.code == cli::kSuccess);
    return out;
  }();
  return dir;
}

Json front_tuned_json(const std::filesystem::path& dir) {
  return Json::parse(test::file_text(dir / "tuned.json"));
}

/// The suite with `edit` applied, written to a scratch file (its URDF by absolute path).
std::string edited_front_suite(const std::string& label, const std::function<void(Json&)>& edit) {
  Json suite = Json::parse(test::file_text(kFrontSuite));
  const std::string urdf = test::data_path("one_link_vertical.urdf").string();
  suite["defaults"]["plant"]["true"]["file"] = urdf;
  suite["defaults"]["plant"]["nominal"]["file"] = urdf;
  edit(suite);
  const auto file = test::scratch_directory("front-" + label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

}  // namespace

TEST_CASE("front: computed torque's front matches the closed-form optimum at every bound",
          "[tuning][front]") {
  // The training cases' initial errors, from the suite as the tuner reads it.
  std::vector<double> e0;
  const Suite suite = load_suite(kFrontSuite, {}, [](const Suite&) {});
  for (const RunSpec& run : suite.runs) {
    if (run.sweep.value("id", std::string()) == "train" &&
        run.controller.type == "computed-torque") {
      e0.push_back(std::abs(run.q0[0]));
    }
  }
  REQUIRE(e0.size() == 2);
  const double largest = *std::max_element(e0.begin(), e0.end());
  const double mean = (e0[0] + e0[1]) / 2.0;

  const Json tuned = front_tuned_json(tuned_front());
  const std::vector<double> bounds = {4.0, 8.0, 16.0};
  REQUIRE(tuned.at("sections").size() == bounds.size());
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    const Json& section = tuned.at("sections")[k];
    CHECK(section.at("id") == fmt::format("peak-{}", bounds[k]));
    CHECK(section.at("front").at("at_most") == bounds[k]);
    const Json& entry = section.at("controllers")[0];
    REQUIRE(entry.at("type") == "computed-torque");
    REQUIRE(entry.at("feasible").get<bool>());
    // The independent optimum on the bound.
    const double kp = bounds[k] / (kOneLinkInertia * largest);
    const double omega = std::sqrt(kp);
    const double zeta = test::optimal_damping(omega, kFrontHorizon);
    // |e''| peaks at t = 0 for this damping, so the peak torque is I kp |e0| exactly.
    CHECK(test::unit_peak_acceleration(zeta, omega, kFrontHorizon) == Approx(1.0).epsilon(1e-12));
    const double expected = mean * test::unit_itae(zeta, omega, kFrontHorizon);
    INFO("bound " << bounds[k] << ": kp* = " << kp << ", kd* = " << 2.0 * zeta * omega
                  << ", ITAE* = " << expected);
    const double found = entry.at("training").at("objective").get<double>();
    // Within 1 %, and not below the optimum beyond the integrator's error.
    CHECK(found == Approx(expected).epsilon(0.01));
    CHECK(found >= expected * (1.0 - 1e-3));
    CHECK(entry.at("free").at("kp").get<double>() == Approx(kp).epsilon(0.01));
    CHECK(entry.at("free").at("kd").get<double>() == Approx(2.0 * zeta * omega).epsilon(0.03));
    CHECK(entry.at("training").at("budget")[0].at("value").get<double>() <= bounds[k]);
    // The held-out objective carries its bootstrap interval, which holds it.
    const Json& test = entry.at("test").at("tuned");
    const double low = test.at("objective_interval")[0], high = test.at("objective_interval")[1];
    CHECK(low <= test.at("objective").get<double>());
    CHECK(test.at("objective").get<double>() <= high);
  }
}

TEST_CASE("front: warm starts from the tighter neighbour, which makes the front monotone",
          "[tuning][front]") {
  const Json tuned = front_tuned_json(tuned_front());
  const Json& sections = tuned.at("sections");
  for (std::size_t c = 0; c < 2; ++c) {
    double previous = HUGE_VAL;
    for (std::size_t k = 0; k < sections.size(); ++k) {
      const Json& front = sections[k].at("front");
      CHECK(front.at("warm_start_from") == (k == 0 ? Json() : Json(sections[k - 1].at("id"))));
      const Json& entry = sections[k].at("controllers")[c];
      // A warm point spends the front's smaller budget of evaluations: 12 + 80, not 60 + 80.
      CHECK(entry.at("evaluations").get<long long>() <= (k == 0 ? 140 : 92));
      // Its first candidate is the neighbour's optimum, feasible under the looser bound, so
      // the objective can only fall.
      const double objective = entry.at("training").at("objective").get<double>();
      CHECK(objective <= previous);
      previous = objective;
    }
  }
}

TEST_CASE("front: shards of whole fronts merge into the unsharded files, and the outputs",
          "[tuning][front][cli]") {
  const auto& whole = tuned_front();
  const auto sharded = test::scratch_directory("front-sharded") / "out";
  for (const char* shard : {"2/2", "1/2"}) {
    REQUIRE(test::ctrlbench_command(
                {"tune", kFrontSuite, "--out", sharded.string(), "--shard", shard, "-q"})
                .code == cli::kSuccess);
  }
  // A controller's front is one unit: the second shard holds PD's three points.
  const Json second = Json::parse(test::file_text(sharded / "tuned-2-of-2.json"));
  for (const auto& section : second.at("sections")) {
    REQUIRE(section.at("controllers").size() == 1);
    CHECK(section.at("controllers")[0].at("type") == "pd");
  }
  REQUIRE(test::ctrlbench_command({"tune", kFrontSuite, "--out", sharded.string(), "--merge", "-q"})
              .code == cli::kSuccess);
  for (const char* file :
       {"tuned.json", "history.jsonl", "comparison.md", "index.html", "front-peak.svg"}) {
    INFO(file);
    CHECK(test::file_text(sharded / file) == test::file_text(whole / file));
  }
  // The front's table: a row per controller and bound, through `ctrlbench table`.
  const auto table = test::ctrlbench_command(
      {"table", (whole / "tuned.json").string(), "--section", "peak", "--format", "csv"});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(std::count(table.out.begin(), table.out.end(), '\n') == 1 + 6);
  CHECK_THAT(table.out, Catch::Contains("bound on peak_torque"));
  // The figure through `ctrlbench plot`, the same bytes as the tuning wrote.
  const auto figures = test::scratch_directory("front-plot") / "figures";
  const auto plotted =
      test::ctrlbench_command({"plot", (whole / "tuned.json").string(), "--out", figures.string()});
  REQUIRE(plotted.code == cli::kSuccess);
  CHECK(test::file_text(figures / "front-peak.svg") == test::file_text(whole / "front-peak.svg"));
  const std::string svg = test::file_text(whole / "front-peak.svg");
  CHECK(std::count(svg.begin(), svg.end(), '\n') > 10);
  CHECK_THAT(svg, Catch::Contains("computed-torque") && Catch::Contains("<circle"));
  CHECK_THAT(test::file_text(whole / "index.html"), Catch::Contains("id=\"front-peak\""));
}

TEST_CASE("front: bad fronts and a warm point without its neighbour are refused",
          "[tuning][front][cli]") {
  const auto refused = [](const std::string& suite, const std::string& expected,
                          std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"tune", suite, "--out",
                                     (test::scratch_directory("front-refused") / "out").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto result = test::ctrlbench_command(args);
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(expected));
  };
  refused(edited_front_suite("decreasing",
                             [](Json& s) {
                               s["tuning"]["budget"][0]["at_most"] = {8, 4};
                             }),
          "tuning.budget[0].at_most[1]: 4 after 8; allowed: increasing bounds");
  refused(edited_front_suite("single", [](Json& s) { s["tuning"]["budget"][0]["at_most"] = {8}; }),
          "a front of 1 bounds; allowed: 2 to 32");
  refused(edited_front_suite("no-front", [](Json& s) { s["tuning"]["budget"][0]["at_most"] = 8; }),
          "tuning.front: a front's settings without a front");
  refused(edited_front_suite(
              "two-fronts",
              [](Json& s) {
                s["tuning"]["budget"].push_back({{"metric", "torque_energy"}, {"at_most", {1, 2}}});
              }),
          "a second budget front");
  // A front's id selects all its points: the same entries as the whole tuning.
  const auto selected = test::scratch_directory("front-selected") / "out";
  REQUIRE(test::ctrlbench_command({"tune", kFrontSuite, "--sections", "peak", "--controllers", "pd",
                                   "--out", selected.string(), "-q"})
              .code == cli::kSuccess);
  const Json whole = front_tuned_json(tuned_front());
  const Json alone = front_tuned_json(selected);
  REQUIRE(alone.at("sections").size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(alone.at("sections")[k].at("controllers")[0] ==
          whole.at("sections")[k].at("controllers")[1]);
  }
  refused(kFrontSuite,
          "the front point 'peak-8' of 'computed-torque' starts from its neighbour "
          "'peak-4', which is not selected",
          {"--sections", "peak-8"});
}
