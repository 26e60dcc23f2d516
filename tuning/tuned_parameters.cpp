#include "tuning/tuned_parameters.hpp"

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/io/file_digest.hpp"
#include "core/io/json_line_map.hpp"
#include "core/io/json_path.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/range.hpp"
#include "core/io/text_file.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

TunedParameters parse_tuned(const Json& document) {
  require_object(document, "");
  const Json& version = require_member(document, "", "schema_version");
  if (version != 1) {
    throw InputError("", "schema_version",
                     fmt::format("tuned.json of schema version {}; allowed: 1 (this ctrlbench "
                                 "reads version 1)",
                                 version.dump()));
  }
  TunedParameters tuned;
  const Json& controllers = require_member(document, "", "controllers");
  if (!controllers.is_array()) {
    throw InputError("", "controllers",
                     "expected an array of tuned controllers, got " + json_type_name(controllers));
  }
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const std::string path = element_path("controllers", i);
    require_object(controllers[i], path);
    TunedController controller;
    controller.json_path = path;
    controller.type =
        read_string(require_member(controllers[i], path, "type"), member_path(path, "type"));
    const std::string free_path = member_path(path, "free");
    const Json& free = require_member(controllers[i], path, "free");
    require_object(free, free_path);
    for (const auto& [name, value] : free.items()) {
      controller.free.emplace_back(
          name, read_number(value, member_path(free_path, name), Range::any(), name));
    }
    tuned.controllers.push_back(std::move(controller));
  }
  return tuned;
}

}  // namespace

TunedParameters read_tuned_parameters(const std::filesystem::path& file) {
  const std::string text = read_text_file(file, FileKind::kOther);
  const Json document = parse_json_text(text, file.string());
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
  for (const TunedController& controller : tuned.controllers) {
    const auto instance = ControllerRegistry::instance().create(controller.type);
    if (instance == nullptr) {
      throw InputError(tuned.file, member_path(controller.json_path, "type"),
                       fmt::format("unknown controller '{}'; allowed: {}", controller.type,
                                   fmt::join(ControllerRegistry::instance().names(), ", ")));
    }
    const std::string free_path = member_path(controller.json_path, "free");
    for (RunSpec& run : suite.runs) {
      if (run.controller.type != controller.type) continue;
      Json params = run.controller.params;
      for (const auto& [name, value] : controller.free) {
        const auto open = name.find('[');
        const std::string parameter = name.substr(0, open);
        if (!params.contains(parameter)) {
          throw InputError(
              tuned.file, member_path(free_path, name),
              fmt::format("'{}' is not a parameter of '{}'", parameter, controller.type));
        }
        Json& target = params[parameter];
        if (open != std::string::npos && target.is_array()) {
          const std::size_t entry = std::stoul(name.substr(open + 1));
          if (entry >= target.size()) {
            throw InputError(
                tuned.file, member_path(free_path, name),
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
        run.controller.params = instance->schema().resolve(params, free_path, run.plant.dof);
      } catch (const InputError& error) {
        throw InputError(tuned.file, error.json_path(),
                         fmt::format("{} (in run '{}')", error.detail(), run.id));
      }
    }
  }
  suite.run_hash = suite_run_hash(suite.runs);
}

}  // namespace ctrlbench
