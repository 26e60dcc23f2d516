// The control update and the ODE right-hand side allocate nothing once configured.
#include <catch2/catch.hpp>

#include <functional>

#include "controllers/aptbc.hpp"
#include "core/control/controller.hpp"
#include "core/diagnostics/allocation_counter.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/actuator.hpp"
#include "core/sim/closed_loop_system.hpp"
#include "core/sim/odeint.hpp"
#include "core/sim/trajectory_log.hpp"
#include "plants/two_link_arm.hpp"

using namespace ctrlbench;
using ctrlbench::AllocationCounter;

namespace {

struct PaperLoop {
  Plant plant{std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true())};
  AptbcController controller;
  std::unique_ptr<ReferenceTrajectory> reference = ReferenceRegistry::instance().create("paper");
  std::unique_ptr<Disturbance> disturbance = DisturbanceRegistry::instance().create("paper");

  PaperLoop() {
    const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
    controller.configure(controller.schema().resolve(nullptr, "", 2), nominal);
    reference->configure(nlohmann::json::object(), 2);
    disturbance->configure(nlohmann::json::object(), 2);
  }
};

}  // namespace

TEST_CASE("allocation counter sees allocations", "[allocation]") {
  AllocationCounter counter;
  std::vector<double> v(100);
  Vector eigen_vector(50);
  auto p = std::make_unique<int>(3);
  CHECK(counter.count() >= 3);
  (void)v;
  (void)eigen_vector;
}

TEST_CASE("aptbc: compute() makes no heap allocation", "[allocation][aptbc]") {
  PaperLoop loop;
  ReferenceSample ref(2);
  Vector q(2), dq(2), xc(2), u(2), dxc(2);
  std::size_t allocations = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) {
      const double t = 1e-3 * k;
      loop.reference->evaluate(t, ref);
      q << 1.0 + 0.3 * std::sin(t), 1.0 - 0.2 * std::cos(3 * t);
      dq << 0.1 * k, -0.05 * k;
      xc << 0.01 * k, (k % 7) - 2.0;  // negative estimates too: the clamping branch
      const ControllerInput in{t, q, dq, ref, xc};
      ControllerOutput out{u, dxc};
      loop.controller.compute(in, out);
    }
    allocations = counter.count();
  }
  CHECK(allocations == 0);
  CHECK(u.allFinite());
}

TEST_CASE("closed loop: the ODE right-hand side and an RK4 step make no heap allocation",
          "[allocation][sim]") {
  PaperLoop loop;
  ClosedLoopSystem system(loop.plant, loop.controller, *loop.reference, *loop.disturbance);
  OdeState x{1.0, 1.0, 0.1, 0.1, 0.0, 0.0};
  OdeState dxdt(x.size());
  boost::numeric::odeint::runge_kutta4<OdeState> stepper;
  stepper.do_step(std::ref(system), x, 0.0, 1e-4);  // odeint sizes its stage buffers here
  const Vector commanded = Eigen::Vector2d(3.0, -1.0);
  std::size_t continuous = 0, sampled = 0, stepping = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) system(x, dxdt, 1e-4 * k);
    continuous = counter.count();
  }
  system.start(SimulationMode::kSampledData);
  system.actuator().hold(commanded);
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) system(x, dxdt, 1e-4 * k);
    sampled = counter.count();
  }
  system.start(SimulationMode::kContinuous);
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) stepper.do_step(std::ref(system), x, 1e-4 * k, 1e-4);
    stepping = counter.count();
  }
  CHECK(continuous == 0);
  CHECK(sampled == 0);
  CHECK(stepping == 0);
  CHECK(std::isfinite(x[0]));
}

TEST_CASE("trajectory log: appending within the reserved size makes no allocation",
          "[allocation]") {
  TrajectoryLog log(2, {"a", "b"}, {"s"}, 100);
  ReferenceSample ref(2);
  const Vector v2 = Vector::Ones(2), v1 = Vector::Ones(1);
  AllocationCounter counter;
  for (int k = 0; k < 100; ++k) log.append(0.01 * k, v2, v2, ref, v2, v2, v2, v1);
  CHECK(counter.count() == 0);
}

TEST_CASE("every registered controller's update makes no heap allocation",
          "[allocation][baselines]") {
  const TwoLinkArm nominal(TwoLinkArmParameters::paper_nominal());
  auto reference = ReferenceRegistry::instance().create("paper");
  reference->configure(nlohmann::json::object(), 2);
  for (const auto& name : ControllerRegistry::instance().names()) {
    auto controller = ControllerRegistry::instance().create(name);
    controller->configure(controller->schema().resolve(nullptr, "", 2), nominal);
    ReferenceSample ref(2);
    Vector q(2), dq(2), u(2), xc = Vector::Zero(controller->state_size()),
                              dxc = Vector::Zero(controller->state_size());
    Vector signals = Vector::Zero(static_cast<Eigen::Index>(controller->signal_names().size()));
    std::size_t allocations = 0;
    {
      AllocationCounter counter;
      for (int k = 0; k < 500; ++k) {
        const double t = 2e-3 * k;
        reference->evaluate(t, ref);
        // Errors of both signs, through zero and through the boundary layers.
        q << ref.qd[0] + 0.5 * std::cos(0.05 * k), ref.qd[1] - 0.3 * std::sin(0.07 * k);
        dq << ref.dqd[0] + 0.2 * std::sin(0.03 * k), ref.dqd[1];
        if (k == 250) q = ref.qd;  // zero error exactly
        const ControllerInput in{t, q, dq, ref, xc};
        ControllerOutput out{u, dxc};
        controller->compute(in, out);
      }
      allocations = counter.count();
    }
    INFO(name);
    CHECK(allocations == 0);
    CHECK(u.allFinite());
  }
}

TEST_CASE("closed loop with an actuator limit makes no heap allocation", "[allocation][sim]") {
  PaperLoop loop;
  SimulationSettings settings;
  settings.torque_limit = {50.0, 50.0};
  settings.torque_rate_limit = {2000.0, 2000.0};
  ClosedLoopSystem system(loop.plant, loop.controller, *loop.reference, *loop.disturbance,
                          Actuator(2, settings));
  OdeState x{3.0, -2.0, 0.1, 0.1, 0.0, 0.0};
  OdeState dxdt(x.size());
  std::size_t continuous = 0, sampled = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) system(x, dxdt, 1e-4 * k);
    continuous = counter.count();
  }
  system.start(SimulationMode::kSampledData);
  Vector commanded(2);
  {
    AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) {
      commanded << 80.0 * std::sin(0.01 * k), -60.0;
      system.actuator().hold(commanded);
      system(x, dxdt, 1e-4 * k);
    }
    sampled = counter.count();
  }
  CHECK(continuous == 0);
  CHECK(sampled == 0);
}

TEST_CASE("the actuator: saturating and holding make no heap allocation", "[allocation][sim]") {
  SimulationSettings settings;
  settings.torque_limit = {50.0, 40.0};
  settings.torque_rate_limit = {1000.0, 1000.0};
  Actuator actuator(2, settings);
  Vector commanded(2), delivered(2);
  AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    commanded << 120.0 * std::cos(0.01 * k), -7.0;
    actuator.saturate(commanded, delivered);
    actuator.hold(commanded);
  }
  actuator.release();
  CHECK(counter.count() == 0);
  CHECK(actuator.held().isZero());
}
