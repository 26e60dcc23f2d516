#include "app/app.hpp"

#include <exception>
#include <new>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <CLI/CLI.hpp>

#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/report/build_info.hpp"
#include "core/run/run_api.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench::cli {

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"ctrlbench: benchmark and compare robot-manipulator controllers", "ctrlbench"};
  app.set_version_flag("--version", build_info::version());
  app.require_subcommand(1);
  CommandLine line(app, out, err);
  register_run_command(line);
  register_tune_command(line);
  register_merge_command(line);
  register_falsify_command(line);
  register_catalogue_commands(line);
  register_check_plugin_command(line);
  register_new_plugin_command(line);
  register_timing_command(line);
  register_report_commands(line);

  // CLI11 parses argv-style input in reverse order.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kSuccess : kInvalidInput;
  }
  // The math kernels are chosen once for the process: a CTRLBENCH_MATH that names none is
  // refused before anything runs, like any other bad input.
  if (const std::string problem = math_kernels::environment_problem(); !problem.empty()) {
    fmt::print(err, "error: {}\n", problem);
    return kInvalidInput;
  }
  // Every command refuses bad input itself; what reaches here is a failure no command names:
  // a write or a lock that failed, or memory that ran out. It ends the command with a message
  // and exit 1, never an abort.
  try {
    if (const int status = load_plugins_command(line.plugins(), err); status != kSuccess) {
      return status;
    }
    if (const auto* action = line.parsed_action()) return (*action)();
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  } catch (const std::bad_alloc&) {
    fmt::print(err,
               "error: out of memory; the input files' limits and the memory they need are in "
               "docs/hardening.md\n");
    return kRunFailed;
  } catch (const std::exception& error) {
    fmt::print(err, "error: {}\n", printable_excerpt(error.what(), 512));
    return kRunFailed;
  }
  return kInvalidInput;
}

}  // namespace ctrlbench::cli
