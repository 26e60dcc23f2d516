// The commands behind the command line, one function each.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/run/run_api.hpp"
#include "falsification/falsification_api.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {

/// The options every batch command (run, tune) has, declared once (app.cpp,
/// add_batch_options); each command says what they mean for its items.
struct BatchOptions {
  std::string suite_file;
  std::string output_directory;  ///< empty: the command's folder under results/
  unsigned jobs = 0;             ///< threads; 0: one per hardware thread
  bool quiet = false;
  bool resume = false;  ///< continue from the folder's journal: skip the items it holds
  bool force = false;   ///< start afresh over an earlier or interrupted batch's outputs
  std::string shard;    ///< "K/N": every N-th item from the K-th; "" for all
  bool mpi = false;     ///< distribute the items over MPI ranks
  bool allow_suite_plugins = false;  ///< load the plugins the suite file names

  /// What --force and --resume (never both) say about the folder's earlier outputs.
  EarlierOutputs earlier_outputs() const {
    if (force) return EarlierOutputs::kReplace;
    return resume ? EarlierOutputs::kResume : EarlierOutputs::kRefuse;
  }
};

struct RunOptions : BatchOptions {
  std::vector<std::string> only;           ///< run ids to run; empty (and no sweeps): all
  std::vector<std::string> sweeps;         ///< sweeps whose runs to run
  bool dry_run = false;                    ///< print the expanded runs, run nothing
  std::size_t max_runs = kDefaultMaxRuns;  ///< refuse suites that expand to more runs
  double max_steps = 0.0;          ///< per run, in place of the suite's limit; 0: the suite's
  double max_log_megabytes = 0.0;  ///< per run, in place of the suite's limit; 0: the suite's
  TunedGainsSource gains;          ///< --params, --section, --default-gains, ...
};

struct TuneOptions : BatchOptions {
  /// Controller types to tune, of the tuning sections'; empty: all of them.
  std::vector<std::string> controllers;
  /// Tuning sections to tune, by id; empty: all of them.
  std::vector<std::string> sections;
  bool merge = false;        ///< join the shards' files in DIR into the whole tuning's
  long long replicates = 0;  ///< every section's optimizer "replicates"; 0: as the suite says
};

struct FalsifyOptions : BatchOptions {
  std::vector<std::string> sections;     ///< falsify sections by id; empty: all
  std::vector<std::string> controllers;  ///< controller types; empty: all
  TunedGainsSource gains;                ///< --params, --section, --default-gains, ...
  bool merge = false;                    ///< join the shards' files in DIR into the whole's
};

struct MergeOptions {
  std::vector<std::string> results_files;
  std::string output_directory;  ///< empty: the first file's directory
  bool quiet = false;
  bool force = false;  ///< replace an existing report
};

struct TimingCommandOptions {
  std::string suite_file;  ///< or, empty, `controller` on the paper's scenario
  std::string controller;
  std::vector<std::string> only;  ///< runs to replay; empty: the first run of each controller
  int passes = 20;
  double rate_hz = 0.0;  ///< 0: each run's control rate (1 kHz for a continuous run)
  bool as_json = false;
  bool allow_suite_plugins = false;
  std::string report_directory;  ///< add the timings to this folder's report.json
  TunedGainsSource gains;        ///< the gains the replayed runs use, as `run` has them
};

struct TableOptions {
  std::string report_file;
  std::string format = "md";  ///< a name of kTableFormatNames (reports/table_formats.hpp)
  std::string rows = "auto";  ///< runs, controllers, auto (controllers when there are several)
  std::string metrics;        ///< comma-separated metric names
  std::string metrics_option = "--metrics";  ///< the option they came from, for messages
  std::string output_file;                   ///< empty: standard output
  bool latex_document = false;  ///< latex: a whole document rather than the tabular alone
  std::string section;          ///< a tuned.json's section; empty: all of them
  /// Paired statistics against this controller (core/analysis/paired_comparison.hpp); empty: the
  /// comparison table of --rows.
  std::string baseline;
  double alpha = 0.05;
  double level = 0.95;
  std::size_t resamples = 10000;
  std::uint64_t seed = 1;
};

struct DiffOptions {
  std::string old_report, new_report;
  std::string metrics;
  double tolerance = 0.05;  ///< relative
};

int run_suite_command(const RunOptions& options, std::ostream& out, std::ostream& err);
/// Tunes every controller of the suite's "tuning" section, then judges it on the test sweep:
/// DIR/tuned.json, DIR/history.jsonl (docs/tuning.md).
int tune_command(const TuneOptions& options, std::ostream& out, std::ostream& err);
/// Searches every falsify section of the suite for counterexamples: DIR/falsified.json and,
/// when a requirement broke, DIR/counterexamples.json (docs/falsification.md).
int falsify_command(const FalsifyOptions& options, std::ostream& out, std::ostream& err);
/// Joins the results files of shards into one report, the one a single process would write.
int merge_command(const MergeOptions& options, std::ostream& out, std::ostream& err);
/// The expanded runs of a suite: how many, from which sweeps, and the first few with their values.
void print_dry_run(const Suite& suite, const std::vector<std::size_t>& selected, std::ostream& out);
/// The JSON Schema of suite files, with the parameters of every registered component.
int schema_command(std::ostream& out);
int list_command(const std::string& kind, std::ostream& out, std::ostream& err);
int describe_command(const std::string& controller, bool as_json, std::ostream& out,
                     std::ostream& err);
int table_command(const TableOptions& options, std::ostream& out, std::ostream& err);
/// kRunFailed when a metric got worse than the tolerance allows.
int diff_command(const DiffOptions& options, std::ostream& out, std::ostream& err);
struct PlotOptions {
  std::string report;   ///< report.json or tuned.json
  std::string out;      ///< "": the report's figures/
  std::string metrics;  ///< the sweeps' panels, comma-separated; "": the defaults
  std::string formats = "svg,pdf,png";
};
/// The figures of a report (reports/figures/report_figures.hpp), or of a tuned.json (each
/// controller's convergence and each budget front), in each of `formats`, into the folder,
/// which is locked while they are written.
int plot_command(const PlotOptions& options, std::ostream& out, std::ostream& err);
/// DIR/index.html with provenance, tables, figures and runs (default DIR: the report's).
int html_command(const std::string& report_file, const std::string& output_directory,
                 std::ostream& out, std::ostream& err);
/// Loads each plugin; the first that fails is reported and gives kInvalidInput.
int load_plugins_command(const std::vector<std::string>& plugins, std::ostream& err);
/// Conformance check of every controller a plugin provides: kSuccess when all pass.
int new_plugin_command(const std::string& name, const std::string& directory, std::ostream& out,
                       std::ostream& err);

int timing_command(const TimingCommandOptions& options, std::ostream& out, std::ostream& err);

int check_plugin_command(const std::string& plugin, std::ostream& out, std::ostream& err);

}  // namespace ctrlbench::cli
