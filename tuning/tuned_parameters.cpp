#include "tuning/tuned_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/range.hpp"
#include "core/params/value_reader.hpp"
#include "core/support/printable_text.hpp"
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

/// A section's "search": per controller type, each free parameter's [low, high].
using SearchRanges = std::map<std::string, std::map<std::string, std::pair<double, double>>>;

SearchRanges parse_search(const Json& section, const std::string& path) {
  const std::string search_path = member_path(path, "search");
  const Json& search = require_member(section, path, "search");
  require_object(search, search_path);
  SearchRanges ranges;
  for (const auto& [type, parameters] : search.items()) {
    const std::string type_path = member_path(search_path, type);
    if (!parameters.is_array()) {
      throw InputError("", type_path,
                       "expected an array of free parameters, got " + json_type_name(parameters));
    }
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const std::string entry_path = element_path(type_path, i);
      const Json& entry = parameters[i];
      require_object(entry, entry_path);
      const std::string name =
          read_string(require_member(entry, entry_path, "name"), member_path(entry_path, "name"));
      const double low = read_number(require_member(entry, entry_path, "low"),
                                     member_path(entry_path, "low"), Range::any(), "low");
      const double high = read_number(require_member(entry, entry_path, "high"),
                                      member_path(entry_path, "high"), Range::any(), "high");
      ranges[type][name] = {low, high};
    }
  }
  return ranges;
}

/// Every tuned value of `controller` within the range its section searched: the tuner never
/// leaves it, so a value outside was edited in. The rounding of a printed double is allowed.
void require_within_search(const TunedController& controller, const SearchRanges& ranges,
                           const std::string& section_path) {
  const auto type = ranges.find(controller.type);
  for (const auto& value : controller.free) {
    const std::string value_path =
        member_path(member_path(controller.json_path, "free"), value.name);
    if (type == ranges.end() || type->second.count(value.name) == 0) {
      throw InputError(
          "", value_path,
          fmt::format("'{}' is not a free parameter of the section's search; "
                      "allowed: the parameters {} lists for '{}'",
                      value.name, member_path(section_path, "search"), controller.type));
    }
    const auto [low, high] = type->second.at(value.name);
    const double slack = 1e-12 * std::max(std::abs(low), std::abs(high));
    if (!(value.value >= low - slack && value.value <= high + slack)) {
      throw InputError(
          "", value_path,
          fmt::format("{} is outside the range the section searched; allowed: {} "
                      "to {} (the file was changed after ctrlbench tune wrote it)",
                      format_number(value.value), format_number(low), format_number(high)));
    }
  }
}

TunedParameters parse_tuned(const Json& document) {
  TunedParameters tuned;
  const Json& suite = require_member(document, "", "suite");
  require_object(suite, "suite");
  tuned.suite_name =
      read_string(require_member(suite, "suite", "name"), member_path("suite", "name"));
  tuned.suite_run_hash =
      read_string(require_member(suite, "suite", "run_hash"), member_path("suite", "run_hash"));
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
    // The shape of tuning/tuned_shape.hpp was checked: the terms are {metric, ...} objects.
    for (const auto& term : sections[s].at("objective")) {
      section.objective_metrics.push_back(term.at("metric").get<std::string>());
    }
    if (sections[s].contains("front") && !sections[s].at("front").is_null()) {
      const std::string front_path = member_path(path, "front");
      require_object(sections[s].at("front"), front_path);
      section.front = read_string(require_member(sections[s].at("front"), front_path, "id"),
                                  member_path(front_path, "id"));
    }
    const SearchRanges ranges = parse_search(sections[s], path);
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
      require_within_search(section.controllers.back(), ranges, path);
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
    const JsonLineMap lines(text);
    tuned.suite_run_hash_line = lines.line_of("suite.run_hash");
    tuned.sections_line = lines.line_of("sections");
    return tuned;
  } catch (const InputError& error) {
    throw error.in_file(file.string()).at_line(JsonLineMap(text).line_of(error.json_path()));
  }
}

namespace {

/// The sections `choice` selects; several that apply to the same runs need a choice.
std::vector<const TunedSection*> chosen_sections(const TunedParameters& tuned,
                                                 const TunedChoice& choice) {
  std::vector<const TunedSection*> chosen;
  std::vector<std::string> ids;
  for (const TunedSection& section : tuned.sections) ids.push_back(section.id);
  if (!choice.section.empty()) {
    for (const TunedSection& section : tuned.sections) {
      if (section.id == choice.section) chosen.push_back(&section);
    }
    if (chosen.empty()) {
      throw InputError(tuned.file, "sections",
                       fmt::format("no section '{}' (--section); allowed: {}",
                                   printable_excerpt(choice.section), fmt::join(ids, ", ")),
                       tuned.sections_line);
    }
    return chosen;
  }
  // Sections whose sweeps overlap tune the same runs (a front's points do): one must be chosen.
  for (std::size_t a = 0; a < tuned.sections.size(); ++a) {
    for (std::size_t b = a + 1; b < tuned.sections.size(); ++b) {
      const auto& first = tuned.sections[a];
      const auto& second = tuned.sections[b];
      const bool overlap =
          std::any_of(first.sweeps.begin(), first.sweeps.end(), [&](const auto& id) {
            return std::find(second.sweeps.begin(), second.sweeps.end(), id) != second.sweeps.end();
          });
      if (overlap) {
        std::vector<std::string> same;
        for (const TunedSection& section : tuned.sections) {
          if (section.sweeps == first.sweeps) same.push_back(section.id);
        }
        throw InputError(
            tuned.file, "sections",
            fmt::format("the sections {} tune the same runs{}: which gains to apply is not "
                        "said; allowed: --section ID, one of {}",
                        fmt::join(same, ", "),
                        first.front.empty()
                            ? ""
                            : fmt::format(" (the points of the budget front '{}')", first.front),
                        fmt::join(ids, ", ")),
            tuned.sections_line);
      }
    }
  }
  for (const TunedSection& section : tuned.sections) chosen.push_back(&section);
  return chosen;
}

}  // namespace

void apply_tuned_parameters(Suite& suite, const TunedParameters& tuned, const TunedChoice& choice) {
  if (!choice.from_other_suite && tuned.suite_run_hash != suite.run_hash) {
    throw InputError(
        tuned.file, "suite.run_hash",
        fmt::format("a tuning of other runs (suite '{}'; its runs' hash is not this suite's: "
                    "another suite, or this one changed since it was tuned); allowed: the "
                    "tuned.json of this suite's runs (tune again after a change), or "
                    "--params-from-other-suite to apply it anyway",
                    printable_excerpt(tuned.suite_name)),
        tuned.suite_run_hash_line);
  }
  const std::vector<const TunedSection*> sections = chosen_sections(tuned, choice);
  bool applied = false;
  for (const TunedSection* chosen : sections) {
    const TunedSection& section = *chosen;
    const bool has_sweeps =
        std::any_of(suite.runs.begin(), suite.runs.end(),
                    [&](const RunSpec& run) { return from_sweeps(run, section.sweeps); });
    if (!has_sweeps && sections.size() > 1) continue;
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
  if (!applied && sections.size() > 1) {
    std::vector<std::string> sweeps;
    for (const TunedSection* section_pointer : sections) {
      const TunedSection& section = *section_pointer;
      sweeps.insert(sweeps.end(), section.sweeps.begin(), section.sweeps.end());
    }
    throw InputError(tuned.file, "sections",
                     fmt::format("its {} sections apply to the sweeps {}, and the suite has "
                                 "none of them; allowed: the suite that was tuned",
                                 sections.size(), fmt::join(sweeps, ", ")));
  }
  suite.run_hash = suite_run_hash(suite.runs);
  // What the report names as the gains' source; the file by name, as plugins are.
  Json provenance_sections = Json::array();
  for (const TunedSection* section_pointer : sections) {
    const TunedSection& section = *section_pointer;
    Json controllers = Json::object();
    for (const TunedController& controller : section.controllers) {
      controllers[controller.type] = {{"feasible", controller.feasible},
                                      {"at_bound", controller.at_bound},
                                      {"converged", controller.converged}};
    }
    provenance_sections.push_back({{"id", section.id},
                                   {"sweeps", section.sweeps},
                                   {"objective", section.objective_metrics},
                                   {"controllers", controllers}});
  }
  suite.tuned_provenance = {{"file", std::filesystem::path(tuned.file).filename().string()},
                            {"sha256", tuned.sha256},
                            {"sections", provenance_sections}};
}

void apply_tuned_gains(Suite& suite, const TunedGainsSource& source) {
  if (!source.params_file.empty()) {
    apply_tuned_parameters(suite, read_tuned_parameters(source.params_file), source.choice);
  } else if (!suite.tuned_file.empty() && !source.default_gains) {
    apply_tuned_parameters(suite, read_tuned_parameters(suite.tuned_file), source.choice);
  } else if (!source.choice.section.empty() || source.choice.from_other_suite) {
    throw InputError("", "",
                     "--section and --params-from-other-suite choose what a tuned file "
                     "applies, and there is none; allowed: with --params FILE, or a suite "
                     "with \"tuned\"");
  }
}

}  // namespace ctrlbench
