#include "core/suite/run_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/model/joint_friction.hpp"
#include "core/model/payload.hpp"
#include "core/model/physics_engine.hpp"
#include "core/model/plant_builder.hpp"
#include "core/params/identifier.hpp"
#include "core/params/value_reader.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"
#include "core/suite/run_limits.hpp"
#include "core/suite/run_settings.hpp"
#include "core/suite/suite_keys.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

using namespace suite_keys;

// ---- 1. Parse: each object resolved against its declaration. ----

/// Reads `{type, params}` of a registered component kind and resolves its parameters.
template <typename Product>
ComponentSpec read_component(const Json& run, const std::string& run_path, const std::string& key,
                             const std::string& kind, const std::string& default_type,
                             Eigen::Index dof) {
  const std::string path = member_path(run_path, key);
  const Json& object = member_or(run, key, empty_json_object());
  require_object(object, path);
  reject_unknown_keys(object, path, kComponent);
  ComponentSpec spec;
  const Json default_json = default_type.empty() ? Json() : Json(default_type);
  const Json& type_json = member_or(object, "type", default_json);
  if (type_json.is_null()) throw InputError("", path, "missing required key 'type'");
  spec.type = read_string(type_json, member_path(path, "type"));
  const auto& registry = Registry<Product>::instance();
  auto instance = registry.create(spec.type);
  if (!instance) {
    throw InputError(
        "", member_path(path, "type"),
        fmt::format("unknown {} '{}'{}; known: {}{}", kind, printable_excerpt(spec.type),
                    did_you_mean(spec.type, registry.names()), join_names(registry.names()),
                    kind == "controller" ? kUnknownControllerHint : ""));
  }
  const std::string params_path = member_path(path, "params");
  spec.params = instance->schema().resolve(member_or(object, "params", null_json()), params_path,
                                           static_cast<std::size_t>(dof));
  return spec;
}

/// Rethrows an InputError from a component's configure() with its path placed under `prefix`.
template <typename F>
void with_path_prefix(const std::string& prefix, F&& action) {
  try {
    action();
  } catch (const InputError& error) {
    const std::string path =
        error.json_path().empty() ? prefix : member_path(prefix, error.json_path());
    // A file the component read (a URDF, an MJCF) stays named in the message, with its line
    // when the component knows it.
    const std::string file =
        error.line() > 0 ? fmt::format("{}:{}", error.file(), error.line()) : error.file();
    throw InputError(
        "", path,
        error.file().empty() ? error.detail() : fmt::format("{}: {}", file, error.detail()));
  }
}

/// The plant's kinds and resolved parameters (not yet its friction, which needs the DOF).
PlantSpec parse_plant(const Json& run, const std::string& run_path,
                      const std::filesystem::path& base_directory) {
  const std::string path = member_path(run_path, "plant");
  const Json& object = member_or(run, "plant", empty_json_object());
  require_object(object, path);
  reject_unknown_keys(object, path, kPlant);
  PlantSpec spec;
  spec.base_directory = base_directory;
  const auto& registry = PlantRegistry::instance();
  const auto plant_builder = [&](const std::string& key, const Json& fallback) {
    const std::string type = read_string(member_or(object, key, fallback), member_path(path, key));
    auto builder = registry.create(type);
    if (!builder) {
      throw InputError(
          "", member_path(path, key),
          fmt::format("unknown plant '{}'{}; known: {}", printable_excerpt(type),
                      did_you_mean(type, registry.names()), join_names(registry.names())));
    }
    if (const std::string reason = builder->unavailable(); !reason.empty()) {
      throw InputError("", member_path(path, key), fmt::format("plant '{}': {}", type, reason));
    }
    return std::pair{type, std::move(builder)};
  };
  auto [type, builder] = plant_builder("type", Json("two-link-arm"));
  auto [nominal_type, nominal_builder] = plant_builder("nominal_type", Json(type));
  spec.type = type;
  spec.nominal_type = nominal_type;
  spec.truth = builder->schema(ModelRole::kTruth)
                   .resolve(member_or(object, "true", null_json()), member_path(path, "true"), 0);
  spec.nominal =
      nominal_builder->schema(ModelRole::kNominal)
          .resolve(member_or(object, "nominal", null_json()), member_path(path, "nominal"), 0);
  const Json& payload = member_or(object, "payload", null_json());
  if (!payload.is_null()) {
    spec.payload = Payload::schema().resolve(payload, member_path(path, "payload"), 0);
  }
  return spec;
}

/// Resolves the object `key` of the run against `binding` into `target`.
template <class Target>
void parse_settings_object(const Json& run, const std::string& run_path, const std::string& key,
                           const ParameterBinding<Target>& binding, std::size_t dof,
                           Target& target) {
  binding.assign(
      binding.schema().resolve(member_or(run, key, null_json()), member_path(run_path, key), dof),
      target);
}

/// The run object's own settings keys (horizon, mode, ...), which sit beside its other keys.
void parse_timing(const Json& run, const std::string& run_path, SimulationSettings& settings) {
  const auto& binding = run_settings::timing();
  Json own = Json::object();
  for (const std::string& key : binding.schema().names()) {
    if (const auto it = run.find(key); it != run.end()) own[key] = *it;
  }
  binding.assign(binding.schema().resolve(own, run_path, 0), settings);
}

/// Every key of the run resolved; `dof` from the built models.
void parse_run_body(const Json& run, const std::string& path, Eigen::Index dof, RunSpec& spec) {
  const auto n = static_cast<std::size_t>(dof);
  const Json& friction =
      member_or(member_or(run, "plant", empty_json_object()), "friction", null_json());
  if (!friction.is_null()) {
    spec.plant.friction = JointFriction::schema().resolve(
        friction, member_path(member_path(path, "plant"), "friction"), n);
  }
  spec.controller = read_component<Controller>(run, path, "controller", "controller", "", dof);
  spec.reference =
      read_component<ReferenceTrajectory>(run, path, "reference", "reference", "paper", dof);
  spec.disturbance =
      read_component<Disturbance>(run, path, "disturbance", "disturbance", "none", dof);

  const std::string initial_path = member_path(path, "initial_state");
  const Json& initial = require_member(run, path, "initial_state");
  require_object(initial, initial_path);
  reject_unknown_keys(initial, initial_path, kInitialState);
  spec.q0 = read_vector(require_member(initial, initial_path, "q"), member_path(initial_path, "q"),
                        Range::any(), "q", n);
  spec.dq0 = read_vector(member_or(initial, "dq", Json(0.0)), member_path(initial_path, "dq"),
                         Range::any(), "dq", n);

  SimulationSettings& s = spec.settings;
  parse_timing(run, path, s);
  parse_settings_object(run, path, "integrator", run_settings::integrator(), 0, s);
  parse_settings_object(run, path, "divergence", run_settings::divergence(), 0, s);
  parse_settings_object(run, path, "actuator", run_settings::actuator(), n, s);
  if (run.contains("sensing") && !run.at("sensing").is_null()) {
    parse_settings_object(run, path, "sensing", run_settings::sensing(), n, s.sensing);
    // Noise of zero everywhere is no noise: the record and the sensor model say "none".
    for (std::vector<double>* noise : {&s.sensing.position_noise, &s.sensing.velocity_noise}) {
      if (std::none_of(noise->begin(), noise->end(), [](double x) { return x > 0.0; })) {
        noise->clear();
      }
    }
  }
  run_settings::MetricRequest metrics;
  parse_settings_object(run, path, "metrics", run_settings::metrics(), 0, metrics);
  spec.settling_bands = metrics.settling_bands;
  // Half the horizon unless given; it must lie inside the horizon either way.
  spec.steady_window_start =
      read_number(Json(metrics.steady_window_start.value_or(s.horizon / 2.0)),
                  member_path(member_path(path, "metrics"), "steady_window_start"),
                  Range{0.0, s.horizon, false, true}, "steady_window_start");
}

// ---- 3. Validate: the rules that tie keys together, on the built models. ----

void require_multiple(double value, double step, const std::string& path,
                      const std::string& value_name, const std::string& step_name) {
  const double ratio = value / step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio) || std::round(ratio) < 1) {
    throw InputError("", path,
                     fmt::format("{} = {} must be a whole multiple of {} = {}", value_name,
                                 format_number(value), step_name, format_number(step)));
  }
}

/// The event grid must line up with the step: log and control instants are whole numbers of
/// steps (RK4), and the horizon is a whole number of log and control periods.
void check_time_grid(const RunSpec& spec, const std::string& run_path) {
  const SimulationSettings& s = spec.settings;
  const std::string integrator_path = member_path(run_path, "integrator");
  const std::string type_path = member_path(integrator_path, "type");
  const std::string horizon_path = member_path(run_path, "horizon");
  const std::string dt_path = member_path(integrator_path, "dt");
  if (s.dt > s.horizon) {
    throw InputError("", dt_path,
                     fmt::format("integrator.dt = {} is larger than horizon = {}",
                                 format_number(s.dt), format_number(s.horizon)));
  }
  // Below the simulator's step floor an adaptive step counts as collapsed, and a fixed step
  // barely moves the clock: such a step is an input error, not a divergence found at run time.
  if (const double floor = minimum_step(s.horizon); s.dt < floor) {
    throw InputError("", dt_path,
                     fmt::format("integrator.dt = {} is below the smallest step the simulator "
                                 "takes, {}; allowed: {} <= dt <= horizon",
                                 format_number(s.dt), format_number(floor), format_number(floor)));
  }
  const bool sampled = s.mode == SimulationMode::kSampledData;
  if (s.integrator == IntegratorType::kEngine && !sampled) {
    throw InputError("", type_path,
                     "integrator \"engine\" steps the plant with a held torque: it needs mode "
                     "\"sampled-data\"");
  }
  if (s.integrator == IntegratorType::kRk4) {
    require_multiple(s.log_period, s.dt, member_path(run_path, "log_period"), "log_period",
                     "integrator.dt");
    if (sampled) {
      require_multiple(s.control_period, s.dt, member_path(run_path, "control_period"),
                       "control_period", "integrator.dt");
    }
  }
  require_multiple(s.horizon, s.log_period, horizon_path, "horizon", "log_period");
  if (sampled) {
    require_multiple(s.horizon, s.control_period, horizon_path, "horizon", "control_period");
  }
}

/// What only a sampled-data run can have.
void check_sampled_data_keys(const Json& run, const RunSpec& spec, const std::string& path) {
  if (spec.settings.mode == SimulationMode::kSampledData) return;
  if (!spec.settings.torque_rate_limit.empty()) {
    throw InputError("", member_path(member_path(path, "actuator"), "rate_limit"),
                     "a torque rate limit needs mode \"sampled-data\"");
  }
  if (run.contains("sensing") && !run.at("sensing").is_null()) {
    throw InputError("", member_path(path, "sensing"),
                     "a sensor model needs mode \"sampled-data\"");
  }
}

/// The payload's switch and the engine's timestep against the run's periods.
void check_against_models(const RunSpec& spec, const PlantModels& models, const std::string& path) {
  const SimulationSettings& s = spec.settings;
  if (models.truth_with_payload && models.payload_time > 0.0) {
    // The integrator lands on every log instant, so the switch falls on a step boundary.
    require_multiple(models.payload_time, s.log_period,
                     member_path(member_path(path, "plant"), "payload") + ".time", "payload.time",
                     "log_period");
  }
  const double engine_step = engine_timestep(*models.truth);
  if (s.integrator != IntegratorType::kEngine) return;
  if (engine_step <= 0.0) {
    throw InputError("", member_path(path, "integrator") + ".type",
                     fmt::format("integrator \"engine\" needs a plant with a physics engine; "
                                 "plant type '{}' has none",
                                 spec.plant.type));
  }
  require_multiple(s.control_period, engine_step, member_path(path, "control_period"),
                   "control_period", "the engine timestep");
  require_multiple(s.log_period, engine_step, member_path(path, "log_period"), "log_period",
                   "the engine timestep");
  if (models.truth_with_payload) {
    throw InputError("", member_path(member_path(path, "plant"), "payload"),
                     "a payload step needs integrator \"rk4\" or \"dopri5\"");
  }
}

/// Configures every component once, so that cross-parameter errors surface before any run, and
/// estimates the run's cost from the controller's declared sizes.
void check_components(RunSpec& spec, const PlantModels& models, const std::string& path) {
  const Eigen::Index dof = spec.plant.dof;
  const auto controller = ControllerRegistry::instance().create(spec.controller.type);
  with_path_prefix(member_path(member_path(path, "controller"), "params"),
                   [&] { controller->configure(spec.controller.params, *models.nominal); });
  spec.cost = estimate_run_cost(
      spec.settings, static_cast<long>(dof), static_cast<long>(controller->state_size()),
      static_cast<long>(controller->signal_names().size()), engine_timestep(*models.truth));
  with_path_prefix(member_path(path, "reference"), [&] {
    ReferenceRegistry::instance()
        .create(spec.reference.type)
        ->configure(spec.reference.params, dof);
  });
  with_path_prefix(member_path(path, "disturbance"), [&] {
    DisturbanceRegistry::instance()
        .create(spec.disturbance.type)
        ->configure(spec.disturbance.params, dof);
  });
}

/// The key of a plant's built models: everything build() reads.
std::string plant_key(const PlantSpec& plant) {
  return Json::array({plant.type, plant.nominal_type, plant.truth, plant.nominal, plant.payload})
      .dump();
}

}  // namespace

RunReader::RunReader(std::filesystem::path base_directory)
    : base_directory_(std::move(base_directory)) {}

std::shared_ptr<const PlantModels> RunReader::models_of(const PlantSpec& plant,
                                                        const std::string& path) {
  const std::string key = plant_key(plant);
  if (const auto it = kept_.find(key); it != kept_.end()) return it->second;
  std::shared_ptr<const PlantModels> models;
  with_path_prefix(member_path(path, "plant"),
                   [&] { models = std::make_shared<const PlantModels>(plant.build()); });
  if (kept_.size() < kMaxKeptPlants) kept_.emplace(key, models);
  return models;
}

RunSpec RunReader::read(const Json& run, const std::string& path, bool is_sweep_run) {
  require_object(run, path);
  reject_unknown_keys(run, path, run_keys());
  RunSpec spec;
  spec.path = path;
  spec.id = read_string(require_member(run, path, "id"), member_path(path, "id"));
  // A sweep composes its runs' ids from names it checked itself, within kMaxRunIdLength.
  if (!is_sweep_run) require_name(spec.id, member_path(path, "id"), "run id");
  spec.description =
      read_string(member_or(run, "description", Json("")), member_path(path, "description"));
  spec.group = read_string(member_or(run, "group", Json("")), member_path(path, "group"));

  spec.plant = parse_plant(run, path, base_directory_);
  const std::shared_ptr<const PlantModels> models = models_of(spec.plant, path);
  spec.plant.dof = models->truth->dof();
  parse_run_body(run, path, spec.plant.dof, spec);

  check_time_grid(spec, path);
  check_sampled_data_keys(run, spec, path);
  check_against_models(spec, *models, path);
  check_components(spec, *models, path);
  // Kept only when shared with later runs or within the cap; otherwise the run builds its own.
  if (kept_.count(plant_key(spec.plant)) > 0) spec.plant.built = models;
  return spec;
}

}  // namespace ctrlbench
