// Recorded closed-loop states to replay through a controller's update: the paper's run ic-1.0 on
// the two-link arm, and the exact-model APTBC runs of benchmarks/suites/robots.json on the planar
// three-link arm, the PUMA 560 and the Panda. Replaying a real run makes errors, adaptive
// estimates and the branches of sig()/tanh/sat behave as they do in a simulation, and gives the
// compiler nothing to fold.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "paper_fixture.hpp"

namespace ctrlbench::bench {

/// One of the recorded runs, by the arm it ran on.
struct ReplayArm {
  std::string label;  ///< benchmark name part: TwoLink, Planar3, Puma560, Panda
  std::string suite;  ///< under benchmarks/suites, without .json
  std::string run_id;
};

const std::vector<ReplayArm>& replay_arms();

/// The states and references of one recorded run, built once (so an allocation-counting pass sees
/// the update alone). Both are stored column by column in one contiguous matrix each and read in
/// order, as a control loop reads fresh measurements: with one small allocation per sample instead,
/// the timings measured where the allocator had put the samples, not the update.
struct ControlReplay {
  PaperFixture fixture;
  Matrix states;      ///< column k: [q; dq; xc] at log sample k
  Matrix references;  ///< column k: [qd; dqd; ddqd] at log sample k
  std::vector<double> times;

  explicit ControlReplay(const ReplayArm& arm);
  Eigen::Index dof() const { return fixture.plant->dof(); }
  std::size_t size() const { return times.size(); }

  /// The replay of `arm` (label), built on first use.
  static const ControlReplay& of(const std::string& label);
};

/// A controller configured on the replay's nominal model (the recorded controller keeps the run's
/// parameters, the others their defaults), and its output buffers.
struct ReplayedController {
  std::unique_ptr<Controller> controller;
  Vector torque, state_derivative, state;
  ReferenceSample
      reference;  ///< the sample being replayed, copied in as a trajectory generator would
  bool replays_recorded_state = false;  ///< the recorded run's xc fits this controller

  ReplayedController(const ControlReplay& replay, const std::string& name);

  /// One update at sample k of the replay.
  void update(const ControlReplay& replay, std::size_t k);
};

}  // namespace ctrlbench::bench
