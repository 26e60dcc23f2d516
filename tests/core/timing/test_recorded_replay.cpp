// The replay that `ctrlbench timing` and the update benchmarks time: the logged states of a run
// fed back through a fresh controller configured as the run's give the torque the run logged
// at each sample, and an update allocates nothing.
#include <catch2/catch.hpp>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/model/plant_builder.hpp"
#include "core/run/run_api.hpp"
#include "core/timing/recorded_replay.hpp"

namespace ctrlbench {
namespace {

TEST_CASE("replay: the recorded states give back the logged torque, without allocating",
          "[timing]") {
  // The paper's aptbc run from q(0) = [1, 1], 1 s, continuous: the logged u_cmd at a sample is the
  // law at that sample's state, reference and adaptive estimates.
  const RunSpec spec = RunBuilder("replay")
                           .controller("aptbc", {{"kappa", 0.4}})
                           .initial_state({1.0, 1.0}, {0.1, 0.1})
                           .horizon(1.0)
                           .log_period(1e-2)
                           .build();
  const RunResult result = execute_run(spec);
  REQUIRE(result.status == RunStatus::kOk);
  const TrajectoryLog& log = *result.log;
  const RecordedReplay replay = recorded_replay(spec, log);
  REQUIRE(replay.size() == static_cast<Eigen::Index>(log.size()));
  REQUIRE(replay.dof() == 2);
  REQUIRE(replay.states.rows() == 2 * 2 + log.state_count());

  const PlantModels models = spec.plant.build();
  auto controller = ControllerRegistry::instance().create("aptbc");
  controller->configure(spec.controller.params, *models.nominal, controller_design(spec));
  ReplayedUpdate update(*controller, replay);
  update(0);  // first call outside the count: nothing is sized lazily, but be strict about it
  const std::size_t before = thread_allocations();
  double largest_difference = 0.0;
  for (Eigen::Index k = 0; k < replay.size(); ++k) {
    update(k);
    for (Eigen::Index i = 0; i < 2; ++i) {
      largest_difference =
          std::max(largest_difference, std::abs(update.torque()[i] - log.commanded_torque()(k, i)));
    }
  }
  if (allocations_counted()) CHECK(thread_allocations() - before == 0);
  CHECK(largest_difference <= 1e-12);
}

}  // namespace
}  // namespace ctrlbench
