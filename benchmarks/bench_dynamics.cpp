// Cost against DOF (2, 3, 6, 7) of one forward-dynamics evaluation ddq = M^-1 (tau - C dq - G)
// and of one closed-loop RK4 step (four right-hand sides, APTBC inside), for the analytic
// two-link arm, the recursive algorithms (plants/serial_chain, the URDF arms' default) and KDL
// on the shipped URDF arms, and MuJoCo on their MJCF twins (mj_forward, and a whole mj_step),
// measured side by side in one run.
#include <benchmark/benchmark.h>

#include <initializer_list>
#include <memory>
#include <string>

#include "core/control/controller.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/closed_loop_system.hpp"
#include "core/sim/odeint.hpp"
#include "fixture_cache.hpp"
#include "plants/two_link_arm.hpp"
#include "support/shipped_arms.hpp"

namespace {

using namespace ctrlbench;
using ctrlbench::bench::cached;

/// The paper's arm from its URDF and the shipped n-DOF arms, by DOF.
const test::ShippedArm& arm_with_dof(Eigen::Index dof) {
  static const test::ShippedArm kPaperArm = [] {
    test::ShippedArm a;
    a.name = "two_link_arm";
    a.urdf = std::string(CTRLBENCH_SOURCE_DIR) + "/plants/models/two_link_arm.urdf";
    a.mjcf = std::string(CTRLBENCH_SOURCE_DIR) + "/plants/models/two_link_arm.xml";
    a.urdf_params = {{"armature", 5}, {"gravity", {0, -9.8, 0}}};
    a.lower = {-3, -3};
    a.upper = {3, 3};
    return a;
  }();
  if (dof == 2) return kPaperArm;
  for (const auto& a : test::shipped_arms()) {
    if (static_cast<Eigen::Index>(a.lower.size()) == dof) return a;
  }
  throw std::out_of_range("no shipped arm with that DOF");
}

/// Registers name/<dof> for each DOF as a benchmark without arguments: Google Benchmark 1.7
/// copies a benchmark's arguments inside its allocation-counting pass, which the floor measured
/// in bench_main.cpp (on an argument-free benchmark) does not cover.
bool register_by_dof(const std::string& name, void (*body)(benchmark::State&, Eigen::Index),
                     std::initializer_list<Eigen::Index> dofs) {
  for (const Eigen::Index dof : dofs) {
    benchmark::RegisterBenchmark((name + "/" + std::to_string(dof)).c_str(),
                                 [body, dof](benchmark::State& state) { body(state, dof); });
  }
  return true;
}

/// A plant and its buffers, built on a benchmark's first call and kept: the allocation-counting
/// pass of the memory manager then sees the timed body alone.
struct DynamicsFixture {
  std::unique_ptr<Plant> plant;
  Vector q0, q, dq, tau, ddq;

  explicit DynamicsFixture(std::unique_ptr<RigidBodyModel> model)
      : plant(std::make_unique<Plant>(std::move(model))) {
    const Eigen::Index n = plant->dof();
    q0 = Vector::LinSpaced(n, 0.1, 0.9);
    q = q0;
    dq = Vector::LinSpaced(n, -1.0, 1.0);
    tau = Vector::Ones(n);
    ddq = Vector::Zero(n);
  }
};

void forward_dynamics(benchmark::State& state, DynamicsFixture& f) {
  for (auto _ : state) {
    f.plant->forward_dynamics(0.0, f.q, f.dq, f.tau, f.ddq);
    benchmark::DoNotOptimize(f.ddq.data());
    f.q[0] += 1e-9;  // a new state each time: nothing to cache
    benchmark::ClobberMemory();
  }
}

void BM_ForwardDynamics_Analytic(benchmark::State& state, Eigen::Index /*dof: 2*/) {
  forward_dynamics(state, cached<DynamicsFixture>("analytic", [] {
                     return std::make_unique<DynamicsFixture>(
                         std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()));
                   }));
}
const bool kBM_ForwardDynamics_Analytic =
    register_by_dof("BM_ForwardDynamics_Analytic", BM_ForwardDynamics_Analytic, {2});

/// The URDF arm's model with "dynamics": "kdl".
std::unique_ptr<RigidBodyModel> kdl_model(const test::ShippedArm& arm) {
  return test::urdf_model(arm, {{"dynamics", "kdl"}});
}

void BM_ForwardDynamics_Recursive(benchmark::State& state, Eigen::Index dof) {
  forward_dynamics(state, cached<DynamicsFixture>("recursive" + std::to_string(dof), [dof] {
                     return std::make_unique<DynamicsFixture>(test::urdf_model(arm_with_dof(dof)));
                   }));
}
const bool kBM_ForwardDynamics_Recursive =
    register_by_dof("BM_ForwardDynamics_Recursive", BM_ForwardDynamics_Recursive, {2, 3, 6, 7});

/// The recursive model without its articulated-body forward dynamics: the Plant then forms ddq
/// from M by CRBA, C dq + G by one RNEA pass and a Cholesky solve, the alternative to ABA.
class CrbaCholeskyModel final : public RigidBodyModel {
 public:
  explicit CrbaCholeskyModel(std::unique_ptr<RigidBodyModel> model) : model_(std::move(model)) {}
  Eigen::Index dof() const override { return model_->dof(); }
  void mass_matrix(const ConstVectorRef& q, MatrixRef mass) const override {
    model_->mass_matrix(q, mass);
  }
  void coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                       MatrixRef coriolis) const override {
    model_->coriolis_matrix(q, dq, coriolis);
  }
  void coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq, const ConstVectorRef& v,
                        VectorRef out) const override {
    model_->coriolis_product(q, dq, v, out);
  }
  void gravity(const ConstVectorRef& q, VectorRef gravity) const override {
    model_->gravity(q, gravity);
  }
  double potential_energy(const ConstVectorRef& q) const override {
    return model_->potential_energy(q);
  }
  std::unique_ptr<RigidBodyModel> clone() const override {
    return std::make_unique<CrbaCholeskyModel>(model_->clone());
  }
  DirectMethods direct_methods() const override { return {.inverse_dynamics = true}; }
  SolverStatus inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& a, VectorRef tau) const override {
    return model_->inverse_dynamics(q, dq, a, tau);
  }

 private:
  std::unique_ptr<RigidBodyModel> model_;
};

void BM_ForwardDynamics_RecursiveCrbaCholesky(benchmark::State& state, Eigen::Index dof) {
  forward_dynamics(state, cached<DynamicsFixture>("crba" + std::to_string(dof), [dof] {
                     return std::make_unique<DynamicsFixture>(std::make_unique<CrbaCholeskyModel>(
                         test::urdf_model(arm_with_dof(dof))));
                   }));
}
const bool kBM_ForwardDynamics_RecursiveCrbaCholesky = register_by_dof(
    "BM_ForwardDynamics_RecursiveCrbaCholesky", BM_ForwardDynamics_RecursiveCrbaCholesky,
    {2, 3, 6, 7});

void BM_ForwardDynamics_Kdl(benchmark::State& state, Eigen::Index dof) {
  forward_dynamics(state, cached<DynamicsFixture>("kdl" + std::to_string(dof), [dof] {
                     return std::make_unique<DynamicsFixture>(kdl_model(arm_with_dof(dof)));
                   }));
}
const bool kBM_ForwardDynamics_Kdl =
    register_by_dof("BM_ForwardDynamics_Kdl", BM_ForwardDynamics_Kdl, {2, 3, 6, 7});

/// One closed-loop RK4 step of 0.1 ms with APTBC (configured on the nominal model) tracking a
/// sinusoid about the arm's mid-range posture, with everything built once.
struct ClosedLoopFixture {
  std::unique_ptr<Plant> plant;
  std::unique_ptr<RigidBodyModel> nominal;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<ReferenceTrajectory> reference;
  std::unique_ptr<Disturbance> none;
  std::unique_ptr<ClosedLoopSystem> system;
  OdeState x0, x;
  boost::numeric::odeint::runge_kutta4<OdeState> stepper;
  double t = 0.0;

  ClosedLoopFixture(std::unique_ptr<RigidBodyModel> truth, std::unique_ptr<RigidBodyModel> model)
      : plant(std::make_unique<Plant>(std::move(truth))), nominal(std::move(model)) {
    const Eigen::Index n = plant->dof();
    const auto size = static_cast<std::size_t>(n);
    controller = ControllerRegistry::instance().create("aptbc");
    controller->configure(controller->schema().resolve(nullptr, "params", size), *nominal);
    reference = ReferenceRegistry::instance().create("sinusoid");
    reference->configure(reference->schema().resolve({{"amplitude", 0.2}}, "params", size), n);
    none = DisturbanceRegistry::instance().create("none");
    system = std::make_unique<ClosedLoopSystem>(*plant, *controller, *reference, *none);
    x0.assign(system->state_size(), 0.0);
    Vector xc0 = Vector::Zero(controller->state_size());
    controller->initial_state(xc0);
    std::copy(xc0.data(), xc0.data() + xc0.size(), x0.begin() + 2 * n);
    x = x0;
    stepper.do_step(std::ref(*system), x, 0.0, 1e-4);  // sizes odeint's stage buffers
    x = x0;
  }
};

void closed_loop_step(benchmark::State& state, ClosedLoopFixture& f) {
  for (auto _ : state) {
    f.stepper.do_step(std::ref(*f.system), f.x, f.t, 1e-4);
    f.t += 1e-4;
    if (f.t > 1.0) {
      std::copy(f.x0.begin(), f.x0.end(), f.x.begin());
      f.t = 0.0;
    }
    benchmark::DoNotOptimize(f.x.data());
  }
}

void BM_ClosedLoopRk4Step_Aptbc_Analytic(benchmark::State& state, Eigen::Index /*dof: 2*/) {
  closed_loop_step(state, cached<ClosedLoopFixture>("analytic", [] {
                     return std::make_unique<ClosedLoopFixture>(
                         std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_true()),
                         std::make_unique<TwoLinkArm>(TwoLinkArmParameters::paper_nominal()));
                   }));
}
const bool kBM_ClosedLoopRk4Step_Aptbc_Analytic = register_by_dof(
    "BM_ClosedLoopRk4Step_Aptbc_Analytic", BM_ClosedLoopRk4Step_Aptbc_Analytic, {2});

void BM_ClosedLoopRk4Step_Aptbc_Recursive(benchmark::State& state, Eigen::Index dof) {
  closed_loop_step(state, cached<ClosedLoopFixture>("recursive" + std::to_string(dof), [dof] {
                     const auto& arm = arm_with_dof(dof);
                     return std::make_unique<ClosedLoopFixture>(test::urdf_model(arm),
                                                                test::urdf_model(arm));
                   }));
}
const bool kBM_ClosedLoopRk4Step_Aptbc_Recursive = register_by_dof(
    "BM_ClosedLoopRk4Step_Aptbc_Recursive", BM_ClosedLoopRk4Step_Aptbc_Recursive, {2, 3, 6, 7});

void BM_ClosedLoopRk4Step_Aptbc_Kdl(benchmark::State& state, Eigen::Index dof) {
  closed_loop_step(state, cached<ClosedLoopFixture>("kdl" + std::to_string(dof), [dof] {
                     const auto& arm = arm_with_dof(dof);
                     return std::make_unique<ClosedLoopFixture>(kdl_model(arm), kdl_model(arm));
                   }));
}
const bool kBM_ClosedLoopRk4Step_Aptbc_Kdl =
    register_by_dof("BM_ClosedLoopRk4Step_Aptbc_Kdl", BM_ClosedLoopRk4Step_Aptbc_Kdl, {2, 3, 6, 7});

#if CTRLBENCH_HAS_MUJOCO
void BM_ForwardDynamics_Mujoco(benchmark::State& state, Eigen::Index dof) {
  forward_dynamics(state, cached<DynamicsFixture>("mujoco" + std::to_string(dof), [dof] {
                     return std::make_unique<DynamicsFixture>(test::mjcf_model(arm_with_dof(dof)));
                   }));
}
const bool kBM_ForwardDynamics_Mujoco =
    register_by_dof("BM_ForwardDynamics_Mujoco", BM_ForwardDynamics_Mujoco, {2, 3, 6, 7});

/// One mj_step at the twin's timestep (RK4, 0.5 ms) with the torque held.
void BM_EngineStep_Mujoco(benchmark::State& state, Eigen::Index dof) {
  DynamicsFixture& f = cached<DynamicsFixture>("mujoco" + std::to_string(dof), [dof] {
    return std::make_unique<DynamicsFixture>(test::mjcf_model(arm_with_dof(dof)));
  });
  f.q = f.q0;
  f.dq.setZero();
  f.tau.setZero();
  long long steps = 0;
  for (auto _ : state) {
    f.plant->engine_step(0.0, f.q, f.dq, f.tau);
    if (++steps % 2000 == 0) {  // one second of free motion, then start again
      f.q = f.q0;
      f.dq.setZero();
    }
    benchmark::DoNotOptimize(f.q.data());
  }
  f.tau.setOnes();
}
const bool kBM_EngineStep_Mujoco =
    register_by_dof("BM_EngineStep_Mujoco", BM_EngineStep_Mujoco, {2, 3, 6, 7});

void BM_ClosedLoopRk4Step_Aptbc_Mujoco(benchmark::State& state, Eigen::Index dof) {
  closed_loop_step(state, cached<ClosedLoopFixture>("mujoco" + std::to_string(dof), [dof] {
                     const auto& arm = arm_with_dof(dof);
                     return std::make_unique<ClosedLoopFixture>(test::mjcf_model(arm),
                                                                test::urdf_model(arm));
                   }));
}
const bool kBM_ClosedLoopRk4Step_Aptbc_Mujoco = register_by_dof(
    "BM_ClosedLoopRk4Step_Aptbc_Mujoco", BM_ClosedLoopRk4Step_Aptbc_Mujoco, {2, 3, 6, 7});
#endif

}  // namespace
