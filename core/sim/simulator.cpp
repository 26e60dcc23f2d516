#include "core/sim/simulator.hpp"

#include <cmath>

#include "core/sim/continuous_loop.hpp"
#include "core/sim/sampled_data_loop.hpp"

namespace ctrlbench {

std::size_t Simulator::expected_samples() const {
  return static_cast<std::size_t>(std::llround(settings_.horizon / settings_.log_period)) + 1;
}

SimulationOutcome Simulator::run(ClosedLoopSystem& system, const OdeState& initial_state,
                                 TrajectoryLog& log, const std::atomic<bool>* stop_requested,
                                 RunWatch* watch) const {
  switch (settings_.mode) {
    case SimulationMode::kContinuous:
      return ContinuousLoop(settings_, system, log).run(initial_state, stop_requested, watch);
    case SimulationMode::kSampledData:
      return SampledDataLoop(settings_, system, log).run(initial_state, stop_requested, watch);
  }
  return ContinuousLoop(settings_, system, log).run(initial_state, stop_requested, watch);
}

}  // namespace ctrlbench
