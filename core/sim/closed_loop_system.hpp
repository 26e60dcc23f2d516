// The closed-loop right-hand side: x = [q; dq; controller state].
//   continuous mode:   u, d(xc)/dt = controller(t, q, dq, ref(t), xc)
//   sampled-data mode: u is the actuator's held torque, d(xc)/dt = 0 (the state advances once per
//                      period)
//   ddq = M(q)^-1 (sat(u) + d(t, q, dq) - C(q,dq) dq - G(q)),  (1) of the paper
// sat() is the actuator (core/sim/actuator.hpp), which the system owns, so the limit has one
// source and the held torque lives as long as the system.
// The reference, and a disturbance of t alone, are kept for the last two times (time_cache.hpp):
// RK4 repeats half of its stage times.
// Every buffer is sized in the constructor: operator() allocates nothing, takes no lock, does no
// I/O and throws nothing, so any integrator may call it at any stage. A model whose solver fails
// inside it is recorded (model_status()), for the simulator to end the run with.
#pragma once

#include "core/control/controller.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/sim/actuator.hpp"
#include "core/sim/ode_state.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/sim/time_cache.hpp"

namespace ctrlbench {

class ClosedLoopSystem {
 public:
  /// Without actuator limits.
  ClosedLoopSystem(const Plant& plant, const Controller& controller,
                   const ReferenceTrajectory& reference, const Disturbance& disturbance);
  /// \param actuator its dof must be the plant's.
  ClosedLoopSystem(const Plant& plant, const Controller& controller,
                   const ReferenceTrajectory& reference, const Disturbance& disturbance,
                   Actuator actuator);

  Eigen::Index dof() const { return n_; }
  Eigen::Index controller_state_size() const { return m_; }
  std::size_t state_size() const { return static_cast<std::size_t>(2 * n_ + m_); }

  /// \brief Prepares a run in `mode`: sampled-data mode applies the actuator's held torque (zero
  /// until the first hold) and freezes the controller state. Clears a recorded model failure.
  void start(SimulationMode mode);
  SimulationMode mode() const { return mode_; }

  /// odeint system function.
  void operator()(const OdeState& x, OdeState& dxdt, double t) const;

  /// \brief Sampled-data mode on an engine-stepped plant (plant().has_engine()): one engine step
  /// from (t, x) with the held torque plus the disturbance, q and dq of x updated in place.
  /// Allocation-free.
  void engine_step(OdeState& x, double t) const;

  const Plant& plant() const { return plant_; }
  const Actuator& actuator() const { return actuator_; }
  Actuator& actuator() { return actuator_; }

  /// \brief The first solver failure of the plant's model since start(), or ok.
  SolverStatus model_status() const { return model_status_; }

  /// \brief Sampled-data mode: the torque the joints receive, the delivered held torque plus
  /// `disturbance` (this run's d(t, q, dq), or that of a run whose disturbance of t alone equals
  /// this one's) less the friction at dq, as operator() hands it to the plant's model. Counts
  /// one right-hand side. For plants integrated in lanes (core/sim/lockstep_loop.hpp).
  const Vector& sampled_joint_torque(const ConstVectorRef& dq, const Vector& disturbance) const;

  /// Whether the disturbance depends on t alone (its values at t can be shared).
  bool disturbance_depends_on_state() const { return disturbance_depends_on_state_; }
  /// A disturbance of t alone at t (cached); !disturbance_depends_on_state() only.
  const Vector& disturbance_of_time(double t) const;
  /// Whether the plant's joints have friction (the joint torque is then formed by the plant).
  bool plant_has_friction() const { return plant_.has_friction(); }
  /// One right-hand side evaluated outside operator() (lockstep lanes), for the counts.
  void count_right_hand_side() const { ++rhs_evaluations_; }

  /// The disturbance d(t, q, dq) (cached when it depends on t alone).
  const Vector& disturbance_at(double t, const ConstVectorRef& q, const ConstVectorRef& dq) const;

  /// Evaluates the controller at (t, x) into `torque` and `state_derivative`.
  void evaluate_controller(double t, const OdeState& x, VectorRef torque,
                           VectorRef state_derivative) const;

  /// The reference at t.
  const ReferenceSample& reference_at(double t) const;

  /// Controller signals at (t, x) (for logging).
  void controller_signals(double t, const OdeState& x, VectorRef values) const;

  long long rhs_evaluations() const { return rhs_evaluations_; }
  /// Heap allocations made inside the controller's compute(), over every call so far.
  long long controller_allocations() const { return controller_allocations_; }

 private:
  const Plant& plant_;
  const Controller& controller_;
  const ReferenceTrajectory& reference_;
  const Disturbance& disturbance_;
  Eigen::Index n_;
  Eigen::Index m_;
  Actuator actuator_;
  SimulationMode mode_ = SimulationMode::kContinuous;
  mutable TimeCache<ReferenceSample> reference_cache_;
  bool disturbance_depends_on_state_;
  mutable TimeCache<Vector> disturbance_cache_;
  mutable Vector torque_, state_derivative_, disturbance_torque_, total_torque_;
  Vector zero_;  ///< q = dq = 0, for a disturbance of t alone
  mutable SolverStatus model_status_;
  mutable long long rhs_evaluations_ = 0;
  mutable long long controller_allocations_ = 0;
};

}  // namespace ctrlbench
