#include "app/command_line.hpp"

#include <exception>
#include <ostream>
#include <string>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"

namespace ctrlbench::cli {

CommandLine::CommandLine(CLI::App& app, std::ostream& out_stream, std::ostream& err_stream)
    : out(out_stream), err(err_stream), app_(app) {}

CLI::App& CommandLine::add(const std::string& name, const std::string& description,
                           std::function<int()> action) {
  CLI::App* command = app_.add_subcommand(name, description);
  commands_.emplace_back(command, std::move(action));
  return *command;
}

void CommandLine::accept_plugins(CLI::App& command) {
  command.add_option("--plugin", plugins_,
                     "load a controller plugin (a .so path, or a name found in "
                     "CTRLBENCH_PLUGIN_PATH); repeatable");
}

const std::function<int()>* CommandLine::parsed_action() const {
  for (const auto& [command, action] : commands_) {
    if (command->parsed()) return &action;
  }
  return nullptr;
}

void add_tuned_gains_options(CLI::App& command, TunedGainsSource& gains) {
  command.add_option("--params", gains.params_file,
                     "a tuned.json of ctrlbench tune: every controller it tuned runs with its "
                     "tuned gains (docs/tuning.md); replaces the suite's \"tuned\" file");
  command.add_option("--section", gains.choice.section,
                     "the section of the tuned file to apply, by id: one point of a budget front "
                     "(a front's points tune the same runs, so one must be chosen)");
  command.add_flag("--params-from-other-suite", gains.choice.from_other_suite,
                   "apply a tuned file made for other runs (another suite, or this one changed "
                   "since); without it such a file is refused");
  command.add_flag("--default-gains", gains.default_gains,
                   "ignore the suite's \"tuned\" file: every controller runs with the gains the "
                   "suite gives it");
}

int join_batch_ranks(std::optional<BatchRanks>& ranks, bool mpi, std::ostream& err) {
  try {
    ranks.emplace(mpi);
    return kSuccess;
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
}

int report_error(const std::exception& error, std::ostream& err) {
  fmt::print(err, "error: {}\n", error.what());
  return dynamic_cast<const InputError*>(&error) != nullptr ? kInvalidInput : kRunFailed;
}

int guard_output_folder(std::optional<BatchFolder>& folder, const BatchFolderLayout& layout,
                        EarlierOutputs mode, std::ostream& err) {
  try {
    folder.emplace(layout, mode);
    return kSuccess;
  } catch (const std::exception& error) {
    return report_error(error, err);
  }
}

void refuse_conflicting_batch_options(const BatchOptions& options, bool merge,
                                      const std::string& kept) {
  const auto refuse_together = [](bool first, const char* a, bool second, const char* b,
                                  const std::string& why) {
    if (first && second) {
      throw InputError("", a, fmt::format("not together with {}{}; allowed: one of them", b, why));
    }
  };
  const char* merge_alone = " (--merge only joins finished shards)";
  refuse_together(merge, "--merge", options.resume, "--resume", merge_alone);
  refuse_together(merge, "--merge", !options.shard.empty(), "--shard", merge_alone);
  refuse_together(merge, "--merge", options.mpi, "--mpi", merge_alone);
  refuse_together(
      options.mpi, "--mpi", options.resume, "--resume",
      fmt::format(" (an MPI batch keeps no partial {}; shards resume one by one)", kept));
}

/// The options every batch command has (BatchOptions), declared once.
void add_batch_options(CLI::App& command, BatchOptions& options, const BatchHelp& help) {
  command.add_option("suite", options.suite_file, help.suite)->required();
  command.add_option("--out", options.output_directory, help.out);
  command.add_option("--jobs,-j", options.jobs, help.jobs)->check(CLI::Range(0U, 1024U));
  command.add_flag("--quiet,-q", options.quiet, "no progress on stderr");
  command.add_flag("--resume", options.resume, help.resume)
      ->excludes(command.add_flag("--force", options.force, help.force));
  command.add_option("--shard", options.shard, help.shard);
  command.add_flag("--mpi", options.mpi, help.mpi);
  command.add_flag("--allow-suite-plugins", options.allow_suite_plugins, help.allow_suite_plugins);
}

}  // namespace ctrlbench::cli
