#include "control_replay.hpp"

#include <stdexcept>

#include "core/model/plant_builder.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "fixture_cache.hpp"

namespace ctrlbench::bench {

const std::vector<ReplayArm>& replay_arms() {
  static const std::vector<ReplayArm> kArms = {
      {"TwoLink", "paper", "ic-1.0"},
      {"Planar3", "robots", "planar3-aptbc-ideal"},
      {"Puma560", "robots", "puma560-aptbc-ideal"},
      {"Panda", "robots", "panda-aptbc-ideal"},
  };
  return kArms;
}

ControlReplay::ControlReplay(const ReplayArm& arm) : fixture(arm.suite, arm.run_id) {
  const auto& log = *fixture.recorded.log;
  const Eigen::Index n = dof();
  const auto samples = static_cast<Eigen::Index>(log.size());
  states.resize(2 * n + fixture.controller->state_size(), samples);
  references.resize(3 * n, samples);
  ReferenceSample ref(n);
  for (Eigen::Index k = 0; k < samples; ++k) {
    const OdeState x = fixture.state_at(static_cast<std::size_t>(k));
    states.col(k) = Eigen::Map<const Vector>(x.data(), states.rows());
    times.push_back(log.time()[static_cast<std::size_t>(k)]);
    fixture.reference->evaluate(times.back(), ref);
    references.col(k) << ref.qd, ref.dqd, ref.ddqd;
  }
}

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
  const PlantModels models = spec.plant.build();
  controller = ControllerRegistry::instance().create(name);
  nlohmann::json params =
      name == spec.controller.type
          ? spec.controller.params
          : controller->schema().resolve(nullptr, "", static_cast<std::size_t>(n));
  controller->configure(params, *models.nominal);
  torque = Vector::Zero(n);
  state_derivative = Vector::Zero(controller->state_size());
  state = Vector::Zero(controller->state_size());
  controller->initial_state(state);
  reference = ReferenceSample(n);
  // The recorded states of the adaptive estimates (theta_hat, dl_hat) suit the APTBC family.
  replays_recorded_state = controller->state_size() == replay.fixture.controller->state_size() &&
                           name.rfind(spec.controller.type, 0) == 0;
}

void ReplayedController::update(const ControlReplay& replay, std::size_t k) {
  const Eigen::Index n = replay.dof();
  const auto column = static_cast<Eigen::Index>(k);
  const double* x = replay.states.col(column).data();
  const double* r = replay.references.col(column).data();
  reference.qd = Eigen::Map<const Vector>(r, n);
  reference.dqd = Eigen::Map<const Vector>(r + n, n);
  reference.ddqd = Eigen::Map<const Vector>(r + 2 * n, n);
  const Eigen::Map<const Vector> q(x, n), dq(x + n, n), xc_recorded(x + 2 * n, state.size());
  const ControllerInput in{
      replay.times[k], q, dq, reference,
      replays_recorded_state ? ConstVectorRef(xc_recorded) : ConstVectorRef(state)};
  ControllerOutput out{torque, state_derivative};
  controller->compute(in, out);
}

}  // namespace ctrlbench::bench
