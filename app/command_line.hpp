// The command line as its command files build it: each file registers its commands
// (register_*_commands) into a CommandLine, which run_cli (app.cpp) parses and dispatches. A new
// command is a function in a new file and one line in run_cli: the options a command shares with
// others (the batch options, the tuned-gains options, --plugin) are declared here once.
#pragma once

#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "core/run/run_api.hpp"

namespace ctrlbench::cli {

class CommandLine {
 public:
  CommandLine(CLI::App& app, std::ostream& out, std::ostream& err);

  /// \brief A new command; `action` runs it once the arguments are parsed and the --plugin
  /// plugins are loaded, and returns its exit code. Its options live as long as the action
  /// (capture them by shared_ptr).
  CLI::App& add(const std::string& name, const std::string& description,
                std::function<int()> action);

  /// --plugin on `command`: controller plugins loaded before it runs (repeatable).
  void accept_plugins(CLI::App& command);

  /// The plugins --plugin named, in order.
  const std::vector<std::string>& plugins() const { return plugins_; }

  /// The action of the command the arguments named, or nullptr when none was parsed.
  const std::function<int()>* parsed_action() const;

  std::ostream& out;
  std::ostream& err;

 private:
  CLI::App& app_;
  std::vector<std::string> plugins_;
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands_;
};

/// What the shared options of a batch command mean for its items.
struct BatchHelp {
  const char* suite;
  const char* out;
  const char* jobs;
  const char* resume;
  const char* force;
  const char* shard;
  const char* mpi;
  const char* allow_suite_plugins;
};

/// The options every batch command has (BatchOptions), declared once.
void add_batch_options(CLI::App& command, BatchOptions& options, const BatchHelp& help);

/// \brief Throws InputError for batch options that do not go together: --merge with --resume,
/// --shard or --mpi (a merge only joins finished shards), and --mpi with --resume (an MPI
/// batch's units in flight live on their ranks, so it keeps no partial journal to continue;
/// `kept` says what its journal is, "history").
void refuse_conflicting_batch_options(const BatchOptions& options, bool merge,
                                      const std::string& kept);

/// The options that choose the gains of a command's runs (`run`, `timing`, `falsify`), declared
/// once.
void add_tuned_gains_options(CLI::App& command, TunedGainsSource& gains);

/// \brief Prints `error` as "error: ..." and returns its exit status: kInvalidInput for an
/// InputError (bad input), kRunFailed for anything else.
int report_error(const std::exception& error, std::ostream& err);

/// \brief Joins the MPI ranks (`mpi`) or makes this process the batch's only one, into `ranks`;
/// on a refusal (no MPI in this build) prints the error and returns kInvalidInput, else
/// kSuccess.
int join_batch_ranks(std::optional<BatchRanks>& ranks, bool mpi, std::ostream& err);

/// \brief Locks and checks a command's output folder (core/batch/batch_folder.hpp) into
/// `folder`; on a refusal prints the error and returns kInvalidInput (kRunFailed when the folder
/// cannot be made), else kSuccess.
int guard_output_folder(std::optional<BatchFolder>& folder, const BatchFolderLayout& layout,
                        EarlierOutputs mode, std::ostream& err);

// One registration function per command file, in the order `ctrlbench --help` lists them.
void register_run_command(CommandLine& line);      // run_command.cpp
void register_tune_command(CommandLine& line);     // tune_command.cpp
void register_merge_command(CommandLine& line);    // merge_command.cpp
void register_falsify_command(CommandLine& line);  // falsify_command.cpp
void register_catalogue_commands(
    CommandLine& line);  // catalogue_commands.cpp: list, schema, describe
void register_check_plugin_command(CommandLine& line);  // plugin_commands.cpp
void register_new_plugin_command(CommandLine& line);    // new_plugin_command.cpp
void register_timing_command(CommandLine& line);        // timing_command.cpp
void register_report_commands(
    CommandLine& line);  // report_commands.cpp: table, compare, diff, plot, html

}  // namespace ctrlbench::cli
