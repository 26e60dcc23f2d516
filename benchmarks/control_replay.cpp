#include "control_replay.hpp"

#include <stdexcept>

#include "core/model/plant_builder.hpp"
#include "fixture_cache.hpp"

namespace ctrlbench::bench {

const std::vector<ReplayArm>& replay_arms() {
  static const std::vector<ReplayArm> kArms = {
      {"TwoLink", "paper", "ic-1.0"},
      {"Planar3", "robots", "planar3-aptbc-ideal"},
      {"Puma560", "robots", "puma560-aptbc-ideal"},
      {"Panda", "robots", "panda-aptbc-ideal"},
      // The same replays with KDL's nominal model beside the recursive default.
      {"Puma560Kdl", "robots", "puma560-aptbc-ideal", {{"dynamics", "kdl"}}},
      {"PandaKdl", "robots", "panda-aptbc-ideal", {{"dynamics", "kdl"}}},
  };
  return kArms;
}

ControlReplay::ControlReplay(const ReplayArm& arm)
    : fixture(arm.suite, arm.run_id),
      recorded(recorded_replay(*fixture.spec, *fixture.recorded.log)),
      nominal_override(arm.nominal_override) {}

const ControlReplay& ControlReplay::of(const std::string& label) {
  return cached<ControlReplay>(label, [&label] {
    for (const auto& arm : replay_arms()) {
      if (arm.label == label) return std::make_unique<ControlReplay>(arm);
    }
    throw std::out_of_range("no recorded run for arm " + label);
  });
}

ReplayedController::ReplayedController(const ControlReplay& replay, const std::string& name) {
  const RunSpec& spec = *replay.fixture.spec;
  const Eigen::Index n = replay.dof();
  PlantSpec plant = spec.plant;
  plant.built = nullptr;
  plant.nominal.update(replay.nominal_override);
  const PlantModels models = plant.build();
  controller = ControllerRegistry::instance().create(name);
  nlohmann::json params =
      name == spec.controller.type
          ? spec.controller.params
          : controller->schema().resolve(nullptr, "", static_cast<std::size_t>(n));
  controller->configure(params, *models.nominal);
  state = Vector::Zero(controller->state_size());
  controller->initial_state(state);
  replayed.emplace(*controller, replay.recorded);
  // The recorded states of the adaptive estimates (theta_hat, dl_hat) suit the APTBC family.
  replays_recorded_state = controller->state_size() == replay.fixture.controller->state_size() &&
                           name.rfind(spec.controller.type, 0) == 0;
}

}  // namespace ctrlbench::bench
