// `ctrlbench new-plugin NAME`: the files of a complete plugin project, a starting point that
// builds against the installed ctrlbench, passes check-plugin and runs next to aptbc in its own
// suite. The controller is a computed-torque PID with back-calculation anti-windup, which uses
// every part of the interface: a parameter schema, buffers sized in configure, the declared
// actuator limit, a const compute with mutable scratch, and an internal state.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ctrlbench::cli {

struct TemplateFile {
  std::string name;  ///< relative to the project folder
  std::string text;
};

/// The project's files for a controller named `name` (a valid plugin controller name).
std::vector<TemplateFile> plugin_template(const std::string& name);

/// "" when `name` can name a plugin controller (lower-case letters, digits and '-', starting
/// with a letter, at most 64 characters), else why not.
std::string plugin_name_problem(const std::string& name);

}  // namespace ctrlbench::cli
