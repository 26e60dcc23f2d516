#include "tuning/tuned_parameters.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/io/file_digest.hpp"
#include "core/io/json_line_map.hpp"
#include "core/io/json_path.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/range.hpp"
#include "core/io/text_file.hpp"
#include "tuning/tuned_document.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

TunedController parse_controller(const Json& value, const std::string& path) {
  require_object(value, path);
  TunedController controller;
  controller.json_path = path;
  controller.type = read_string(require_member(value, path, "type"), member_path(path, "type"));
  const std::string free_path = member_path(path, "free");
  const Json& free = require_member(value, path, "free");
  require_object(free, free_path);
  for (const auto& [name, number] : free.items()) {
    const std::string name_path = member_path(free_path, name);
    controller.free.push_back({name, parse_free_parameter_name(name, name_path),
                               read_number(number, name_path, Range::any(), "value")});
  }
  if (value.contains("feasible")) {
    controller.feasible = read_boolean(value.at("feasible"), member_path(path, "feasible"));
  }
  if (value.contains("at_bound")) {
    const std::string at_bound_path = member_path(path, "at_bound");
    const Json& at_bound = value.at("at_bound");
    if (!at_bound.is_array()) {
      throw InputError("", at_bound_path,
                       "expected an array of parameter names, got " + json_type_name(at_bound));
    }
    for (std::size_t i = 0; i < at_bound.size(); ++i) {
      controller.at_bound.push_back(read_string(at_bound[i], element_path(at_bound_path, i)));
    }
  }
  if (value.contains("converged") && !value.at("converged").is_null()) {
    controller.converged = read_boolean(value.at("converged"), member_path(path, "converged"));
  }
  return controller;
}

TunedParameters parse_tuned(const Json& document) {
  TunedParameters tuned;
  const Json& sections = require_member(document, "", "sections");
  if (!sections.is_array()) {
    throw InputError("", "sections",
                     "expected an array of tuning sections, got " + json_type_name(sections));
  }
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const std::string path = element_path("sections", s);
    require_object(sections[s], path);
    TunedSection section;
    section.json_path = path;
    section.id = read_string(require_member(sections[s], path, "id"), member_path(path, "id"));
    for (const char* key : {"training", "test"}) {
      const std::string sweep_path = member_path(path, key);
      const Json& sweep = require_member(sections[s], path, key);
      require_object(sweep, sweep_path);
      section.sweeps.push_back(read_string(require_member(sweep, sweep_path, "sweep"),
                                           member_path(sweep_path, "sweep")));
    }
    const std::string controllers_path = member_path(path, "controllers");
    const Json& controllers = require_member(sections[s], path, "controllers");
    if (!controllers.is_array()) {
      throw InputError(
          "", controllers_path,
          "expected an array of tuned controllers, got " + json_type_name(controllers));
    }
    for (std::size_t i = 0; i < controllers.size(); ++i) {
      section.controllers.push_back(
          parse_controller(controllers[i], element_path(controllers_path, i)));
    }
    tuned.sections.push_back(std::move(section));
  }
  return tuned;
}

/// Whether `run` came from one of `sweeps`.
bool from_sweeps(const RunSpec& run, const std::vector<std::string>& sweeps) {
  if (!run.sweep.is_object()) return false;
  const std::string id = run.sweep.value("id", std::string());
  return std::find(sweeps.begin(), sweeps.end(), id) != sweeps.end();
}

/// Sets one controller's tuned values in `run` and checks them against its schema.
void apply_to_run(RunSpec& run, const TunedController& controller, const Controller& instance,
                  const std::string& file) {
  const std::string free_path = member_path(controller.json_path, "free");
  Json params = run.controller.params;
  for (const auto& [name, parsed, value] : controller.free) {
    const std::string& parameter = parsed.parameter;
    if (!params.contains(parameter)) {
      throw InputError(file, member_path(free_path, name),
                       fmt::format("'{}' is not a parameter of '{}'", parameter, controller.type));
    }
    Json& target = params[parameter];
    if (parsed.entry && target.is_array()) {
      const std::size_t entry = *parsed.entry;
      if (entry >= target.size()) {
        throw InputError(
            file, member_path(free_path, name),
            fmt::format("'{}' has {} entries in run '{}'", parameter, target.size(), run.id));
      }
      target[entry] = value;
    } else if (target.is_array()) {
      for (auto& element : target) element = value;
    } else {
      target = value;
    }
  }
  // The tuned values are checked as a suite's own parameters are.
  try {
    run.controller.params = instance.schema().resolve(params, free_path, run.plant.dof);
  } catch (const InputError& error) {
    throw InputError(file, error.json_path(),
                     fmt::format("{} (in run '{}')", error.detail(), run.id));
  }
}

}  // namespace

TunedParameters read_tuned_parameters(const std::filesystem::path& file) {
  // Read once: the digest is of the bytes that were parsed.
  const std::string text = read_text_file(file, FileKind::kOther);
  const Json document = tuned_document_from_text(text, file);
  try {
    TunedParameters tuned = parse_tuned(document);
    tuned.file = file.string();
    tuned.sha256 = sha256_hex(text);
    return tuned;
  } catch (const InputError& error) {
    throw error.in_file(file.string()).at_line(JsonLineMap(text).line_of(error.json_path()));
  }
}

void apply_tuned_parameters(Suite& suite, const TunedParameters& tuned) {
  bool applied = false;
  for (const TunedSection& section : tuned.sections) {
    const bool has_sweeps =
        std::any_of(suite.runs.begin(), suite.runs.end(),
                    [&](const RunSpec& run) { return from_sweeps(run, section.sweeps); });
    if (!has_sweeps && tuned.sections.size() > 1) continue;
    for (const TunedController& controller : section.controllers) {
      const auto instance = ControllerRegistry::instance().create(controller.type);
      if (instance == nullptr) {
        throw InputError(tuned.file, member_path(controller.json_path, "type"),
                         fmt::format("unknown controller '{}'; allowed: {}", controller.type,
                                     fmt::join(ControllerRegistry::instance().names(), ", ")));
      }
      for (RunSpec& run : suite.runs) {
        if (run.controller.type != controller.type) continue;
        if (has_sweeps && !from_sweeps(run, section.sweeps)) continue;
        apply_to_run(run, controller, *instance, tuned.file);
        applied = true;
      }
    }
  }
  if (!applied && tuned.sections.size() > 1) {
    std::vector<std::string> sweeps;
    for (const auto& section : tuned.sections) {
      sweeps.insert(sweeps.end(), section.sweeps.begin(), section.sweeps.end());
    }
    throw InputError(tuned.file, "sections",
                     fmt::format("its {} sections apply to the sweeps {}, and the suite has "
                                 "none of them; allowed: the suite that was tuned",
                                 tuned.sections.size(), fmt::join(sweeps, ", ")));
  }
  suite.run_hash = suite_run_hash(suite.runs);
  // What the report names as the gains' source; the file by name, as plugins are.
  Json sections = Json::array();
  for (const TunedSection& section : tuned.sections) {
    Json controllers = Json::object();
    for (const TunedController& controller : section.controllers) {
      controllers[controller.type] = {{"feasible", controller.feasible},
                                      {"at_bound", controller.at_bound},
                                      {"converged", controller.converged}};
    }
    sections.push_back(
        {{"id", section.id}, {"sweeps", section.sweeps}, {"controllers", controllers}});
  }
  suite.tuned_provenance = {{"file", std::filesystem::path(tuned.file).filename().string()},
                            {"sha256", tuned.sha256},
                            {"sections", sections}};
}

}  // namespace ctrlbench
