// The shipped suites of the URDF arms (robots.json: the planar three-link arm, the PUMA 560 and
// the Panda under every law, exact and perturbed; mujoco.json, whose nominal model is a URDF arm)
// give the same metrics with the recursive dynamics, their default, as with KDL's. The two
// differ in the last bits of every step, and a run carries such differences along as far as its
// own sensitivity goes: a run that quantizes its measurements or chatters, or a law whose gain
// grows without bound as the error vanishes (sig^(1-g), tanh(e abar / 1e-5)), can turn a
// last-bit difference at every step into a visibly different steady state. So each run is also
// measured against itself, with KDL and gravity 1e-14 larger, a perturbation of the same size
// at every step. Where that changes no metric by more than 1e-12, the recursive run must agree
// with KDL's to 1e-9 relative on every metric. The sensitive runs (the quantized "real" ones, the
// chattering sliding-mode laws on the Panda) are measured and reported, not bounded: in them a
// last-bit difference reaches percents (docs/dynamics.md, How it is checked).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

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

/// Multiplies the gravity of every URDF arm of `node` (true and nominal) by `factor`.
void scale_gravity(nlohmann::json& node, double factor) {
  if (node.is_object()) {
    if (node.contains("file") && node.contains("gravity") && node["gravity"].is_array()) {
      for (auto& g : node["gravity"]) g = g.get<double>() * factor;
    }
    for (auto& [key, value] : node.items()) scale_gravity(value, factor);
  } else if (node.is_array()) {
    for (auto& value : node) scale_gravity(value, factor);
  }
}

/// Sets "dynamics": "kdl" on every URDF arm of `node` (each plant's true and nominal model).
void use_kdl(nlohmann::json& node) {
  if (node.is_object()) {
    if (node.contains("file") && node["file"].is_string() &&
        node["file"].get<std::string>().ends_with(".urdf")) {
      node["dynamics"] = "kdl";
    }
    for (auto& [key, value] : node.items()) use_kdl(value);
  } else if (node.is_array()) {
    for (auto& value : node) use_kdl(value);
  }
}

/// The shipped suite `name` with KDL's dynamics and its arms' gravity times `gravity_factor`,
/// written to a scratch folder with its URDF paths made absolute.
Suite suite_with_kdl(const std::string& name, double gravity_factor) {
  const auto source = test::source_path("benchmarks/suites/" + name + ".json");
  nlohmann::json document = nlohmann::json::parse(test::file_text(source));
  use_kdl(document);
  scale_gravity(document, gravity_factor);
  const auto file =
      test::scratch_directory(gravity_factor == 1.0 ? "kdl-" + name : "kdl-moved-" + name) /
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

TEST_CASE("serial chain: the shipped URDF-arm suites give KDL's metrics to 1e-9",
          "[serial_chain][arms][shipped][long]") {
  for (const std::string name : {"robots", "mujoco"}) {
    INFO(name);
    const test::SuiteRuns& recursive = test::shipped_suite(name);
    const Suite kdl = suite_with_kdl(name, 1.0);
    const Suite kdl_moved = suite_with_kdl(name, 1.0 + 1e-14);
    REQUIRE(kdl.runs.size() == recursive.results.size());
    int insensitive = 0;
    for (std::size_t k = 0; k < kdl.runs.size(); ++k) {
      const RunSpec& spec = kdl.runs[k];
      INFO(spec.id);
      const RunResult by_kdl = execute_run(spec);
      const RunResult& by_recursion = recursive.result(spec.id);
      REQUIRE(by_kdl.status == by_recursion.status);
      const double difference = largest_relative_difference(by_recursion.metrics, by_kdl.metrics);
      const double sensitivity =
          largest_relative_difference(execute_run(kdl_moved.runs[k]).metrics, by_kdl.metrics);
      INFO("largest relative difference " << difference << ", the run's own sensitivity "
                                          << sensitivity);
      if (sensitivity <= 1e-12) {
        CHECK(difference <= 1e-9);
        ++insensitive;
      }
    }
    CHECK(insensitive > 0);
  }
}
