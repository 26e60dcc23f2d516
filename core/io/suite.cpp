#include "core/io/suite.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/io/file_digest.hpp"
#include "core/io/identifier.hpp"
#include "core/io/json_line_map.hpp"
#include "core/io/json_path.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/nearest_name.hpp"
#include "core/io/printable_text.hpp"
#include "core/io/suite_keys.hpp"
#include "core/io/text_file.hpp"
#include "core/model/joint_friction.hpp"
#include "core/model/physics_engine.hpp"
#include "core/model/plant_builder.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/reference_trajectory.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

using namespace suite_keys;

const Json& member_or(const Json& object, const std::string& key, const Json& fallback) {
  const auto it = object.find(key);
  return it == object.end() ? fallback : *it;
}

const Json kEmptyObject = Json::object();
const Json kNull = Json();
const Json kEmptyArray = Json::array();

/// Reads `{type, params}` of a registered component kind and resolves its parameters.
template <typename Product>
ComponentSpec read_component(const Json& run, const std::string& run_path, const std::string& key,
                             const std::string& kind, const std::string& default_type,
                             Eigen::Index dof) {
  const std::string path = member_path(run_path, key);
  const Json& object = member_or(run, key, kEmptyObject);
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
        fmt::format("unknown {} '{}'{}; known: {}", kind, printable_excerpt(spec.type),
                    did_you_mean(spec.type, registry.names()), join_names(registry.names())));
  }
  const std::string params_path = member_path(path, "params");
  spec.params = instance->schema().resolve(member_or(object, "params", kNull), params_path,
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
    // A file the component read (a URDF, an MJCF) stays named in the message.
    throw InputError("", path,
                     error.file().empty() ? error.detail()
                                          : fmt::format("{}: {}", error.file(), error.detail()));
  }
}

SensorSettings read_sensing(const Json& sensing, const std::string& path, Eigen::Index dof) {
  const ParameterSchema& kSchema = suite_keys::sensing();
  const Json p = kSchema.resolve(sensing, path, static_cast<std::size_t>(dof));
  SensorSettings out;
  const auto noise = [](const Json& v) {
    auto list = v.get<std::vector<double>>();
    const bool any = std::any_of(list.begin(), list.end(), [](double x) { return x > 0.0; });
    return any ? list : std::vector<double>();
  };
  out.position_noise = noise(p.at("position_noise"));
  out.velocity_noise = noise(p.at("velocity_noise"));
  out.position_resolution = p.at("position_resolution").get<double>();
  out.velocity_from_position = p.at("velocity") == "finite-difference";
  out.velocity_filter_cutoff = p.at("velocity_filter_cutoff").get<double>();
  out.delay_periods = p.at("delay").get<long long>();
  out.seed = p.at("seed").get<std::uint64_t>();
  return out;
}

PlantSpec read_plant(const Json& run, const std::string& run_path,
                     const std::filesystem::path& base_directory) {
  const std::string path = member_path(run_path, "plant");
  const Json& object = member_or(run, "plant", kEmptyObject);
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
                   .resolve(member_or(object, "true", kNull), member_path(path, "true"), 0);
  spec.nominal = nominal_builder->schema(ModelRole::kNominal)
                     .resolve(member_or(object, "nominal", kNull), member_path(path, "nominal"), 0);
  const Json& payload = member_or(object, "payload", kNull);
  if (!payload.is_null()) {
    spec.payload = Payload::schema().resolve(payload, member_path(path, "payload"), 0);
  }
  with_path_prefix(path, [&] { spec.dof = spec.build().truth->dof(); });
  const Json& friction = member_or(object, "friction", kNull);
  if (!friction.is_null()) {
    spec.friction = JointFriction::schema().resolve(friction, member_path(path, "friction"),
                                                    static_cast<std::size_t>(spec.dof));
  }
  return spec;
}

void require_multiple(double value, double step, const std::string& path,
                      const std::string& value_name, const std::string& step_name) {
  const double ratio = value / step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * std::max(1.0, ratio) || std::round(ratio) < 1) {
    throw InputError("", path,
                     fmt::format("{} = {} must be a whole multiple of {} = {}", value_name,
                                 format_number(value), step_name, format_number(step)));
  }
}

SimulationSettings read_settings(const Json& run, const std::string& run_path) {
  SimulationSettings s;
  const auto number = [&](const Json& object, const std::string& parent, const std::string& key,
                          double fallback, const Range& range) {
    return read_number(member_or(object, key, Json(fallback)), member_path(parent, key), range,
                       key);
  };
  s.horizon = number(run, run_path, "horizon", s.horizon, Range::greater_than(0.0));

  const std::string mode_path = member_path(run_path, "mode");
  s.mode = read_choice(member_or(run, "mode", Json("continuous")), mode_path,
                       {"continuous", "sampled-data"}) == 0
               ? SimulationMode::kContinuous
               : SimulationMode::kSampledData;
  s.control_period =
      number(run, run_path, "control_period", s.control_period, Range::greater_than(0.0));
  s.log_period = number(run, run_path, "log_period", s.log_period, Range::greater_than(0.0));

  const std::string integrator_path = member_path(run_path, "integrator");
  const Json& integrator = member_or(run, "integrator", kEmptyObject);
  require_object(integrator, integrator_path);
  reject_unknown_keys(integrator, integrator_path, kIntegrator);
  const std::string type_path = member_path(integrator_path, "type");
  static const IntegratorType kTypes[] = {IntegratorType::kRk4, IntegratorType::kDopri5,
                                          IntegratorType::kEngine};
  s.integrator = kTypes[read_choice(member_or(integrator, "type", Json("rk4")), type_path,
                                    {"rk4", "dopri5", "engine"})];
  s.dt = number(integrator, integrator_path, "dt", s.dt, Range::greater_than(0.0));
  s.abs_tol = number(integrator, integrator_path, "abs_tol", s.abs_tol, Range::greater_than(0.0));
  s.rel_tol = number(integrator, integrator_path, "rel_tol", s.rel_tol, Range::greater_than(0.0));

  const std::string divergence_path = member_path(run_path, "divergence");
  const Json& divergence = member_or(run, "divergence", kEmptyObject);
  require_object(divergence, divergence_path);
  reject_unknown_keys(divergence, divergence_path, kDivergence);
  s.max_state_norm = number(divergence, divergence_path, "max_state_norm", s.max_state_norm,
                            Range::greater_than(0.0));
  s.wall_time_limit =
      number(run, run_path, "wall_time_limit", s.wall_time_limit, Range::at_least(0.0));

  // The event grid must line up with the step: log and control instants are whole numbers of
  // steps (RK4), and the horizon is a whole number of log and control periods.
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
  return s;
}

/// `is_sweep_run`: the run's id was composed by its sweep, which checked its parts.
RunSpec read_run(const Json& run, const std::string& path,
                 const std::filesystem::path& base_directory, bool is_sweep_run) {
  require_object(run, path);
  reject_unknown_keys(run, path, kRun);
  RunSpec spec;
  spec.path = path;
  spec.id = read_string(require_member(run, path, "id"), member_path(path, "id"));
  // A sweep composes its runs' ids from names it checked itself, within kMaxRunIdLength.
  if (!is_sweep_run) require_name(spec.id, member_path(path, "id"), "run id");
  spec.description =
      read_string(member_or(run, "description", Json("")), member_path(path, "description"));
  spec.group = read_string(member_or(run, "group", Json("")), member_path(path, "group"));
  spec.plant = read_plant(run, path, base_directory);
  const Eigen::Index dof = spec.plant.dof;
  spec.controller = read_component<Controller>(run, path, "controller", "controller", "", dof);
  spec.reference =
      read_component<ReferenceTrajectory>(run, path, "reference", "reference", "paper", dof);
  spec.disturbance =
      read_component<Disturbance>(run, path, "disturbance", "disturbance", "none", dof);

  const std::string initial_path = member_path(path, "initial_state");
  const Json& initial = require_member(run, path, "initial_state");
  require_object(initial, initial_path);
  reject_unknown_keys(initial, initial_path, kInitialState);
  const auto n = static_cast<std::size_t>(dof);
  spec.q0 = read_vector(require_member(initial, initial_path, "q"), member_path(initial_path, "q"),
                        Range::any(), "q", n);
  spec.dq0 = read_vector(member_or(initial, "dq", Json(0.0)), member_path(initial_path, "dq"),
                         Range::any(), "dq", n);

  spec.settings = read_settings(run, path);

  const std::string actuator_path = member_path(path, "actuator");
  const Json& actuator = member_or(run, "actuator", kEmptyObject);
  require_object(actuator, actuator_path);
  reject_unknown_keys(actuator, actuator_path, kActuator);
  const Json& limit = member_or(actuator, "torque_limit", kNull);
  if (!limit.is_null()) {
    spec.settings.torque_limit = read_number_list(limit, member_path(actuator_path, "torque_limit"),
                                                  Range::greater_than(0.0), "torque_limit", n);
  }
  const bool sampled = spec.settings.mode == SimulationMode::kSampledData;
  const Json& rate = member_or(actuator, "rate_limit", kNull);
  if (!rate.is_null()) {
    const std::string rate_path = member_path(actuator_path, "rate_limit");
    if (!sampled) {
      throw InputError("", rate_path, "a torque rate limit needs mode \"sampled-data\"");
    }
    spec.settings.torque_rate_limit =
        read_number_list(rate, rate_path, Range::greater_than(0.0), "rate_limit", n);
  }
  const Json& sensing = member_or(run, "sensing", kNull);
  if (!sensing.is_null()) {
    const std::string sensing_path = member_path(path, "sensing");
    if (!sampled) {
      throw InputError("", sensing_path, "a sensor model needs mode \"sampled-data\"");
    }
    spec.settings.sensing = read_sensing(sensing, sensing_path, dof);
  }

  const std::string metrics_path = member_path(path, "metrics");
  const Json& metrics = member_or(run, "metrics", kEmptyObject);
  require_object(metrics, metrics_path);
  reject_unknown_keys(metrics, metrics_path, kMetrics);
  const std::string bands_path = member_path(metrics_path, "settling_bands");
  static const Json kDefaultBands = Json::array({0.01, 0.001});
  const Json& bands = member_or(metrics, "settling_bands", kDefaultBands);
  if (bands.is_array() && bands.size() > kMaxSettlingBands) {
    throw InputError("", bands_path,
                     fmt::format("{} settling bands; allowed: at most {} (each is a column of "
                                 "every table)",
                                 bands.size(), kMaxSettlingBands));
  }
  spec.settling_bands = read_number_list(bands, bands_path, Range::greater_than(0.0), "band", 0);
  spec.steady_window_start =
      read_number(member_or(metrics, "steady_window_start", Json(spec.settings.horizon / 2.0)),
                  member_path(metrics_path, "steady_window_start"),
                  Range{0.0, spec.settings.horizon, false, true}, "steady_window_start");

  // Configure every component once now, so cross-parameter errors surface before any run.
  const PlantModels models = spec.plant.build();
  const SimulationSettings& s = spec.settings;
  if (models.truth_with_payload && models.payload_time > 0.0) {
    // The integrator lands on every log instant, so the switch falls on a step boundary.
    require_multiple(models.payload_time, s.log_period,
                     member_path(member_path(path, "plant"), "payload") + ".time", "payload.time",
                     "log_period");
  }
  const double engine_step = engine_timestep(*models.truth);
  const std::string integrator_type_path = member_path(path, "integrator") + ".type";
  if (s.integrator == IntegratorType::kEngine) {
    if (engine_step <= 0.0) {
      throw InputError("", integrator_type_path,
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
  const auto controller = ControllerRegistry::instance().create(spec.controller.type);
  with_path_prefix(member_path(member_path(path, "controller"), "params"),
                   [&] { controller->configure(spec.controller.params, *models.nominal); });
  spec.cost =
      estimate_run_cost(s, static_cast<long>(dof), static_cast<long>(controller->state_size()),
                        static_cast<long>(controller->signal_names().size()), engine_step);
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
  return spec;
}

/// read_run on the merged run; an error in a value the run took from "defaults" names the path
/// under "defaults", where the user has to fix it.
RunSpec read_run_attributing_defaults(const Json& merged, const Json& own, const std::string& path,
                                      const std::filesystem::path& base_directory,
                                      bool is_sweep_run) {
  try {
    return read_run(merged, path, base_directory, is_sweep_run);
  } catch (const InputError& error) {
    const std::string prefix = path + ".";
    const std::string& where = error.json_path();
    if (where.rfind(prefix, 0) != 0) throw;
    const std::string rest = where.substr(prefix.size());
    const std::string key = rest.substr(0, rest.find_first_of(".["));
    if (own.contains(key)) throw;
    throw InputError("", member_path("defaults", rest), error.detail() + " (used by " + path + ")");
  }
}

/// Refuses a run whose estimated work or memory exceeds `limits`, and gives its Dormand-Prince
/// steps the same bound while it runs.
void apply_limits(RunSpec& run, const RunLimits& limits) {
  require_within_limits(run.cost, limits, run.id, run.path);
  run.settings.max_steps = limits.max_steps;
}

std::vector<double> to_list(const Vector& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

const ParameterSchema& suite_keys::sensing() {
  static const ParameterSchema kSchema =
      ParameterSchema()
          .joint_vector("position_noise", 0.0, Range::at_least(0.0), "rad",
                        "standard deviation of Gaussian noise on q")
          .joint_vector("velocity_noise", 0.0, Range::at_least(0.0), "rad/s",
                        "standard deviation of Gaussian noise on dq (velocity: measured)")
          .number("position_resolution", 0.0, Range::at_least(0.0), "rad",
                  "encoder quantisation step of q; 0: none")
          .choice("velocity", "measured", {"measured", "finite-difference"},
                  "dq from a velocity sensor, or a filtered finite difference of q")
          .number("velocity_filter_cutoff", 50.0, Range::greater_than(0.0), "Hz",
                  "cut-off of the first-order filter on the finite difference")
          .integer("delay", 0, Range::at_least(0), "measurement delay in control periods")
          .integer("seed", 1, Range::at_least(0), "seed of the noise");
  return kSchema;
}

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
              {"initial_state", {{"q", to_list(q0)}, {"dq", to_list(dq0)}}},
              {"horizon", s.horizon},
              {"mode", mode_name(s.mode)},
              {"log_period", s.log_period},
              {"integrator", {{"type", integrator_name(s.integrator)}, {"dt", s.dt}}},
              {"metrics",
               {{"settling_bands", settling_bands}, {"steady_window_start", steady_window_start}}},
              {"divergence", {{"max_state_norm", s.max_state_norm}}},
              {"wall_time_limit", s.wall_time_limit},
              {"actuator",
               {{"torque_limit", s.torque_limit.empty() ? Json() : Json(s.torque_limit)},
                {"rate_limit", s.torque_rate_limit.empty() ? Json() : Json(s.torque_rate_limit)}}}};
  if (!s.sensing.ideal()) {
    const SensorSettings& m = s.sensing;
    run["sensing"] = {{"position_noise", m.position_noise},
                      {"velocity_noise", m.velocity_noise},
                      {"position_resolution", m.position_resolution},
                      {"velocity", m.velocity_from_position ? "finite-difference" : "measured"},
                      {"velocity_filter_cutoff", m.velocity_filter_cutoff},
                      {"delay", m.delay_periods},
                      {"seed", m.seed}};
  }
  if (s.mode == SimulationMode::kSampledData) run["control_period"] = s.control_period;
  if (s.integrator == IntegratorType::kDopri5) {
    run["integrator"]["abs_tol"] = s.abs_tol;
    run["integrator"]["rel_tol"] = s.rel_tol;
  }
  if (!sweep.is_null()) run["sweep"] = sweep;
  return run;
}

const RunSpec* Suite::find(const std::string& id) const {
  for (const auto& run : runs) {
    if (run.id == id) return &run;
  }
  return nullptr;
}

std::vector<std::string> Suite::ids() const {
  std::vector<std::string> out;
  for (const auto& run : runs) out.push_back(run.id);
  return out;
}

Suite parse_suite(const Json& document, const std::string& file, const SuiteOptions& options) {
  try {
    require_object(document, "");
    reject_unknown_keys(document, "", kSuite);
    Suite suite;
    suite.file = file;
    // The name is the output folder (results/<name>) when --out is not given, so it is a name
    // like a run id: never "..", "/etc" or empty. Without one, the file's stem made safe.
    if (document.contains("name")) {
      suite.name = read_string(document.at("name"), "name");
      require_name(suite.name, "name", "suite name");
    } else {
      suite.name = name_safe(std::filesystem::path(file).stem().string());
      if (!name_problem(suite.name).empty()) suite.name = "suite";
    }
    suite.description = read_string(member_or(document, "description", Json("")), "description");
    // Plugins first: the runs may name their controllers.
    const Json& plugins = member_or(document, "plugins", kEmptyArray);
    if (!plugins.is_array()) {
      throw InputError(
          "", "plugins",
          "expected an array of plugin paths or names, got " + json_type_name(plugins));
    }
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      const std::string path = element_path("plugins", i);
      const std::string given = read_string(plugins[i], path);
      try {
        // A suite file's plugin runs code: loaded only with consent, never under --dry-run.
        load_suite_plugin(given, std::filesystem::path(file).parent_path(),
                          options.allow_suite_plugins, options.load_plugins);
      } catch (const InputError& error) {
        throw InputError("", path,
                         error.file().empty()
                             ? error.detail()
                             : fmt::format("{}: {}", error.file(), error.detail()));
      }
      suite.plugins.push_back(given);
    }
    const RunLimits limits = resolve_run_limits(
        run_limits_schema().resolve(member_or(document, "limits", kNull), "limits", 0),
        options.max_steps, options.max_log_megabytes);
    const Json& defaults = member_or(document, "defaults", kEmptyObject);
    require_object(defaults, "defaults");
    reject_unknown_keys(defaults, "defaults", kRun);
    if (defaults.contains("id"))
      throw InputError("", "defaults.id", "a run id cannot be a default");
    const std::filesystem::path base_directory = std::filesystem::path(file).parent_path();
    const Json& runs = member_or(document, "runs", kEmptyArray);
    if (!runs.is_array()) {
      throw InputError("", "runs", "expected an array of runs, got " + json_type_name(runs));
    }
    std::set<std::string> seen;
    const auto add_run = [&](RunSpec&& run, const std::string& id_path) {
      if (!seen.insert(run.id).second) {
        throw InputError("", id_path, "duplicate run id '" + run.id + "'");
      }
      apply_limits(run, limits);
      suite.runs.push_back(std::move(run));
    };
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string path = element_path("runs", i);
      require_object(runs[i], path);
      Json merged = defaults;
      merged.merge_patch(runs[i]);  // RFC 7396: the run's own values win, objects merge
      add_run(read_run_attributing_defaults(merged, runs[i], path, base_directory, false),
              member_path(path, "id"));
    }
    const Json& sweeps = member_or(document, "sweeps", kEmptyArray);
    if (!sweeps.is_array()) {
      throw InputError("", "sweeps", "expected an array of sweeps, got " + json_type_name(sweeps));
    }
    // Counted in floating point, so that no product of counts wraps: the refusal names the
    // true size, and nothing is expanded before it.
    double planned = static_cast<double>(runs.size());
    for (std::size_t i = 0; i < sweeps.size(); ++i) {
      SweepDefinition sweep = read_sweep_definition(sweeps[i], element_path("sweeps", i));
      planned += sweep.run_count_estimate();
      if (planned > static_cast<double>(options.max_runs)) {
        throw InputError("", sweep.json_path,
                         fmt::format("sweep '{}' has {} runs, which brings the suite to {}, more "
                                     "than the limit of {}; check the counts, or raise the limit "
                                     "with --max-runs N",
                                     sweep.id, format_number(sweep.run_count_estimate()),
                                     format_number(planned), options.max_runs));
      }
      const std::string run_path = member_path(sweep.json_path, "run");
      const auto read = [&](const Json& run) {
        try {
          return read_run_attributing_defaults(run, sweep.run_template, run_path, base_directory,
                                               true);
        } catch (const InputError& error) {
          throw InputError(
              "", error.json_path(),
              fmt::format("{} (run {})", error.detail(), run.value("id", std::string())));
        }
      };
      expand_sweep(
          sweep, defaults, [&](const Json& run) { return read(run).resolved_json(); },
          [&](SweepRun&& expanded) {
            RunSpec run = read(expanded.run);
            run.path = run_path;
            run.group = run.group.empty() ? sweep.group : run.group;
            run.sweep = std::move(expanded.sweep);
            run.write_timeseries = sweep.timeseries;
            add_run(std::move(run), member_path(sweep.json_path, "id"));
          });
      suite.sweeps.push_back(std::move(sweep));
    }
    if (suite.runs.empty()) {
      throw InputError("", "runs",
                       "the suite has no run: expected a non-empty array of runs, or \"sweeps\"");
    }
    Json resolved = Json::array();
    for (const auto& run : suite.runs) resolved.push_back(run.resolved_json());
    suite.run_hash = sha256_hex(resolved.dump());
    return suite;
  } catch (const InputError& error) {
    throw error.in_file(file);
  }
}

RunSpec parse_run(const Json& run, const std::string& file,
                  const std::filesystem::path& base_directory, const RunLimits& limits) {
  try {
    RunSpec spec = read_run(run, "", base_directory, false);
    apply_limits(spec, limits);
    return spec;
  } catch (const InputError& error) {
    throw error.in_file(file);
  }
}

Suite load_suite(const std::filesystem::path& file, const SuiteOptions& options) {
  const std::string text = read_text_file(file, FileKind::kSuite);
  const Json document = parse_json_text(text, file.string());
  try {
    Suite suite = parse_suite(document, file.string(), options);
    suite.sha256 = sha256_hex(text);
    return suite;
  } catch (const InputError& error) {
    // The DOM has no positions: find the line of the error's JSON path in the text.
    throw error.at_line(JsonLineMap(text).line_of(error.json_path()));
  }
}

}  // namespace ctrlbench
