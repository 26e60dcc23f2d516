// `ctrlbench new-plugin NAME [--dir DIR]`: writes the plugin project of app/plugin_template.hpp
// into DIR (./NAME by default), a new or empty folder.
#include <filesystem>
#include <memory>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/plugin_template.hpp"
#include "core/run/file_output.hpp"

namespace ctrlbench::cli {

int new_plugin_command(const std::string& name, const std::string& directory, std::ostream& out,
                       std::ostream& err) {
  if (const std::string problem = plugin_name_problem(name); !problem.empty()) {
    fmt::print(err, "error: new-plugin: '{}' cannot name a controller; allowed: {}\n", name,
               problem);
    return kInvalidInput;
  }
  const std::filesystem::path folder(directory.empty() ? name : directory);
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(folder, ec)) &&
      !std::filesystem::exists(folder, ec)) {
    fmt::print(err,
               "error: new-plugin: {} is a symbolic link to nothing; allowed: a new or empty "
               "folder (nothing was written)\n",
               folder.string());
    return kInvalidInput;
  }
  if (std::filesystem::exists(folder, ec) &&
      (!std::filesystem::is_directory(folder, ec) || !std::filesystem::is_empty(folder, ec))) {
    fmt::print(err,
               "error: new-plugin: {} exists and is not an empty folder; allowed: a new or "
               "empty folder (nothing was written)\n",
               folder.string());
    return kInvalidInput;
  }
  try {
    std::filesystem::create_directories(folder);
    for (const TemplateFile& file : plugin_template(name)) {
      write_file_atomically(folder / file.name, file.text);
    }
  } catch (const std::exception& error) {
    fmt::print(err, "error: new-plugin: cannot write {}: {}\n", folder.string(), error.what());
    return kRunFailed;
  }
  const std::vector<TemplateFile> files = plugin_template(name);
  const std::string library = std::filesystem::path(files.front().name).stem().string() + ".so";
  fmt::print(out,
             "wrote the plugin project of controller '{0}' to {1}/ (README.md, CMakeLists.txt, "
             "{2}, suite.json); next:\n"
             "  cd {1} && cmake -S . -B build -DCMAKE_PREFIX_PATH=<ctrlbench's prefix> && "
             "cmake --build build\n"
             "  ctrlbench check-plugin build/{3}\n"
             "  ctrlbench run suite.json --allow-suite-plugins --out results\n",
             name, folder.string(), files.front().name, library);
  return kSuccess;
}

void register_new_plugin_command(CommandLine& line) {
  struct NewPluginOptions {
    std::string name, directory;
  };
  auto options = std::make_shared<NewPluginOptions>();
  CLI::App& new_plugin = line.add(
      "new-plugin",
      "write a complete controller plugin project (controller source, CMakeLists.txt, a suite "
      "next to aptbc, README) to start from (docs/plugins.md)",
      [options, &line] {
        return new_plugin_command(options->name, options->directory, line.out, line.err);
      });
  new_plugin.add_option("name", options->name, "the controller's name, e.g. pid-aw")->required();
  new_plugin.add_option("--dir", options->directory,
                        "the project folder, new or empty (default: ./NAME)");
}

}  // namespace ctrlbench::cli
