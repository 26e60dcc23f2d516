#include "core/suite/run_spec.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/model/payload.hpp"
#include "core/model/plant_builder.hpp"
#include "core/suite/run_settings.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

std::vector<double> to_list(const Vector& v) { return {v.data(), v.data() + v.size()}; }

std::unique_ptr<RigidBodyModel> copy_of(const std::unique_ptr<RigidBodyModel>& model) {
  return model ? model->clone() : nullptr;
}

}  // namespace

PlantModels PlantSpec::build() const {
  // A relative "file" is relative to the suite file, not to the working directory.
  const auto with_paths = [&](Json params) {
    const auto it = params.find("file");
    if (it != params.end() && it->is_string()) {
      const std::filesystem::path given = it->get<std::string>();
      if (given.is_relative()) *it = (base_directory / given).string();
    }
    return params;
  };
  const auto& registry = PlantRegistry::instance();
  const auto builder = registry.create(type);
  PlantModels models;
  if (nominal_type == type) {
    models = builder->build(with_paths(truth), with_paths(nominal));
  } else {
    // Truth and nominal model of different kinds (a MuJoCo arm controlled with a KDL model):
    // each builder makes its own model; the other half of each pair is discarded.
    models.truth = builder->build(with_paths(truth), with_paths(truth)).truth;
    models.nominal =
        registry.create(nominal_type)->build(with_paths(nominal), with_paths(nominal)).nominal;
    require_same_dof(models);
  }
  if (!payload.is_null()) {
    const Payload load = Payload::from_json(payload);
    models.truth_with_payload = builder->build_with_payload(with_paths(truth), load);
    if (!models.truth_with_payload) {
      throw InputError("", "payload", fmt::format("plant type '{}' cannot carry a payload", type));
    }
    models.payload_time = load.time;
  }
  return models;
}

PlantModels PlantSpec::instantiate() const {
  if (!built) return build();
  // clone() only reads the model it copies, so runs on several threads may copy one `built`.
  PlantModels models;
  models.truth = copy_of(built->truth);
  models.nominal = copy_of(built->nominal);
  models.truth_with_payload = copy_of(built->truth_with_payload);
  models.payload_time = built->payload_time;
  return models;
}

Json RunSpec::resolved_json() const {
  const SimulationSettings& s = settings;
  Json run = {{"id", id},
              {"description", description},
              {"group", group},
              {"plant",
               {{"type", plant.type},
                {"nominal_type", plant.nominal_type},
                {"dof", plant.dof},
                {"true", plant.truth},
                {"nominal", plant.nominal},
                {"friction", plant.friction},
                {"payload", plant.payload}}},
              {"controller", {{"type", controller.type}, {"params", controller.params}}},
              {"reference", {{"type", reference.type}, {"params", reference.params}}},
              {"disturbance", {{"type", disturbance.type}, {"params", disturbance.params}}},
              {"initial_state", {{"q", to_list(q0)}, {"dq", to_list(dq0)}}}};
  run.update(run_settings::timing().to_json(s));
  run["integrator"] = run_settings::integrator().to_json(s);
  run["divergence"] = run_settings::divergence().to_json(s);
  run["actuator"] = run_settings::actuator().to_json(s);
  run["metrics"] = run_settings::metrics().to_json({settling_bands, steady_window_start});
  // Keys that do not apply to this run are left out, so that two runs that simulate the same
  // thing resolve to the same record.
  if (s.mode != SimulationMode::kSampledData) run.erase("control_period");
  if (s.integrator != IntegratorType::kDopri5) {
    run["integrator"].erase("abs_tol");
    run["integrator"].erase("rel_tol");
  }
  if (!s.sensing.ideal()) run["sensing"] = run_settings::sensing().to_json(s.sensing);
  if (!sweep.is_null()) run["sweep"] = sweep;
  return run;
}

}  // namespace ctrlbench
