// Recorded closed-loop states to replay through a controller's update (the replay of `ctrlbench
// timing`, core/timing/recorded_replay.hpp): the paper's run ic-1.0 on the two-link arm, and the
// exact-model APTBC runs of benchmarks/suites/robots.json on the planar three-link arm, the
// PUMA 560 and the Panda.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/timing/recorded_replay.hpp"
#include "paper_fixture.hpp"

namespace ctrlbench::bench {

/// One of the recorded runs, by the arm it ran on.
struct ReplayArm {
  std::string label;  ///< benchmark name part: TwoLink, Planar3, Puma560, Panda, PandaKdl
  std::string suite;  ///< under benchmarks/suites, without .json
  std::string run_id;
  /// Set on the nominal model's parameters, e.g. "dynamics": "kdl" (the recorded states are the
  /// run's as the suite makes it).
  nlohmann::json nominal_override = nlohmann::json::object();
};

const std::vector<ReplayArm>& replay_arms();

/// One recorded run (core/timing/recorded_replay.hpp: its states and references, one
/// contiguous column per sample), built once, so an allocation-counting pass sees the update alone.
struct ControlReplay {
  PaperFixture fixture;
  RecordedReplay recorded;
  nlohmann::json nominal_override;  ///< ReplayArm::nominal_override

  explicit ControlReplay(const ReplayArm& arm);
  Eigen::Index dof() const { return recorded.dof(); }
  std::size_t size() const { return recorded.times.size(); }

  /// The replay of `arm` (label), built on first use.
  static const ControlReplay& of(const std::string& label);
};

/// A controller configured on the replay's nominal model (the recorded controller keeps the run's
/// parameters, the others their defaults), and its update at the replay's samples.
struct ReplayedController {
  std::unique_ptr<Controller> controller;
  Vector state;  ///< its own initial state, replayed when the recorded one is another law's
  bool replays_recorded_state = false;  ///< the recorded run's xc fits this controller
  std::optional<ReplayedUpdate> replayed;

  ReplayedController(const ControlReplay& replay, const std::string& name);

  /// One update at sample k of the replay.
  void update(std::size_t k) {
    const auto column = static_cast<Eigen::Index>(k);
    if (replays_recorded_state) {
      (*replayed)(column);
    } else {
      (*replayed)(column, state);
    }
  }
  const Vector& torque() const { return replayed->torque(); }
  const Vector& state_derivative() const { return replayed->state_derivative(); }
};

}  // namespace ctrlbench::bench
