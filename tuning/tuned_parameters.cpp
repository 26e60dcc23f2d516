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

/// "sections[s].controllers[c]", the controller's place in the file, for messages.
std::string controller_path(std::size_t s, std::size_t c) {
  return element_path(member_path(element_path("sections", s), "controllers"), c);
}

/// Every tuned value of section `s`'s controller `c` named as a free parameter and within the
/// range its section searched: the tuner never leaves it, so a value outside was edited in. The
/// rounding of a printed double is allowed.
void require_within_search(const TunedSection& section, std::size_t s, std::size_t c) {
  const TunedController& controller = section.controllers[c];
  const std::string free_path = member_path(controller_path(s, c), "free");
  const auto ranges = section.search.find(controller.type);
  for (const auto& [name, value] : controller.free) {
    const std::string value_path = member_path(free_path, name);
    parse_free_parameter_name(name, value_path);
    const TunedSearchRange* range = nullptr;
    if (ranges != section.search.end()) {
      for (const auto& candidate : ranges->second) {
        if (candidate.name == name) range = &candidate;
      }
    }
    if (range == nullptr) {
      throw InputError(
          "", value_path,
          fmt::format("'{}' is not a free parameter of the section's search; "
                      "allowed: the parameters {} lists for '{}'",
                      name, member_path(element_path("sections", s), "search"), controller.type));
    }
    const double slack = 1e-12 * std::max(std::abs(range->low), std::abs(range->high));
    if (!(value >= range->low - slack && value <= range->high + slack)) {
      throw InputError(
          "", value_path,
          fmt::format("{} is outside the range the section searched; allowed: {} "
                      "to {} (the file was changed after ctrlbench tune wrote it)",
                      format_number(value), format_number(range->low), format_number(range->high)));
    }
  }
}

/// A section's training and test sweeps: the runs its gains apply to.
std::vector<std::string> sweeps_of(const TunedSection& section) {
  return {section.training.sweep, section.test.sweep};
}

/// Whether `run` came from one of `sweeps`.
bool from_sweeps(const RunSpec& run, const std::vector<std::string>& sweeps) {
  if (!run.sweep.is_object()) return false;
  const std::string id = run.sweep.value("id", std::string());
  return std::find(sweeps.begin(), sweeps.end(), id) != sweeps.end();
}

/// Sets one controller's tuned values in `run` and checks them against its schema; `path` is
/// the controller's place in the file.
void apply_to_run(RunSpec& run, const TunedController& controller, const std::string& path,
                  const Controller& instance, const std::string& file) {
  const std::string free_path = member_path(path, "free");
  Json params = run.controller.params;
  for (const auto& [name, value] : controller.free) {
    const FreeParameterName parsed = parse_free_parameter_name(name, member_path(free_path, name));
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
    TunedParameters tuned;
    tuned.tuned = tuned_file_of(document);
    const auto& sections = tuned.tuned.sections;
    for (std::size_t s = 0; s < sections.size(); ++s) {
      for (std::size_t c = 0; c < sections[s].controllers.size(); ++c) {
        require_within_search(sections[s], s, c);
      }
    }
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

/// The sections `choice` selects; several that apply to the same runs need a choice. Without
/// one, a variant ("variant_of") gives way to the section it varies, when the file holds it.
std::vector<const TunedSection*> chosen_sections(const TunedParameters& tuned,
                                                 const TunedChoice& choice) {
  const std::vector<TunedSection>& sections = tuned.tuned.sections;
  std::vector<std::string> ids;
  for (const TunedSection& section : sections) ids.push_back(section.id);
  std::vector<const TunedSection*> chosen;
  if (!choice.section.empty()) {
    for (const TunedSection& section : sections) {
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
  for (const TunedSection& section : sections) {
    if (std::find(ids.begin(), ids.end(), section.variant_of) == ids.end()) {
      chosen.push_back(&section);
    }
  }
  // Sections whose sweeps overlap tune the same runs (a front's points do): one must be chosen.
  for (std::size_t a = 0; a < chosen.size(); ++a) {
    for (std::size_t b = a + 1; b < chosen.size(); ++b) {
      const TunedSection& first = *chosen[a];
      const auto first_sweeps = sweeps_of(first);
      const auto second_sweeps = sweeps_of(*chosen[b]);
      const bool overlap =
          std::any_of(first_sweeps.begin(), first_sweeps.end(), [&](const auto& id) {
            return std::find(second_sweeps.begin(), second_sweeps.end(), id) != second_sweeps.end();
          });
      if (overlap) {
        std::vector<std::string> same;
        for (const TunedSection* section : chosen) {
          if (sweeps_of(*section) == first_sweeps) same.push_back(section->id);
        }
        throw InputError(
            tuned.file, "sections",
            fmt::format("the sections {} tune the same runs{}: which gains to apply is not "
                        "said; allowed: --section ID, one of {}",
                        fmt::join(same, ", "),
                        !first.front ? ""
                                     : fmt::format(" (the points of the budget front '{}')",
                                                   first.front->id),
                        fmt::join(ids, ", ")),
            tuned.sections_line);
      }
    }
  }
  return chosen;
}

}  // namespace

void apply_tuned_parameters(Suite& suite, const TunedParameters& tuned, const TunedChoice& choice) {
  if (!choice.from_other_suite && tuned.tuned.suite_run_hash != suite.run_hash) {
    throw InputError(
        tuned.file, "suite.run_hash",
        fmt::format("a tuning of other runs (suite '{}'; its runs' hash is not this suite's: "
                    "another suite, or this one changed since it was tuned); allowed: the "
                    "tuned.json of this suite's runs (tune again after a change), or "
                    "--params-from-other-suite to apply it anyway",
                    printable_excerpt(tuned.tuned.suite_name)),
        tuned.suite_run_hash_line);
  }
  const std::vector<const TunedSection*> sections = chosen_sections(tuned, choice);
  bool applied = false;
  for (const TunedSection* chosen : sections) {
    const TunedSection& section = *chosen;
    const auto section_index = static_cast<std::size_t>(chosen - tuned.tuned.sections.data());
    const std::vector<std::string> section_sweeps = sweeps_of(section);
    const bool has_sweeps =
        std::any_of(suite.runs.begin(), suite.runs.end(),
                    [&](const RunSpec& run) { return from_sweeps(run, section_sweeps); });
    if (!has_sweeps && sections.size() > 1) continue;
    for (std::size_t c = 0; c < section.controllers.size(); ++c) {
      const TunedController& controller = section.controllers[c];
      const std::string path = controller_path(section_index, c);
      const auto instance = ControllerRegistry::instance().create(controller.type);
      if (instance == nullptr) {
        throw InputError(tuned.file, member_path(path, "type"),
                         fmt::format("unknown controller '{}'; allowed: {}", controller.type,
                                     fmt::join(ControllerRegistry::instance().names(), ", ")));
      }
      for (RunSpec& run : suite.runs) {
        if (run.controller.type != controller.type) continue;
        if (has_sweeps && !from_sweeps(run, section_sweeps)) continue;
        apply_to_run(run, controller, path, *instance, tuned.file);
        applied = true;
      }
    }
  }
  if (!applied && sections.size() > 1) {
    std::vector<std::string> sweeps;
    for (const TunedSection* section_pointer : sections) {
      const auto section_sweeps = sweeps_of(*section_pointer);
      sweeps.insert(sweeps.end(), section_sweeps.begin(), section_sweeps.end());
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
      controllers[controller.type] = {
          {"feasible", controller.feasible},
          {"at_bound", controller.at_bound},
          {"converged", controller.converged ? Json(*controller.converged) : Json()}};
    }
    std::vector<std::string> objective_metrics;
    for (const auto& term : section.objective) objective_metrics.push_back(term.metric);
    provenance_sections.push_back({{"id", section.id},
                                   {"sweeps", sweeps_of(section)},
                                   {"objective", objective_metrics},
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
