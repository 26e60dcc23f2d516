// The actuators between the controller and the joints, the one place their limits are applied:
//   saturation  |u_i| <= torque_limit[i]                   both modes, at every evaluation
//   slew limit  |u_i(k) - u_i(k-1)| <= rate_limit[i] Tc     sampled-data mode, from u = 0
// The framework applies them to whatever a controller commands, never a controller, so every
// controller of a comparison meets the same actuators. Buffers are sized at construction:
// nothing here allocates, locks, does I/O or throws afterwards.
#pragma once

#include "core/sim/simulation_settings.hpp"
#include "core/types.hpp"

namespace ctrlbench {

class Actuator {
 public:
  /// No limit: the joints receive what is commanded.
  explicit Actuator(Eigen::Index dof);
  /// The limits of `settings` (torque_limit, torque_rate_limit over control_period). Throws
  /// std::invalid_argument unless each limit is empty or has one entry per joint.
  Actuator(Eigen::Index dof, const SimulationSettings& settings);

  Eigen::Index dof() const { return held_.size(); }
  bool has_torque_limit() const { return torque_limit_.size() > 0; }

  /// \brief What the joints receive for `commanded`: clamped to the limit, if any. `delivered` may
  /// alias `commanded`.
  void saturate(const ConstVectorRef& commanded, VectorRef delivered) const;

  /// \brief Sampled-data mode, at a control instant: the torque held until the next one, the
  /// command clamped to the limit, then moved from the torque held so far by at most
  /// torque_rate_limit * control_period per joint.
  void hold(const ConstVectorRef& commanded);

  /// \brief The torque held since the last control instant (zero before the first), as logged.
  /// The joints receive saturate(held()): a slewed step can cross the limit by a rounding error.
  const Vector& held() const { return held_; }

  /// saturate(held()), what the joints receive until the next control instant (formed once per
  /// hold, not once per right-hand side).
  const Vector& delivered() const { return delivered_; }

  /// \brief Zero held torque: the start of a run.
  void release() {
    held_.setZero();
    saturate(held_, delivered_);
  }

 private:
  Vector torque_limit_;  ///< N m per joint; empty: none
  Vector max_step_;      ///< torque_rate_limit * control_period per joint; empty: no slew limit
  Vector target_;        ///< the clamped command of the last control instant
  Vector held_;
  Vector delivered_;
};

}  // namespace ctrlbench
