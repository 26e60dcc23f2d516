#include "falsification/falsify_definition.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/identifier.hpp"
#include "core/params/range.hpp"
#include "core/params/value_reader.hpp"
#include "falsification/falsify_settings.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

const SweepDefinition& falsify_named_sweep(const Suite& suite, const Json& section,
                                           const std::string& path) {
  const std::string key_path = member_path(path, "sweep");
  const std::string id = read_string(require_member(section, path, "sweep"), key_path);
  std::vector<std::string> ids;
  for (const auto& sweep : suite.sweeps) {
    if (sweep.id == id) return sweep;
    ids.push_back(sweep.id);
  }
  throw InputError("", key_path,
                   fmt::format("no sweep '{}' in the suite; allowed: {}", id,
                               ids.empty() ? std::string("a sweep the suite declares (it has none)")
                                           : fmt::format("{}", fmt::join(ids, ", "))));
}

/// The controller types of the sweep's runs, in the order they first appear.
std::vector<std::string> falsify_sweep_controllers(const Suite& suite, const std::string& sweep) {
  std::vector<std::string> types;
  for (const auto& run : suite.runs) {
    if (!run.sweep.is_object() || run.sweep.value("id", std::string()) != sweep) continue;
    if (std::find(types.begin(), types.end(), run.controller.type) == types.end()) {
      types.push_back(run.controller.type);
    }
  }
  return types;
}

/// "at_most_per_joint": the column reads max_i value_i / limit_i, and the bound is 1.
void read_per_joint_requirement(const Json& limits, const std::string& path,
                                Requirement& requirement) {
  requirement.per_joint = read_joint_limits(requirement.column, limits,
                                            member_path(requirement.json_path, "metric"), path);
  requirement.bound = 1.0;
  requirement.column = per_joint_fraction_column(requirement.column, requirement.per_joint);
}

Requirement read_requirement(const Json& object, const std::string& path) {
  require_object(object, path);
  reject_unknown_keys(object, path, falsify_settings::kRequirementKeys);
  Requirement requirement;
  requirement.json_path = path;
  const std::string name =
      read_string(require_member(object, path, "metric"), member_path(path, "metric"));
  requirement.column = metric_column(name, member_path(path, "metric"));
  std::vector<std::string> given;
  for (const char* key : {"at_most", "at_least", "at_most_per_joint"}) {
    if (object.contains(key)) given.emplace_back(key);
  }
  if (given.size() != 1) {
    throw InputError("", given.empty() ? path : member_path(path, given[1]),
                     "a requirement gives one bound; allowed: at_most (a number, or "
                     "\"declared_bound\"), at_least or at_most_per_joint");
  }
  const std::string key = given.front();
  const std::string key_path = member_path(path, key);
  const Json& value = object.at(key);
  if (key == "at_most_per_joint") {
    read_per_joint_requirement(value, key_path, requirement);
  } else if (key == "at_most" && value.is_string()) {
    if (value.get<std::string>() != falsify_settings::kDeclaredBound) {
      throw InputError("", key_path,
                       fmt::format("'{}' is not a bound; allowed: a number > 0, or \"{}\"",
                                   value.get<std::string>(), falsify_settings::kDeclaredBound));
    }
    if (!requirement.column.is_settling_time) {
      throw InputError("", key_path,
                       fmt::format("\"{}\" is a settling bound in seconds, and '{}' is not a "
                                   "settling time; allowed: a number, or a settling_time@BAND "
                                   "metric",
                                   falsify_settings::kDeclaredBound, name));
    }
    requirement.declared_bound = true;
  } else {
    requirement.sense = key == "at_least" ? RequirementSense::kAtLeast : RequirementSense::kAtMost;
    requirement.bound = read_number(value, key_path, Range::greater_than(0.0), key);
  }
  return requirement;
}

std::vector<Requirement> read_requirements(const Json& value, const std::string& path) {
  if (value.is_object()) return {read_requirement(value, path)};
  if (!value.is_array() || value.empty()) {
    throw InputError("", path,
                     fmt::format("expected a requirement {{metric, at_most}} or a non-empty "
                                 "array of them, got {}",
                                 json_type_name(value)));
  }
  std::vector<Requirement> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(read_requirement(value[i], element_path(path, i)));
    if (!seen.insert(out.back().text()).second) {
      throw InputError(
          "", element_path(path, i),
          fmt::format("'{}' is required twice; allowed: each requirement once", out.back().text()));
    }
  }
  return out;
}

/// A box axis: a random axis of distribution uniform (the default) or log-uniform.
RandomAxis read_box_axis(const Json& object, const std::string& path, const std::string& what) {
  require_object(object, path);
  Json with_distribution = object;
  if (!with_distribution.contains("distribution")) with_distribution["distribution"] = "uniform";
  RandomAxis axis = read_random_axis(with_distribution, path);
  if (axis.distribution != Distribution::kUniform &&
      axis.distribution != Distribution::kLogUniform) {
    throw InputError(
        "", member_path(path, "distribution"),
        fmt::format("{} '{}' has no box to search: a {} distribution is unbounded; "
                    "allowed: uniform or log-uniform, with low and high",
                    what, axis.path.text(), name_of(kDistributionNames, axis.distribution)));
  }
  return axis;
}

std::vector<RandomAxis> read_box_axes(const Json& value, const std::string& path) {
  if (!value.is_array() || value.empty()) {
    throw InputError("", path,
                     fmt::format("expected a non-empty array of axes {{path, low, high, apply}}, "
                                 "got {}; allowed: at least one axis to search over",
                                 json_type_name(value)));
  }
  std::vector<RandomAxis> axes;
  std::set<std::string> paths;
  for (std::size_t i = 0; i < value.size(); ++i) {
    axes.push_back(read_box_axis(value[i], element_path(path, i), "axis"));
    if (!paths.insert(axes.back().path.text()).second) {
      throw InputError("", member_path(element_path(path, i), "path"),
                       fmt::format("the path '{}' has an axis already; allowed: one axis per "
                                   "path",
                                   axes.back().path.text()));
    }
  }
  return axes;
}

FalsifyDefinition read_falsify_definition(const Json& section, const Suite& suite,
                                          const std::string& path) {
  require_object(section, path);
  reject_unknown_keys(section, path, falsify_settings::kSectionKeys);
  FalsifyDefinition definition;
  definition.json_path = path;
  definition.id = section.contains("id") ? read_string(section.at("id"), member_path(path, "id"))
                                         : std::string("falsify");
  require_name(definition.id, member_path(path, "id"), "section id");
  if (section.contains("description")) {
    definition.description =
        read_string(section.at("description"), member_path(path, "description"));
  }
  const SweepDefinition& sweep = falsify_named_sweep(suite, section, path);
  definition.sweep = sweep.id;
  const std::vector<std::string> available = falsify_sweep_controllers(suite, sweep.id);
  if (section.contains("controllers")) {
    const std::string list_path = member_path(path, "controllers");
    const Json& list = section.at("controllers");
    if (!list.is_array() || list.empty()) {
      throw InputError("", list_path,
                       fmt::format("expected a non-empty array of controller types, got {}",
                                   json_type_name(list)));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string type = read_string(list[i], element_path(list_path, i));
      if (std::find(available.begin(), available.end(), type) == available.end()) {
        throw InputError("", element_path(list_path, i),
                         fmt::format("no run of sweep '{}' has controller '{}'; allowed: {}",
                                     sweep.id, type, fmt::join(available, ", ")));
      }
      if (std::find(definition.controllers.begin(), definition.controllers.end(), type) !=
          definition.controllers.end()) {
        throw InputError("", element_path(list_path, i),
                         fmt::format("'{}' is listed twice; allowed: each controller once", type));
      }
      definition.controllers.push_back(type);
    }
  } else {
    definition.controllers = available;
  }
  definition.requirements = read_requirements(require_member(section, path, "requirements"),
                                              member_path(path, "requirements"));
  if (section.contains("axes")) {
    definition.axes = read_box_axes(section.at("axes"), member_path(path, "axes"));
  } else {
    // The support of the sweep's own distribution: its random axes, each a box.
    definition.axes =
        sweep_support_axes(sweep, fmt::format("falsify section '{}'", definition.id), path,
                           "the section's own \"axes\": [{path, low, high}, ...]");
    definition.axes_from_sweep = true;
  }
  definition.search = read_search_settings(member_or(section, "search", empty_json_object()),
                                           member_path(path, "search"));
  if (section.contains("early_stopping")) {
    definition.early_stopping =
        read_boolean(section.at("early_stopping"), member_path(path, "early_stopping"));
  }
  return definition;
}

}  // namespace

std::vector<RandomAxis> sweep_support_axes(const SweepDefinition& sweep, const std::string& owner,
                                           const std::string& path, const std::string& instead) {
  if (sweep.random.empty()) {
    throw InputError("", path,
                     fmt::format("sweep '{}' has no random axes whose box {} could search; "
                                 "allowed: {}",
                                 sweep.id, owner, instead));
  }
  for (const RandomAxis& axis : sweep.random) {
    if (axis.distribution != Distribution::kUniform &&
        axis.distribution != Distribution::kLogUniform) {
      throw InputError("", axis.json_path,
                       fmt::format("sweep '{}' draws '{}' from a {} distribution, which has no "
                                   "box for {} to search; allowed: uniform or log-uniform axes, "
                                   "or {}",
                                   sweep.id, axis.path.text(),
                                   name_of(kDistributionNames, axis.distribution), owner, instead));
    }
  }
  return sweep.random;
}

SearchSettings read_search_settings(const Json& search, const std::string& search_path) {
  const auto& declared = falsify_settings::search();
  SearchSettings settings = declared.values(declared.schema().resolve(search, search_path, 0));
  if (settings.global_evaluations + settings.local_evaluations == 0) {
    throw InputError("", member_path(search_path, "global_evaluations"),
                     "the search may make no run; allowed: global_evaluations + "
                     "local_evaluations >= 1");
  }
  if (settings.global == FalsifyGlobal::kNone && settings.global_evaluations > 0) {
    throw InputError("", member_path(search_path, "global_evaluations"),
                     "global_evaluations with \"global\": \"none\"; allowed: 0, or a global "
                     "method");
  }
  if (settings.local == FalsifyLocal::kNone && settings.local_evaluations > 0) {
    throw InputError("", member_path(search_path, "local_evaluations"),
                     "local_evaluations with \"local\": \"none\"; allowed: 0, or a local method");
  }
  return settings;
}

std::string Requirement::text() const {
  if (declared_bound) return column.name + " <= declared_bound";
  if (!per_joint.empty()) {
    return fmt::format("{} <= [{}] per joint", column.name, fmt::join(per_joint, ", "));
  }
  return fmt::format("{} {} {}", column.name,
                     sense == RequirementSense::kAtMost ? "<=" : ">=", bound);
}

std::vector<FalsifyDefinition> read_falsify_sections(const Json& falsify, const Suite& suite) {
  if (falsify.is_object()) return {read_falsify_definition(falsify, suite, "falsify")};
  if (!falsify.is_array() || falsify.empty()) {
    throw InputError("", "falsify",
                     fmt::format("expected a falsify section or a non-empty array of them, got {}",
                                 json_type_name(falsify)));
  }
  std::vector<FalsifyDefinition> sections;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < falsify.size(); ++i) {
    const std::string path = element_path("falsify", i);
    if (falsify[i].is_object() && !falsify[i].contains("id")) {
      throw InputError("", path,
                       "a section of an array has no \"id\"; allowed: an id naming it in "
                       "falsified.json, distinct from the others'");
    }
    sections.push_back(read_falsify_definition(falsify[i], suite, path));
    if (!ids.insert(sections.back().id).second) {
      throw InputError("", member_path(path, "id"),
                       fmt::format("the id '{}' names an earlier section too; allowed: an id of "
                                   "its own",
                                   sections.back().id));
    }
  }
  return sections;
}

}  // namespace ctrlbench
