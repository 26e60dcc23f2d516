// Forward dynamics of several runs' plants at once, one lane per run, for runs integrated in
// lockstep (core/sim/lockstep_loop.hpp). A lane's arithmetic is its own: its values never depend on
// the other lanes, on how many lanes are active or on which lane it is in, so a run integrated in
// a group gives the bytes it gives alone. What fills the lanes is the work done once per call
// (the transcendental kernels of core/math/math_kernels.hpp take four entries per call).
#pragma once

#include <memory>
#include <span>

#include "core/model/rigid_body_model.hpp"

namespace ctrlbench {

/// The most runs one lockstep group integrates together.
inline constexpr int kMaxLanes = 8;

/// ddq of `lanes` models of one kind. Arrays hold one entry per joint and lane, joint-major:
/// value[joint * kMaxLanes + lane].
class LaneDynamics {
 public:
  virtual ~LaneDynamics() = default;
  virtual Eigen::Index dof() const = 0;
  /// ddq for lanes [0, active); allocation-free. A model offers lanes only if its forward
  /// dynamics cannot fail (a closed form).
  virtual void forward_dynamics(int active, const double* q, const double* dq, const double* tau,
                                double* ddq) const = 0;
};

/// Implemented beside RigidBodyModel by a model that can be integrated in lanes.
class LaneCapableModel {
 public:
  virtual ~LaneCapableModel() = default;
  /// \brief The lanes' dynamics, lane k following models[k] (at most kMaxLanes). Null when one
  /// of them is not of this model's kind: those runs then go alone.
  virtual std::unique_ptr<LaneDynamics> lane_dynamics(
      std::span<const RigidBodyModel* const> models) const = 0;
};

}  // namespace ctrlbench
