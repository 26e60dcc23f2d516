// The closed-loop right-hand side: x = [q; dq; controller state].
//   continuous mode:   u, d(xc)/dt = controller(t, q, dq, ref(t), xc)
//   sampled-data mode: u is the held torque, d(xc)/dt = 0 (the state advances once per period)
//   ddq = M(q)^-1 (sat(u) + d(t, q, dq) - C(q,dq) dq - G(q)),  (1) of the paper
// sat() is the actuator limit, applied here by the framework and never by a controller, so every
// controller of a comparison meets the same limit.
// The reference, and a disturbance of t alone, are kept for the last two times (time_cache.hpp):
// RK4 repeats half of its stage times.
// Every buffer is sized in the constructor: operator() allocates nothing, takes no lock, does no
// I/O and throws nothing, so any integrator may call it at any stage.
#pragma once

#include "core/control/controller.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/odeint.hpp"
#include "core/sim/time_cache.hpp"

namespace ctrlbench {

class ClosedLoopSystem {
 public:
  /// \param torque_limit per-joint actuator limit [N m]; empty for none.
  ClosedLoopSystem(const Plant& plant, const Controller& controller,
                   const ReferenceTrajectory& reference, const Disturbance& disturbance,
                   const std::vector<double>& torque_limit = {});

  Eigen::Index dof() const { return n_; }
  Eigen::Index controller_state_size() const { return m_; }
  std::size_t state_size() const { return static_cast<std::size_t>(2 * n_ + m_); }

  /// odeint system function.
  void operator()(const OdeState& x, OdeState& dxdt, double t) const;

  /// Switches to sampled-data evaluation: operator() then applies `held_torque` (dof entries) and
  /// freezes the controller state. nullptr returns to continuous mode.
  void hold_torque(const Vector* held_torque) { held_torque_ = held_torque; }

  /// Sampled-data mode on a physics-engine plant: one engine step from (t, x) with the held
  /// torque plus the disturbance, q and dq of x updated in place. Allocation-free.
  void engine_step(OdeState& x, double t) const;
  double engine_timestep() const { return plant_.engine_timestep(); }

  /// The disturbance d(t, q, dq) (cached when it depends on t alone).
  const Vector& disturbance_at(double t, const ConstVectorRef& q, const ConstVectorRef& dq) const;

  /// Evaluates the controller at (t, x) into `torque` and `state_derivative`.
  void evaluate_controller(double t, const OdeState& x, VectorRef torque,
                           VectorRef state_derivative) const;

  /// The torque the actuators deliver for a commanded one: clamped to the limit, if any.
  void apply_actuator_limit(const ConstVectorRef& commanded, VectorRef applied) const;

  bool has_torque_limit() const { return torque_limit_.size() > 0; }

  /// The reference at t.
  const ReferenceSample& reference_at(double t) const;

  /// Controller signals at (t, x) (for logging).
  void controller_signals(double t, const OdeState& x, VectorRef values) const;

  long long rhs_evaluations() const { return rhs_evaluations_; }

 private:
  const Plant& plant_;
  const Controller& controller_;
  const ReferenceTrajectory& reference_;
  const Disturbance& disturbance_;
  Eigen::Index n_;
  Eigen::Index m_;
  Vector torque_limit_;
  const Vector* held_torque_ = nullptr;
  mutable TimeCache<ReferenceSample> reference_cache_;
  bool disturbance_depends_on_state_;
  mutable TimeCache<Vector> disturbance_cache_;
  mutable Vector torque_, state_derivative_, disturbance_torque_, total_torque_;
  mutable long long rhs_evaluations_ = 0;
};

}  // namespace ctrlbench
