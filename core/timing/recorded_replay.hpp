// The states of a recorded run, replayed through a controller's update: `ctrlbench timing`
// (update_timing.hpp) and the update benchmarks (benchmarks/control_replay.hpp) time compute()
// over them. Replaying a real run makes errors, adaptive estimates and the branches of
// sig()/tanh/sat behave as they do in a simulation, and gives the compiler nothing to fold.
// The samples are stored column by column in one contiguous matrix each and read in order, as a
// control loop reads fresh measurements: with one small allocation per sample instead, a timing
// would measure where the allocator had put the samples, not the update.
#pragma once

#include <vector>

#include "core/control/controller.hpp"
#include "core/sim/trajectory_log.hpp"
#include "core/suite/run_spec.hpp"

namespace ctrlbench {

struct RecordedReplay {
  Matrix states;      ///< column k: [q; dq; xc] at log sample k, xc the recorded controller's
  Matrix references;  ///< column k: [qd; dqd; ddqd], the run's reference evaluated at t_k
  std::vector<double> times;

  Eigen::Index dof() const { return references.rows() / 3; }
  Eigen::Index size() const { return states.cols(); }
};

/// \brief The samples of `log`, a recorded run of `spec`, with its reference re-evaluated at each
/// sample time. Built once, before anything is timed.
RecordedReplay recorded_replay(const RunSpec& spec, const TrajectoryLog& log);

/// \brief One controller's update at the samples of a replay, into buffers sized once: calling it
/// allocates nothing beyond what the controller's compute() does.
class ReplayedUpdate {
 public:
  ReplayedUpdate(const Controller& controller, const RecordedReplay& replay);

  /// compute() at sample k, with the recorded controller state.
  void operator()(Eigen::Index k) { evaluate(k, recorded_state(k)); }
  /// compute() at sample k with `state` (the controller's own, for a controller other than the
  /// recorded one).
  void operator()(Eigen::Index k, const ConstVectorRef& state) { evaluate(k, state); }

  const Vector& torque() const { return torque_; }
  const Vector& state_derivative() const { return state_derivative_; }

 private:
  Eigen::Map<const Vector> recorded_state(Eigen::Index k) const;
  void evaluate(Eigen::Index k, const ConstVectorRef& state);

  const Controller& controller_;
  const RecordedReplay& replay_;
  ReferenceSample reference_;  ///< the sample being replayed, copied in as a generator would
  Vector torque_, state_derivative_;
};

}  // namespace ctrlbench
