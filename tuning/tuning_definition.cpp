#include "tuning/tuning_definition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/identifier.hpp"
#include "core/params/range.hpp"
#include "core/params/value_reader.hpp"
#include "core/sweep/random_stream.hpp"
#include "tuning/free_parameter_name.hpp"
#include "tuning/tuning_settings.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

using tuning_settings::kBudgetKeys;
using tuning_settings::kMaxFrontPoints;

const SweepDefinition& find_sweep(const Suite& suite, const Json& section,
                                  const std::string& section_path, const std::string& key) {
  const std::string path = member_path(section_path, key);
  const std::string id = read_string(require_member(section, section_path, key), path);
  for (const auto& sweep : suite.sweeps) {
    if (sweep.id == id) return sweep;
  }
  std::vector<std::string> ids;
  for (const auto& sweep : suite.sweeps) ids.push_back(sweep.id);
  throw InputError("", path,
                   fmt::format("no sweep '{}' in the suite; allowed: {}", id,
                               ids.empty() ? std::string("(the suite has no sweep)")
                                           : fmt::format("{}", fmt::join(ids, ", "))));
}

FreeParameter read_free_parameter(const Json& object, const std::string& path,
                                  const ParameterSchema& schema, Eigen::Index dof) {
  const auto& declared = tuning_settings::free_parameter();
  FreeParameter free = declared.values(declared.schema().resolve(object, path, 0));
  const auto [parameter, entry] = parse_free_parameter_name(free.name, member_path(path, "name"));
  free.parameter = parameter;
  free.entry = entry;
  const ParameterSpec* spec = nullptr;
  std::vector<std::string> numbers;
  for (const auto& candidate : schema.parameters()) {
    const bool is_number = candidate.type == ParameterType::kNumber ||
                           (candidate.type == ParameterType::kNumberList && !candidate.optional);
    if (is_number) numbers.push_back(candidate.name);
    if (candidate.name == parameter && is_number) spec = &candidate;
  }
  if (spec == nullptr) {
    throw InputError("", member_path(path, "name"),
                     fmt::format("'{}' is not a number parameter of the controller; allowed: {}",
                                 parameter, fmt::join(numbers, ", ")));
  }
  if (entry.has_value()) {
    const std::size_t entries =
        spec->list_size_is_dof ? static_cast<std::size_t>(dof) : spec->list_size;
    if (spec->type != ParameterType::kNumberList || *entry >= entries) {
      throw InputError(
          "", member_path(path, "name"),
          spec->type != ParameterType::kNumberList
              ? fmt::format("'{}' is a number, not a joint vector; allowed: {}", parameter,
                            parameter)
              : fmt::format("joint {} of '{}', which has {} entries; allowed: {}[0] to {}[{}]",
                            *entry, parameter, entries, parameter, parameter, entries - 1));
    }
  }
  free.unit = spec->unit;
  for (const auto& [key, value] : {std::pair<const char*, double>{"low", free.low},
                                   std::pair<const char*, double>{"high", free.high}}) {
    if (!spec->range.contains(value)) {
      throw InputError(
          "", member_path(path, key),
          fmt::format("{} is outside the range of '{}'; allowed: {}", format_number(value),
                      parameter, spec->range.describe(parameter)));
    }
  }
  if (!(free.low < free.high)) {
    throw InputError("", member_path(path, "high"),
                     fmt::format("the bounds are empty: low = {}, high = {}; allowed: high > low",
                                 format_number(free.low), format_number(free.high)));
  }
  if (free.scale == ParameterScale::kLog && !(free.low > 0.0)) {
    throw InputError("", member_path(path, "low"),
                     fmt::format("a log scale needs low > 0, got {}; allowed: low > 0, or "
                                 "\"scale\": \"linear\"",
                                 format_number(free.low)));
  }
  // The optimizer's coordinate x in [0, 1] maps to low + x (high - low), or low (high/low)^x:
  // bounds whose span or ratio overflows would hand the runs infinite gains.
  const double span =
      free.scale == ParameterScale::kLog ? free.high / free.low : free.high - free.low;
  if (!std::isfinite(span)) {
    throw InputError("", member_path(path, "high"),
                     fmt::format("the bounds low = {}, high = {} make candidates that are not "
                                 "finite ({} overflows); allowed: bounds whose {} is finite",
                                 format_number(free.low), format_number(free.high),
                                 free.scale == ParameterScale::kLog ? "high / low" : "high - low",
                                 free.scale == ParameterScale::kLog ? "ratio" : "difference"));
  }
  return free;
}

/// "at_most_per_joint": [limit per joint]. The column becomes max_i value_i / limit_i, the
/// fraction of its limit the most loaded joint reached, bounded by 1; the number of joints is
/// checked against the plant once the runs are known (read_tuning_definition).
void read_per_joint_budget(const Json& object, const std::string& path, CaseMetric& metric) {
  const std::string limits_path = member_path(path, "at_most_per_joint");
  if (object.contains("at_most")) {
    throw InputError("", member_path(path, "at_most"),
                     "a budget gives at_most or at_most_per_joint, not both; allowed: one of them");
  }
  metric.at_most_per_joint = read_joint_limits(metric.column, object.at("at_most_per_joint"),
                                               member_path(path, "metric"), limits_path);
  metric.at_most = 1.0;
  metric.column = per_joint_fraction_column(std::move(metric.column), metric.at_most_per_joint);
}

/// "at_most": [b1, b2, ...]: the bounds of a front, positive and increasing.
void read_budget_front(const Json& values, const std::string& path, CaseMetric& metric) {
  if (values.size() < 2 || values.size() > kMaxFrontPoints) {
    throw InputError("", path,
                     fmt::format("a front of {} bounds; allowed: 2 to {} increasing bounds, or "
                                 "one number",
                                 values.size(), kMaxFrontPoints));
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double bound =
        read_number(values[i], element_path(path, i), Range::greater_than(0.0), "at_most");
    if (!metric.front_at_most.empty() && !(bound > metric.front_at_most.back())) {
      throw InputError("", element_path(path, i),
                       fmt::format("{} after {}; allowed: increasing bounds (the front is tuned "
                                   "from the tightest to the loosest)",
                                   bound, metric.front_at_most.back()));
    }
    metric.front_at_most.push_back(bound);
  }
  metric.at_most = metric.front_at_most.front();
}

CaseMetric read_case_metric(const Json& object, const std::string& path, bool is_budget) {
  CaseMetric metric;
  metric.json_path = path;
  if (!is_budget) {
    // An objective term is declared (tuning_settings.hpp); a budget's at_most takes a number or
    // a front's array, which a declaration does not express.
    const auto& declared = tuning_settings::objective_term();
    const auto term = declared.values(declared.schema().resolve(object, path, 0));
    metric.column = metric_column(term.metric, member_path(path, "metric"));
    metric.aggregate = term.aggregate;
    metric.weight = term.weight;
    return metric;
  }
  require_object(object, path);
  reject_unknown_keys(object, path, kBudgetKeys);
  const std::string name =
      read_string(require_member(object, path, "metric"), member_path(path, "metric"));
  metric.column = metric_column(name, member_path(path, "metric"));
  // A budget holds on every case unless it says otherwise.
  metric.aggregate =
      object.contains("aggregate")
          ? read_enum(object.at("aggregate"), member_path(path, "aggregate"), kCaseAggregateNames)
          : CaseAggregate::kMax;
  if (object.contains("at_most_per_joint")) {
    read_per_joint_budget(object, path, metric);
  } else if (object.contains("at_most") && object.at("at_most").is_array()) {
    read_budget_front(object.at("at_most"), member_path(path, "at_most"), metric);
  } else {
    metric.at_most = read_number(require_member(object, path, "at_most"),
                                 member_path(path, "at_most"), Range::greater_than(0.0), "at_most");
  }
  return metric;
}

std::vector<CaseMetric> read_case_metrics(const Json& value, const std::string& path,
                                          bool is_budget) {
  std::vector<CaseMetric> out;
  if (value.is_object()) {
    out.push_back(read_case_metric(value, path, is_budget));
    return out;
  }
  if (!value.is_array() || (value.empty() && !is_budget)) {
    throw InputError("", path,
                     fmt::format("expected {}, got {}",
                                 is_budget ? "an array of {metric, aggregate, at_most}"
                                           : "{metric, aggregate, weight} or a non-empty array "
                                             "of them",
                                 json_type_name(value)));
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(read_case_metric(value[i], element_path(path, i), is_budget));
  }
  return out;
}

OptimizerSettings read_optimizer(const Json& object, const std::string& path) {
  const auto& declared = tuning_settings::optimizer();
  const OptimizerSettings settings = declared.values(declared.schema().resolve(object, path, 0));
  if (settings.global_evaluations + settings.local_evaluations == 0) {
    throw InputError("", member_path(path, "global_evaluations"),
                     "the optimizer may evaluate no candidate; allowed: global_evaluations + "
                     "local_evaluations >= 1");
  }
  return settings;
}

/// The sample seeds of a sweep's random part (empty without one).
std::set<std::uint64_t> sample_seeds(const SweepDefinition& sweep) {
  std::set<std::uint64_t> seeds;
  for (std::size_t k = 0; k < sweep.sample_count; ++k) {
    seeds.insert(sample_seed(sweep.master_seed, k));
  }
  return seeds;
}

}  // namespace

std::vector<double> read_joint_limits(const MetricColumn& column, const Json& limits,
                                      const std::string& metric_path,
                                      const std::string& limits_path) {
  if (!column.per_joint) {
    std::vector<std::string> allowed;
    for (const MetricDeclaration& declared : metric_declarations()) {
      if (declared.per_joint) allowed.push_back(declared.name);
    }
    throw InputError("", metric_path,
                     fmt::format("'{}' has no value per joint to bound joint by joint; allowed "
                                 "with at_most_per_joint: {}",
                                 column.name, fmt::join(allowed, ", ")));
  }
  if (!limits.is_array() || limits.empty()) {
    throw InputError(
        "", limits_path,
        fmt::format("expected an array of one limit per joint, got {}", json_type_name(limits)));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < limits.size(); ++i) {
    out.push_back(read_number(limits[i], element_path(limits_path, i), Range::greater_than(0.0),
                              "a joint's limit"));
  }
  return out;
}

std::vector<std::vector<const RunSpec*>> runs_per_controller(const TuningDefinition& definition,
                                                             const Suite& suite,
                                                             const std::string& sweep_id) {
  std::vector<std::vector<const RunSpec*>> out(definition.controllers.size());
  for (const auto& run : suite.runs) {
    if (!run.sweep.is_object() || run.sweep.value("id", std::string()) != sweep_id) continue;
    for (std::size_t c = 0; c < definition.controllers.size(); ++c) {
      if (run.controller.type == definition.controllers[c].type) out[c].push_back(&run);
    }
  }
  return out;
}

namespace {

/// "certify" and "robust": the falsify search of each budget of aggregate max, over the test
/// sweep's box.
CertifySettings read_certify(const Json& section, const Suite& suite,
                             const TuningDefinition& definition, const std::string& path) {
  CertifySettings settings;
  const std::string certify_path = member_path(path, "certify");
  const Json certify = member_or(section, "certify", empty_json_object());
  require_object(certify, certify_path);
  reject_unknown_keys(certify, certify_path, tuning_settings::kCertifyKeys);
  settings.search = read_search_settings(member_or(certify, "search", empty_json_object()),
                                         member_path(certify_path, "search"));
  if (certify.contains("confidence")) {
    settings.confidence =
        read_number(certify.at("confidence"), member_path(certify_path, "confidence"),
                    Range::open(0.0, 1.0), "confidence");
  }
  if (section.contains("robust")) {
    const std::string robust_path = member_path(path, "robust");
    const Json& robust = section.at("robust");
    require_object(robust, robust_path);
    reject_unknown_keys(robust, robust_path, tuning_settings::kRobustKeys);
    settings.robust_rounds = read_integer(
        require_member(robust, robust_path, "rounds"), member_path(robust_path, "rounds"),
        Range::closed(1, static_cast<double>(kMaxRobustRounds)), "rounds");
  }
  const bool any =
      std::any_of(definition.budget.begin(), definition.budget.end(),
                  [](const CaseMetric& b) { return b.aggregate == CaseAggregate::kMax; });
  if (!any) {
    throw InputError("", section.contains("certify") ? certify_path : member_path(path, "robust"),
                     "the section has no budget of aggregate max, a bound on every case, to "
                     "certify; allowed: a budget {metric, \"aggregate\": \"max\", at_most}");
  }
  const auto test =
      std::find_if(suite.sweeps.begin(), suite.sweeps.end(),
                   [&](const SweepDefinition& s) { return s.id == definition.test_sweep; });
  settings.box = sweep_support_axes(
      *test, fmt::format("the certificate of tuning section '{}'", definition.id),
      member_path(path, "test"), "a test sweep whose random axes are uniform or log-uniform");
  return settings;
}

}  // namespace

TuningDefinition read_tuning_definition(const Json& section, const Suite& suite,
                                        const std::string& path) {
  require_object(section, path);
  reject_unknown_keys(section, path, tuning_settings::kSectionKeys);
  TuningDefinition definition;
  definition.json_path = path;
  definition.id = section.contains("id") ? read_string(section.at("id"), member_path(path, "id"))
                                         : std::string("tuning");
  require_name(definition.id, member_path(path, "id"), "section id");
  if (section.contains("description")) {
    definition.description =
        read_string(section.at("description"), member_path(path, "description"));
  }
  const SweepDefinition& training = find_sweep(suite, section, path, "training");
  const SweepDefinition& test = find_sweep(suite, section, path, "test");
  definition.training_sweep = training.id;
  definition.test_sweep = test.id;
  if (training.id == test.id) {
    throw InputError("", member_path(path, "test"),
                     fmt::format("the test sweep is the training sweep '{}'; allowed: another "
                                 "sweep, whose cases no tuner sees",
                                 training.id));
  }
  // Held out means no shared case: a test sample with a training sample's seed would draw the
  // same initial state, plant and disturbance.
  const std::set<std::uint64_t> training_seeds = sample_seeds(training);
  for (const std::uint64_t seed : sample_seeds(test)) {
    if (training_seeds.count(seed) != 0) {
      throw InputError(
          "", member_path(test.json_path, "random.seed"),
          fmt::format("the test sweep '{}' shares sample seed {} with the training "
                      "sweep '{}' (master seeds {} and {}); allowed: a master seed "
                      "whose samples the training sweep does not draw",
                      test.id, seed, training.id, test.master_seed, training.master_seed));
    }
  }
  if (test.sample_count == 0) {
    throw InputError("", member_path(test.json_path, "random"),
                     fmt::format("the test sweep '{}' has no random part; allowed: a random "
                                 "sweep of held-out cases",
                                 test.id));
  }

  const std::string controllers_path = member_path(path, "controllers");
  const Json& controllers = require_member(section, path, "controllers");
  require_object(controllers, controllers_path);
  if (controllers.empty()) {
    throw InputError("", controllers_path,
                     "no controller to tune; allowed: an object {controller type: [free "
                     "parameters]}");
  }
  for (const auto& [type, free] : controllers.items()) {
    const std::string type_path = member_path(controllers_path, type);
    const auto controller = ControllerRegistry::instance().create(type);
    if (controller == nullptr) {
      throw InputError("", type_path,
                       fmt::format("unknown controller '{}'; allowed: {}", type,
                                   fmt::join(ControllerRegistry::instance().names(), ", ")));
    }
    if (!free.is_array() || free.empty()) {
      throw InputError("", type_path,
                       fmt::format("expected a non-empty array of free parameters {{name, low, "
                                   "high, scale}}, got {}",
                                   json_type_name(free)));
    }
    ControllerTuning tuning;
    tuning.type = type;
    const auto runs = std::find_if(suite.runs.begin(), suite.runs.end(), [&](const RunSpec& r) {
      return r.controller.type == tuning.type && r.sweep.is_object() &&
             r.sweep.value("id", std::string()) == training.id;
    });
    const Eigen::Index dof = runs == suite.runs.end() ? 0 : runs->plant.dof;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < free.size(); ++i) {
      FreeParameter parameter =
          read_free_parameter(free[i], element_path(type_path, i), controller->schema(), dof);
      if (!seen.insert(parameter.name).second) {
        throw InputError(
            "", member_path(element_path(type_path, i), "name"),
            fmt::format("'{}' is free twice; allowed: each parameter once", parameter.name));
      }
      tuning.free.push_back(std::move(parameter));
    }
    definition.controllers.push_back(std::move(tuning));
  }
  // Every controller meets the same cases: as many training runs and test runs each.
  for (const SweepDefinition* sweep : {&training, &test}) {
    const auto runs = runs_per_controller(definition, suite, sweep->id);
    for (std::size_t c = 0; c < runs.size(); ++c) {
      if (runs[c].empty()) {
        throw InputError("", member_path(controllers_path, definition.controllers[c].type),
                         fmt::format("the sweep '{}' has no run of controller '{}'; allowed: a "
                                     "controller of its grid",
                                     sweep->id, definition.controllers[c].type));
      }
      if (runs[c].size() != runs[0].size()) {
        throw InputError("", member_path(sweep->json_path, "grid"),
                         fmt::format("the sweep '{}' gives controller '{}' {} runs and '{}' {}; "
                                     "allowed: the same cases for every controller",
                                     sweep->id, definition.controllers[c].type, runs[c].size(),
                                     definition.controllers[0].type, runs[0].size()));
      }
    }
  }

  definition.objective = read_case_metrics(require_member(section, path, "objective"),
                                           member_path(path, "objective"), false);
  definition.budget = read_case_metrics(member_or(section, "budget", Json::array()),
                                        member_path(path, "budget"), true);
  // Every run of both sweeps, before anything runs: a test sweep on an arm of another joint
  // count would otherwise fail after the whole training.
  for (const SweepDefinition* sweep : {&training, &test}) {
    for (const auto& runs : runs_per_controller(definition, suite, sweep->id)) {
      for (const RunSpec* run : runs) {
        const auto dof = static_cast<std::size_t>(run->plant.dof);
        for (const CaseMetric& budget : definition.budget) {
          if (!budget.at_most_per_joint.empty() && budget.at_most_per_joint.size() != dof) {
            throw InputError(
                "", member_path(budget.json_path, "at_most_per_joint"),
                fmt::format("{} limits for an arm of {} joints (run '{}' of sweep '{}'); "
                            "allowed: one per joint",
                            budget.at_most_per_joint.size(), dof, run->id, sweep->id));
          }
        }
      }
    }
  }
  if (section.contains("unsettled_penalty")) {
    definition.unsettled_penalty =
        read_number(section.at("unsettled_penalty"), member_path(path, "unsettled_penalty"),
                    Range::at_least(0.0), "unsettled_penalty");
  }
  definition.optimizer = read_optimizer(member_or(section, "optimizer", empty_json_object()),
                                        member_path(path, "optimizer"));
  if (section.contains("early_stopping")) {
    definition.early_stopping =
        read_boolean(section.at("early_stopping"), member_path(path, "early_stopping"));
  }
  if (section.contains("certify") || section.contains("robust")) {
    definition.certify = read_certify(section, suite, definition, path);
  }
  return definition;
}

namespace {

/// The points of a section with a budget front, or the section alone. A point after the first
/// that starts warm evaluates the front's smaller budget of candidates.
std::vector<TuningDefinition> front_points(const TuningDefinition& section, const Json& json) {
  std::optional<std::size_t> varied;
  for (std::size_t b = 0; b < section.budget.size(); ++b) {
    if (section.budget[b].front_at_most.empty()) continue;
    if (varied) {
      throw InputError("", member_path(section.budget[b].json_path, "at_most"),
                       fmt::format("a second budget front (the first is {}); allowed: one budget "
                                   "with several bounds per section",
                                   section.budget[*varied].json_path));
    }
    varied = b;
  }
  const std::string front_path = member_path(section.json_path, "front");
  if (!varied) {
    if (json.contains("front")) {
      throw InputError("", front_path,
                       "a front's settings without a front; allowed: a budget whose at_most is "
                       "an array of increasing bounds");
    }
    return {section};
  }
  const auto& declared = tuning_settings::front();
  const tuning_settings::FrontSettings settings =
      declared.values(declared.schema().resolve(member_or(json, "front", Json()), front_path, 0));
  const bool warm_start = settings.warm_start;
  // A warm point starts at a feasible optimum: a shorter global stage by default.
  const long long warm_global =
      settings.global_evaluations.value_or(section.optimizer.global_evaluations / 4);
  const long long warm_local =
      settings.local_evaluations.value_or(section.optimizer.local_evaluations);
  if (warm_start && warm_global + warm_local == 0) {
    throw InputError("", member_path(front_path, "global_evaluations"),
                     "a warm point may evaluate no candidate; allowed: global_evaluations + "
                     "local_evaluations >= 1");
  }
  const std::vector<double>& bounds = section.budget[*varied].front_at_most;
  std::vector<TuningDefinition> points;
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    TuningDefinition point = section;
    point.budget[*varied].at_most = bounds[k];
    point.budget[*varied].front_at_most.clear();
    point.id = name_safe(fmt::format("{}-{}", section.id, bounds[k]));
    require_name(point.id, member_path(section.json_path, "id"), "front point id");
    point.front = FrontPoint{section.id, *varied, bounds[k], k, bounds.size(), warm_start, ""};
    if (warm_start && k > 0) {
      point.front->warm_from = points.back().id;
      point.optimizer.global_evaluations = warm_global;
      point.optimizer.local_evaluations = warm_local;
    }
    points.push_back(std::move(point));
  }
  return points;
}

/// What a variant is read as: the earlier section it names, with each key the variant gives in
/// place of that section's (whole values, not merged). A variant keeps the other's cases, so it
/// gives no "training" or "test"; the other is a plain section, not a variant nor a front.
struct VariantSection {
  Json section;
  std::string variant_of;
};

VariantSection variant_section(const Json& tuning, std::size_t index, const std::string& path,
                               const std::vector<TuningDefinition>& earlier) {
  const Json& variant = tuning[index];
  const std::string variant_path = member_path(path, "variant_of");
  const std::string name = read_string(variant.at("variant_of"), variant_path);
  require_name(name, variant_path, "section id");
  for (const char* key : {"training", "test"}) {
    if (variant.contains(key)) {
      throw InputError("", member_path(path, key),
                       fmt::format("a variant tunes the cases of the section it varies ('{}'); "
                                   "allowed: the keys it changes, not \"training\" or \"test\"",
                                   name));
    }
  }
  std::vector<std::string> allowed;
  for (const TuningDefinition& section : earlier) {
    if (section.variant_of.empty() && !section.front) allowed.push_back(section.id);
  }
  const auto original = std::find(allowed.begin(), allowed.end(), name);
  if (original == allowed.end()) {
    throw InputError(
        "", variant_path,
        fmt::format("no earlier section '{}' to be a variant of; allowed: an earlier "
                    "section of the array, not a variant nor a budget front: {}",
                    name,
                    allowed.empty() ? "none here" : fmt::format("{}", fmt::join(allowed, ", "))));
  }
  Json merged;
  for (std::size_t j = 0; j < index; ++j) {
    if (tuning[j].value("id", std::string()) == name) merged = tuning[j];
  }
  for (const auto& [key, value] : variant.items()) merged[key] = value;
  return {std::move(merged), name};
}

}  // namespace

std::vector<TuningDefinition> read_tuning_sections(const Json& tuning, const Suite& suite) {
  if (tuning.is_object()) {
    if (tuning.contains("variant_of")) {
      throw InputError("", "tuning.variant_of",
                       "a lone section has no other to be a variant of; allowed: an array of "
                       "sections, one of them the section this one varies");
    }
    return front_points(read_tuning_definition(tuning, suite, "tuning"), tuning);
  }
  if (!tuning.is_array() || tuning.empty()) {
    throw InputError("", "tuning",
                     fmt::format("expected a tuning section or a non-empty array of them, got {}",
                                 json_type_name(tuning)));
  }
  std::vector<TuningDefinition> sections;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < tuning.size(); ++i) {
    const std::string path = element_path("tuning", i);
    if (tuning[i].is_object() && !tuning[i].contains("id")) {
      throw InputError("", path,
                       "a section of an array has no \"id\"; allowed: an id naming it in "
                       "tuned.json, distinct from the others'");
    }
    const bool variant = tuning[i].is_object() && tuning[i].contains("variant_of");
    const VariantSection read = variant ? variant_section(tuning, i, path, sections)
                                        : VariantSection{tuning[i], std::string()};
    std::vector<TuningDefinition> points =
        front_points(read_tuning_definition(read.section, suite, path), read.section);
    for (TuningDefinition& point : points) point.variant_of = read.variant_of;
    if (variant && points.front().front) {
      throw InputError("", member_path(path, "variant_of"),
                       "a budget front cannot be a variant (its points are alternatives "
                       "already); allowed: one bound per budget in a variant");
    }
    for (auto& point : points) {
      if (!ids.insert(point.id).second) {
        throw InputError("", member_path(path, "id"),
                         fmt::format("the id '{}' names an earlier section (or front point) too; "
                                     "allowed: an id of its own",
                                     point.id));
      }
      sections.push_back(std::move(point));
    }
  }
  return sections;
}

}  // namespace ctrlbench
