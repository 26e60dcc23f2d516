// The shipped suites of the URDF arms (robots.json: the planar three-link arm, the PUMA 560 and
// the Panda under every law, exact and perturbed; mujoco.json, whose nominal model is a URDF arm)
// give the same metrics with the recursive dynamics, their default, as with KDL's, as far as
// the runs themselves allow. The two implementations differ in the last bits of every step, and a
// run carries such differences along as far as its own sensitivity goes: a run that quantizes
// its measurements or chatters, or a law whose gain grows without bound as the error vanishes
// (sig^(1-g), tanh(e abar / 1e-5)), can turn a last-bit difference at every step into a visibly
// different steady state, and a metric such as the torque's total variation sums every such
// difference. So each run is also measured against itself, with KDL and four perturbations of
// last-bit size: gravity 1e-14 larger, gravity 1e-14 smaller, the initial angles 1e-14 larger,
// and the nominal model's masses, centres of mass and inertias off by seeded factors within
// 1e-14. One probe alone does not reach every joint (gravity hardly acts on a wrist roll), so the
// run's sensitivity is the largest of the four. The recursive run must then agree with KDL's to
// 1e-9 relative on every metric, or, in a run whose sensitivity exceeds 1e-10, to within ten
// times that sensitivity (docs/dynamics.md, How it is checked).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/suite.hpp"
#include "support/suite_runs.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

/// The largest relative difference between two metric documents' numbers.
double largest_relative_difference(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return x == y ? 0.0 : std::abs(x - y) / std::max(std::abs(x), std::abs(y));
  }
  double largest = 0.0;
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (b.contains(key)) largest = std::max(largest, largest_relative_difference(value, b[key]));
    }
  } else if (a.is_array() && b.is_array()) {
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      largest = std::max(largest, largest_relative_difference(a[i], b[i]));
    }
  }
  return largest;
}

/// A last-bit change of a suite's URDF arms or initial states, the size of the rounding
/// differences between two implementations of the same dynamics.
enum class LastBitProbe { none, gravity_up, gravity_down, initial_angles, nominal_inertias };

constexpr double kLastBit = 1e-14;

bool is_urdf_arm(const nlohmann::json& node) {
  return node.is_object() && node.contains("file") && node["file"].is_string() &&
         node["file"].get<std::string>().ends_with(".urdf");
}

/// Sets "dynamics": "kdl" on every URDF arm of `node` (each plant's true and nominal model) and
/// applies `probe` to them.
void use_kdl(nlohmann::json& node, LastBitProbe probe) {
  if (node.is_object()) {
    if (is_urdf_arm(node)) {
      node["dynamics"] = "kdl";
      const double factor = probe == LastBitProbe::gravity_up     ? 1.0 + kLastBit
                            : probe == LastBitProbe::gravity_down ? 1.0 - kLastBit
                                                                  : 1.0;
      if (node.contains("gravity")) {
        for (auto& g : node["gravity"]) g = g.get<double>() * factor;
      }
    }
    if (probe == LastBitProbe::nominal_inertias && node.contains("nominal") &&
        is_urdf_arm(node["nominal"])) {
      auto& nominal = node["nominal"];
      for (const char* spread : {"mass_spread", "com_spread", "inertia_spread"}) {
        nominal[spread] = kLastBit;
      }
      nominal["spread_seed"] = 7;
    }
    for (auto& [key, value] : node.items()) use_kdl(value, probe);
  } else if (node.is_array()) {
    for (auto& value : node) use_kdl(value, probe);
  }
}

/// The shipped suite `name` with KDL's dynamics under `probe`, written to a scratch folder with
/// its model paths made absolute.
Suite suite_with_kdl(const std::string& name, LastBitProbe probe) {
  const auto source = test::source_path("benchmarks/suites/" + name + ".json");
  nlohmann::json document = nlohmann::json::parse(test::file_text(source));
  use_kdl(document, probe);
  if (probe == LastBitProbe::initial_angles) {  // the suite's default and every run's own
    auto move_angles = [](nlohmann::json& holder) {
      if (!holder.contains("initial_state")) return;
      for (auto& q : holder["initial_state"]["q"]) q = q.get<double>() * (1.0 + kLastBit);
    };
    if (document.contains("defaults")) move_angles(document["defaults"]);
    for (auto& run : document["runs"]) move_angles(run);
  }
  const auto file =
      test::scratch_directory(fmt::format("kdl-{}-{}", static_cast<int>(probe), name)) /
      (name + ".json");
  std::string text = document.dump(1);
  const std::string from = "\"../../plants/models/";
  const std::string to = "\"" + test::source_path("plants/models").string() + "/";
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  std::ofstream(file) << text;
  return load_suite(file);
}

}  // namespace

TEST_CASE("serial chain: the shipped URDF-arm suites give KDL's metrics to their last bit",
          "[serial_chain][arms][shipped][long]") {
  for (const std::string name : {"robots", "mujoco"}) {
    INFO(name);
    const test::SuiteRuns& recursive = test::shipped_suite(name);
    const Suite kdl = suite_with_kdl(name, LastBitProbe::none);
    std::vector<Suite> probed;
    for (const auto probe : {LastBitProbe::gravity_up, LastBitProbe::gravity_down,
                             LastBitProbe::initial_angles, LastBitProbe::nominal_inertias}) {
      probed.push_back(suite_with_kdl(name, probe));
    }
    REQUIRE(kdl.runs.size() == recursive.results.size());
    int insensitive = 0;
    for (std::size_t k = 0; k < kdl.runs.size(); ++k) {
      const RunSpec& spec = kdl.runs[k];
      INFO(spec.id);
      const RunResult by_kdl = execute_run(spec);
      const RunResult& by_recursion = recursive.result(spec.id);
      REQUIRE(by_kdl.status == by_recursion.status);
      const double difference = largest_relative_difference(by_recursion.metrics, by_kdl.metrics);
      double sensitivity = 0.0;
      for (const Suite& suite : probed) {
        REQUIRE(suite.runs[k].id == spec.id);
        sensitivity = std::max(
            sensitivity,
            largest_relative_difference(execute_run(suite.runs[k]).metrics, by_kdl.metrics));
      }
      INFO("largest relative difference " << difference << ", the run's own sensitivity "
                                          << sensitivity);
      if (sensitivity <= 1e-10) {
        CHECK(difference <= 1e-9);
        ++insensitive;
      } else {
        CHECK(difference <= 10.0 * sensitivity);
      }
    }
    CHECK(insensitive > 0);
  }
}
