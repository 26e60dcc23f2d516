// The simulator: logged torque aligned with the logged state, and RK4 against an independent
// adaptive Dormand-Prince integration of the same closed loop.
#include <catch2/catch.hpp>

#include "controllers/aptbc.hpp"
#include "core/execute/run_executor.hpp"
#include "core/suite/suite.hpp"
#include "plants/two_link_arm.hpp"
#include "support/suite_runs.hpp"

using namespace ctrlbench;

namespace {

RunSpec paper_run(const std::string& integrator_json) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"runs": [{"id": "r",
      "controller": {"type": "aptbc", "params": {"kappa": 0.4}}, "disturbance": {"type": "paper"},
      "initial_state": {"q": [1, 1], "dq": [0.1, 0.1]}, "horizon": 3,
      "integrator": )" + integrator_json + "}]}");
  return parse_suite(doc, "inline.json").runs[0];
}

}  // namespace

TEST_CASE("simulator: logged u is the controller's output at the logged state", "[sim]") {
  const auto& r = ctrlbench::test::shipped_suite("paper").result("ic-1.0");
  const auto& log = *r.log;
  AptbcController controller;
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  controller.configure(controller.schema().resolve({{"kappa", 0.4}}, "", 2), nominal);
  ReferenceSample ref(2);
  Vector u(2), ds(2);
  for (Eigen::Index k : {Eigen::Index{0}, Eigen::Index{1}, Eigen::Index{777}, Eigen::Index{5000},
                         Eigen::Index{10000}}) {
    ref.qd = log.qd().row(k).transpose();
    ref.dqd = log.dqd().row(k).transpose();
    const double t = log.time()[static_cast<std::size_t>(k)];
    // ddqd of the paper's reference, written out: not logged, not needed elsewhere.
    ref.ddqd << -1.4 * std::exp(-t) + 5.6 * std::exp(-4 * t), std::exp(-t) - 4 * std::exp(-4 * t);
    const Vector q = log.q().row(k).transpose(), dq = log.dq().row(k).transpose();
    const Vector xc = log.controller_state().row(k).transpose();
    const ControllerInput in{t, q, dq, ref, xc};
    ControllerOutput out{u, ds};
    controller.compute(in, out);
    INFO("sample " << k);
    CHECK((u - log.torque().row(k).transpose()).norm() <= 1e-12 * u.norm());
  }
}

TEST_CASE("simulator: RK4 at 1e-4 s agrees with adaptive Dormand-Prince at tight tolerance",
          "[sim]") {
  const RunResult rk4 = execute_run(paper_run(R"({"type": "rk4", "dt": 1e-4})"));
  const RunResult dp = execute_run(
      paper_run(R"({"type": "dopri5", "dt": 1e-4, "abs_tol": 1e-10, "rel_tol": 1e-10})"));
  REQUIRE(rk4.status == RunStatus::kOk);
  REQUIRE(dp.status == RunStatus::kOk);
  REQUIRE(rk4.log->size() == dp.log->size());
  const double q_gap = (rk4.log->q() - dp.log->q()).cwiseAbs().maxCoeff();
  const double dq_gap = (rk4.log->dq() - dp.log->dq()).cwiseAbs().maxCoeff();
  INFO("max |q_rk4 - q_dp| = " << q_gap << ", max |dq_rk4 - dq_dp| = " << dq_gap);
  CHECK(q_gap < 1e-6);
  CHECK(dq_gap < 1e-4);
  // The adaptive integrator really adapted: its step count differs from RK4's fixed 30000.
  CHECK(rk4.outcome.integrator_steps == 30000);
  CHECK(dp.outcome.integrator_steps != 30000);
}
