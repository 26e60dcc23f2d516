// The library API's runs from code: a RunBuilder run equals the suite file's run it mirrors,
// key for key once resolved and number for number once run, and bad values from code are
// refused with the suite reader's own messages.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/run/run_api.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

/// benchmarks/suites/paper.json's run ic-0.6, written out in code key by key from the file's
/// "defaults" and the run's own entry.
RunBuilder paper_run_ic_06() {
  RunBuilder builder("ic-0.6");
  builder.plant("two-link-arm", {{"m1", 1.2}, {"m2", 0.4}}, {{"m1", 1.5}, {"m2", 0.5}})
      .controller("aptbc", {{"Ts", 5},
                            {"b", 1.5},
                            {"gamma", 5.0 / 13.0},
                            {"beta1", 1},
                            {"beta2", 1},
                            {"tau", 2},
                            {"lambda", 1},
                            {"varpi", 1e-5},
                            {"k3", 0.5},
                            {"h3", 0.5},
                            {"kappa", 0.4}})
      .reference("paper")
      .disturbance("paper")
      .initial_state({0.6, 0.6}, {0.1, 0.1})
      .horizon(10)
      .integrator("rk4", 1e-4)
      .log_period(1e-3)
      .set("group", "figures-2-4")
      .set("mode", "continuous");
  builder.set("metrics", {{"settling_bands", {0.01, 0.001}}, {"steady_window_start", 5}});
  return builder;
}

}  // namespace

TEST_CASE("run builder: the paper's run from code resolves as the suite file's run", "[api][run]") {
  const Suite suite = load_suite(test::source_path("benchmarks/suites/paper.json"));
  const RunSpec* from_file = suite.find("ic-0.6");
  REQUIRE(from_file != nullptr);
  const RunSpec from_code = paper_run_ic_06().build();
  const nlohmann::json a = from_file->resolved_json();
  const nlohmann::json b = from_code.resolved_json();
  CHECK(a == b);
}

TEST_CASE("run builder: the run from code gives the file's run number for number",
          "[api][run][sim]") {
  const Suite suite = load_suite(test::source_path("benchmarks/suites/paper.json"));
  RunBuilder builder = paper_run_ic_06();
  builder.horizon(1).set("metrics",
                         {{"settling_bands", {0.01, 0.001}}, {"steady_window_start", 0.5}});
  RunSpec from_file = *suite.find("ic-0.6");
  from_file.settings.horizon = 1;
  from_file.steady_window_start = 0.5;
  const RunResult a = execute_run(from_file);
  const RunResult b = execute_run(builder.build());
  REQUIRE(a.status == RunStatus::kOk);
  REQUIRE(b.status == RunStatus::kOk);
  CHECK(a.metrics == b.metrics);
  REQUIRE(a.log->size() == b.log->size());
  CHECK(a.log->q()(static_cast<Eigen::Index>(a.log->size()) - 1, 0) ==
        b.log->q()(static_cast<Eigen::Index>(b.log->size()) - 1, 0));
  // A metric read by its table name is the number in the metrics object.
  const MetricValue peak = read_metric("peak_torque", b.metrics);
  REQUIRE(peak.kind == MetricValue::Kind::kValue);
  CHECK(peak.value == b.metrics.at("peak_torque").at("max").get<double>());
}

TEST_CASE("run builder: bad values from code get the suite reader's messages", "[api][errors]") {
  const auto message = [](const RunBuilder& builder) {
    try {
      builder.build();
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const auto base = [] {
    RunBuilder b("r");
    b.initial_state({1.0, 1.0}).horizon(1);
    return b;
  };
  CHECK_THAT(message(base().controller("aptbc", {{"Ts", -1.0}})),
             Catch::Contains("<code>") && Catch::Contains("controller.params.Ts"));
  CHECK_THAT(message(base().controller("aptbcc")),
             Catch::Contains("unknown controller 'aptbcc'") && Catch::Contains("aptbc"));
  CHECK_THAT(message(base().controller("pd").initial_state({1.0, 1.0, 1.0})),
             Catch::Contains("initial_state.q"));
  CHECK_THAT(message(RunBuilder("bad id!").controller("pd").initial_state({1.0, 1.0})),
             Catch::Contains("id"));
}
