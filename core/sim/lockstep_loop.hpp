// Sampled-data runs integrated in lockstep: up to kMaxLanes runs that share their event times
// and their fixed RK4 step advance together, one interval at a time, their plants' right-hand
// sides evaluated in one call of the plants' lane dynamics (core/model/lane_dynamics.hpp). Each
// run keeps its own loop (core/sim/sampled_data_loop.hpp: its controller, sensors, log and
// monitor) and its own integrator's bookkeeping and checks. The step is odeint's classical RK4,
// operation for operation (the same stage states, the same sums in the same order), so a run in
// a lane gives the bytes it gives through the Integrator when the lane dynamics compute what its
// model computes, and the same bytes in any group: a lane's numbers never depend on the others.
// A run that ends leaves the group; the rest go on. Allocation-free after the group is set up.
#pragma once

#include <span>
#include <vector>

#include "core/model/lane_dynamics.hpp"
#include "core/sim/sampled_data_loop.hpp"

namespace ctrlbench {

/// One run of a lockstep group.
struct LockstepLane {
  SampledDataLoop* loop;
  const ClosedLoopSystem* system;
  const OdeState* initial_state;
  const std::atomic<bool>* stop_requested = nullptr;
  RunWatch* watch = nullptr;
  /// An earlier lane of the group whose disturbance depends on t alone and equals this one's
  /// (the same kind and parameters): its value at each time serves this lane too. -1: none.
  int disturbance_of = -1;
};

/// \brief Whether a run with these settings on this closed loop integrates in a lane:
/// sampled-data mode, fixed-step RK4, and a true plant whose model has lanes.
bool takes_lane(const SimulationSettings& settings, const ClosedLoopSystem& system);

/// \brief Runs every lane (at most kMaxLanes, each takes_lane(), all sharing `settings`'
/// events and step: core/execute/run_executor.hpp's lockstep_key) to its end; outcome k is
/// lanes[k]'s. A group whose plants cannot share lane dynamics is run one lane at a time.
std::vector<SimulationOutcome> run_in_lockstep(std::span<const LockstepLane> lanes,
                                               const SimulationSettings& settings);

}  // namespace ctrlbench
