#include "core/timing/recorded_replay.hpp"

#include "core/scenario/reference_trajectory.hpp"

namespace ctrlbench {

RecordedReplay recorded_replay(const RunSpec& spec, const TrajectoryLog& log) {
  const Eigen::Index n = log.dof();
  const Eigen::Index m = log.state_count();
  const auto samples = static_cast<Eigen::Index>(log.size());
  auto reference = ReferenceRegistry::instance().create(spec.reference.type);
  reference->configure(spec.reference.params, n);
  RecordedReplay replay;
  replay.states.resize(2 * n + m, samples);
  replay.references.resize(3 * n, samples);
  replay.times.reserve(log.size());
  ReferenceSample sample(n);
  for (Eigen::Index k = 0; k < samples; ++k) {
    replay.states.col(k).head(n) = log.q().row(k).transpose();
    replay.states.col(k).segment(n, n) = log.dq().row(k).transpose();
    replay.states.col(k).tail(m) = log.controller_state().row(k).transpose();
    replay.times.push_back(log.time()[static_cast<std::size_t>(k)]);
    reference->evaluate(replay.times.back(), sample);
    replay.references.col(k) << sample.qd, sample.dqd, sample.ddqd;
  }
  return replay;
}

ReplayedUpdate::ReplayedUpdate(const Controller& controller, const RecordedReplay& replay)
    : controller_(controller),
      replay_(replay),
      reference_(replay.dof()),
      torque_(Vector::Zero(replay.dof())),
      state_derivative_(Vector::Zero(controller.state_size())) {}

Eigen::Map<const Vector> ReplayedUpdate::recorded_state(Eigen::Index k) const {
  const Eigen::Index n = replay_.dof();
  return {replay_.states.col(k).data() + 2 * n, replay_.states.rows() - 2 * n};
}

void ReplayedUpdate::evaluate(Eigen::Index k, const ConstVectorRef& state) {
  const Eigen::Index n = replay_.dof();
  const double* x = replay_.states.col(k).data();
  const double* r = replay_.references.col(k).data();
  reference_.qd = Eigen::Map<const Vector>(r, n);
  reference_.dqd = Eigen::Map<const Vector>(r + n, n);
  reference_.ddqd = Eigen::Map<const Vector>(r + 2 * n, n);
  const Eigen::Map<const Vector> q(x, n), dq(x + n, n);
  const ControllerInput in{replay_.times[static_cast<std::size_t>(k)], q, dq, reference_, state};
  ControllerOutput out{torque_, state_derivative_};
  controller_.compute(in, out);
}

}  // namespace ctrlbench
