#include "core/sim/closed_loop_system.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "core/diagnostics/allocation_counter.hpp"

namespace ctrlbench {
namespace {

using ConstMap = Eigen::Map<const Vector>;
using MutableMap = Eigen::Map<Vector>;

}  // namespace

ClosedLoopSystem::ClosedLoopSystem(const Plant& plant, const Controller& controller,
                                   const ReferenceTrajectory& reference,
                                   const Disturbance& disturbance)
    : ClosedLoopSystem(plant, controller, reference, disturbance, Actuator(plant.dof())) {}

ClosedLoopSystem::ClosedLoopSystem(const Plant& plant, const Controller& controller,
                                   const ReferenceTrajectory& reference,
                                   const Disturbance& disturbance, Actuator actuator)
    : plant_(plant),
      controller_(controller),
      reference_(reference),
      disturbance_(disturbance),
      n_(plant.dof()),
      m_(controller.state_size()),
      actuator_(std::move(actuator)),
      reference_cache_(ReferenceSample(plant.dof())),
      disturbance_depends_on_state_(disturbance.depends_on_state()),
      disturbance_cache_(Vector::Zero(plant.dof())),
      torque_(Vector::Zero(plant.dof())),
      state_derivative_(Vector::Zero(controller.state_size())),
      disturbance_torque_(Vector::Zero(plant.dof())),
      total_torque_(Vector::Zero(plant.dof())),
      zero_(Vector::Zero(plant.dof())) {
  if (actuator_.dof() != n_) {
    throw std::invalid_argument("the actuator has another number of joints than the plant");
  }
}

void ClosedLoopSystem::start(SimulationMode mode) {
  mode_ = mode;
  actuator_.release();
  model_status_ = {};
}

void ClosedLoopSystem::evaluate_controller(double t, const OdeState& x, VectorRef torque,
                                           VectorRef state_derivative) const {
  const ConstMap q(x.data(), n_);
  const ConstMap dq(x.data() + n_, n_);
  const ConstMap xc(x.data() + 2 * n_, m_);
  const ControllerInput in{t, q, dq, reference_at(t), xc};
  ControllerOutput out{torque, state_derivative};
  // A controller must not allocate in compute(): count what it does (a thread-local read on
  // each side), so a run reports it instead of passing silently.
  const std::size_t allocations_before = thread_allocations();
  // A throwing controller breaks its contract; the run becomes an error that says when. (The
  // handler costs nothing until something throws.)
  try {
    controller_.compute(in, out);
  } catch (const std::exception& error) {
    throw std::runtime_error(fmt::format("controller '{}' threw in compute() at t = {} s: {}",
                                         controller_.name(), t, error.what()));
  } catch (...) {
    throw std::runtime_error(
        fmt::format("controller '{}' threw a non-standard exception in compute() at t = {} s",
                    controller_.name(), t));
  }
  controller_allocations_ += static_cast<long long>(thread_allocations() - allocations_before);
}

void ClosedLoopSystem::operator()(const OdeState& x, OdeState& dxdt, double t) const {
  ++rhs_evaluations_;
  const ConstMap q(x.data(), n_);
  const ConstMap dq(x.data() + n_, n_);
  MutableMap dq_out(dxdt.data(), n_);
  MutableMap ddq_out(dxdt.data() + n_, n_);
  MutableMap dxc_out(dxdt.data() + 2 * n_, m_);

  if (mode_ == SimulationMode::kContinuous) {
    evaluate_controller(t, x, torque_, state_derivative_);
    actuator_.saturate(torque_, total_torque_);
    dxc_out = state_derivative_;
  } else {
    total_torque_ = actuator_.delivered();
    dxc_out.setZero();
  }
  total_torque_ += disturbance_at(t, q, dq);
  dq_out = dq;
  if (const SolverStatus status = plant_.forward_dynamics(t, q, dq, total_torque_, ddq_out);
      !status.ok() && model_status_.ok()) {
    model_status_ = status;
  }
}

const Vector& ClosedLoopSystem::sampled_joint_torque(const ConstVectorRef& dq,
                                                     const Vector& disturbance) const {
  ++rhs_evaluations_;
  total_torque_ = actuator_.delivered();
  total_torque_ += disturbance;
  return plant_.net_torque(dq, total_torque_);
}

void ClosedLoopSystem::engine_step(OdeState& x, double t) const {
  ++rhs_evaluations_;
  MutableMap q(x.data(), n_);
  MutableMap dq(x.data() + n_, n_);
  total_torque_ = actuator_.delivered();
  total_torque_ += disturbance_at(t, q, dq);
  plant_.engine_step(t, q, dq, total_torque_);
}

const ReferenceSample& ClosedLoopSystem::reference_at(double t) const {
  return reference_cache_.get(
      t, [this](double time, ReferenceSample& out) { reference_.evaluate(time, out); });
}

const Vector& ClosedLoopSystem::disturbance_at(double t, const ConstVectorRef& q,
                                               const ConstVectorRef& dq) const {
  if (disturbance_depends_on_state_) {
    disturbance_.evaluate(t, q, dq, disturbance_torque_);
    return disturbance_torque_;
  }
  return disturbance_cache_.get(
      t, [&](double time, Vector& out) { disturbance_.evaluate(time, q, dq, out); });
}

const Vector& ClosedLoopSystem::disturbance_of_time(double t) const {
  // A disturbance of t alone ignores q and dq: the zero vectors stand for any.
  return disturbance_cache_.get(
      t, [&](double time, Vector& out) { disturbance_.evaluate(time, zero_, zero_, out); });
}

void ClosedLoopSystem::controller_signals(double t, const OdeState& x, VectorRef values) const {
  const ConstMap q(x.data(), n_);
  const ConstMap dq(x.data() + n_, n_);
  const ConstMap xc(x.data() + 2 * n_, m_);
  const ControllerInput in{t, q, dq, reference_at(t), xc};
  controller_.signals(in, values);
}

}  // namespace ctrlbench
