// The paper's closed loop (run ic-1.0 of benchmarks/suites/paper.json), built once, and a state
// trajectory recorded from it to replay inside the timed loops.
#pragma once

#include <memory>

#include "core/execute/run_executor.hpp"
#include "core/model/plant.hpp"
#include "core/sim/closed_loop_system.hpp"
#include "core/suite/suite.hpp"

namespace ctrlbench::bench {

struct PaperFixture {
  Suite suite;
  const RunSpec* spec = nullptr;
  RunResult recorded;  ///< the run once, for its logged states
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Controller> controller;
  std::unique_ptr<ReferenceTrajectory> reference;
  std::unique_ptr<Disturbance> disturbance;

  explicit PaperFixture(const std::string& suite_name = "paper", const std::string& id = "ic-1.0");

  /// [q; dq; xc] at log sample k of the recorded run.
  OdeState state_at(std::size_t k) const;
};

}  // namespace ctrlbench::bench
