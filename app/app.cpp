#include "app/app.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "core/report/build_info.hpp"
#include "core/run/run_api.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"
#include "reports/table_formats.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {
namespace {

/// --rate: a finite positive rate up to 1 GHz (NaN passes CLI::Range's comparisons, and an
/// infinite value made it print DBL_MAX in full).
const CLI::Validator kControlRate(
    [](const std::string& text) {
      char* end = nullptr;
      const double rate = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(rate) || rate <= 0.0 ||
          rate > 1e9) {
        return fmt::format("'{}' is not a control rate; allowed: a number of Hz, 0 < RATE <= 1e9",
                           printable_excerpt(text));
      }
      return std::string();
    },
    "0 < RATE <= 1e9");

/// --seed: a whole number >= 0 (CLI11 reads "-1" into an unsigned as 2^64 - 1).
const CLI::Validator kWholeNumber(
    [](const std::string& text) {
      const std::string largest = "18446744073709551615";  // 2^64 - 1
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          text.size() > largest.size() || (text.size() == largest.size() && text > largest)) {
        return fmt::format("'{}' is not a seed; allowed: a whole number 0 <= SEED < 2^64",
                           printable_excerpt(text));
      }
      return std::string();
    },
    "0 <= SEED < 2^64");

/// The options that choose the gains of a command's runs (`run`, `timing`), declared once.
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

}  // namespace

int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"ctrlbench: benchmark and compare robot-manipulator controllers", "ctrlbench"};
  app.set_version_flag("--version", build_info::version());
  app.require_subcommand(1);

  RunOptions run_options;
  auto* run = app.add_subcommand("run", "run a suite file and write DIR/report.json and CSVs");
  add_batch_options(
      *run, run_options,
      {"suite JSON file", "output directory (default: results/<suite name>)",
       "runs executed in parallel, one thread each (default 0: one per hardware thread); the "
       "report is the same for any value",
       "continue from DIR's results file: skip the runs it holds, run the others",
       "replace the outputs of an earlier run in DIR (refused otherwise)",
       "K/N: run every N-th selected run from the K-th (1 <= K <= N) into "
       "DIR/results-K-of-N.jsonl; join the shards with ctrlbench merge",
       "distribute the runs over MPI ranks (mpirun -np P ctrlbench run SUITE --mpi); rank 0 "
       "writes every file",
       "load the plugins the suite's \"plugins\" list names: their code runs when they load "
       "(never under --dry-run)"});
  run->add_option("--only", run_options.only, "run only the run with this id (repeatable)");
  run->add_option("--sweep", run_options.sweeps,
                  "run only the runs of this sweep (repeatable; with --only, the runs of both)");
  run->add_flag("--dry-run", run_options.dry_run,
                "print the run count and the first runs of the expanded suite; run nothing");
  run->add_option("--max-runs", run_options.max_runs,
                  "refuse a suite that expands to more runs than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  run->add_option("--max-steps", run_options.max_steps,
                  "refuse a run that would take more integrator steps and control updates than "
                  "this (default: the suite's limits.max_steps_per_run, 1e8)")
      ->check(CLI::PositiveNumber);
  run->add_option("--max-log-mb", run_options.max_log_megabytes,
                  "refuse a run whose time series would take more MiB than this (default: the "
                  "suite's limits.max_log_megabytes_per_run, 1024)")
      ->check(CLI::PositiveNumber);
  add_tuned_gains_options(*run, run_options.gains);

  TuneOptions tune_options;
  auto* tune = app.add_subcommand(
      "tune",
      "tune every controller of a suite's \"tuning\" section to the same budget on its "
      "training cases, then compare them on its held-out cases (DIR/tuned.json)");
  add_batch_options(
      *tune, tune_options,
      {"suite JSON file with a \"tuning\" section",
       "output directory (default: results/<suite name>-tuning)",
       "training cases run in parallel (default 0: one per hardware thread); tuned.json is the "
       "same for any value",
       "continue an interrupted tuning from DIR/history.jsonl: its evaluations are replayed, not "
       "run again, and the result is the uninterrupted one",
       "replace an earlier DIR/tuned.json",
       "K/N: tune every N-th unit of work (a section x controller job, or a controller's "
       "warm-started budget front) from the K-th into DIR/tuned-K-of-N.json and "
       "DIR/history-K-of-N.jsonl; shards may run at once",
       "distribute the tuning jobs over MPI ranks (mpirun -np P ctrlbench tune SUITE --mpi); "
       "rank 0 writes every file",
       "load the plugins the suite's \"plugins\" list names"});
  tune->add_option("--controllers", tune_options.controllers,
                   "tune only these controllers of the tuning sections (comma-separated): each "
                   "one's result is the same as in a tuning of all")
      ->delimiter(',');
  tune->add_option("--sections", tune_options.sections,
                   "tune only these sections of an array \"tuning\" (comma-separated ids; a "
                   "budget front's id selects all its points)")
      ->delimiter(',');
  tune->add_flag("--merge", tune_options.merge,
                 "join the finished shards in DIR into tuned.json, history.jsonl, comparison.md "
                 "and index.html, the bytes one unsharded tuning writes");
  tune->add_option("--replicates", tune_options.replicates,
                   "tune every job K times, from seeds seed, seed + 1, ... (every section's "
                   "\"replicates\"); the result is the best feasible replicate, and replicates "
                   "whose held-out objectives differ by more than the tolerance mark it not "
                   "converged")
      ->check(CLI::Range(1LL, kMaxReplicates));

  MergeOptions merge_options;
  auto* merge = app.add_subcommand(
      "merge", "join the results files of shards into DIR/report.json, as one process writes it");
  merge->add_option("results", merge_options.results_files, "results-K-of-N.jsonl files")
      ->required()
      ->check(CLI::ExistingFile);
  merge->add_option("--out", merge_options.output_directory,
                    "output directory (default: the first file's)");
  merge->add_flag("--quiet,-q", merge_options.quiet, "print nothing on success");
  merge->add_flag("--force", merge_options.force, "replace DIR/report.json if it exists");

  // Controller plugins, loaded before the command: a path to a .so, or a name looked up in
  // CTRLBENCH_PLUGIN_PATH.
  std::vector<std::string> plugins;
  const auto plugin_option = [&plugins](CLI::App* command) {
    command->add_option("--plugin", plugins,
                        "load a controller plugin (a .so path, or a name found in "
                        "CTRLBENCH_PLUGIN_PATH); repeatable");
  };
  plugin_option(run);
  plugin_option(tune);

  std::string kind = "controllers";
  auto* list = app.add_subcommand("list", "list registered components");
  list->add_option("kind", kind, "controllers, plants, references or disturbances")
      ->check(CLI::IsMember({"controllers", "plants", "references", "disturbances"}));
  plugin_option(list);

  auto* schema =
      app.add_subcommand("schema",
                         "print the JSON Schema of suite files (docs/suite.schema.json), with the "
                         "parameters of every registered component");
  plugin_option(schema);

  std::string controller;
  bool as_json = false;
  auto* describe = app.add_subcommand("describe", "print a controller's parameters");
  describe->add_option("controller", controller, "controller name")->required();
  describe->add_flag("--json", as_json, "machine-readable output");
  plugin_option(describe);

  std::string plugin_file;
  auto* check = app.add_subcommand(
      "check-plugin",
      "check that every controller of a plugin is well-behaved (configure, clone, "
      "finite torque, no allocation in the update, a closed-loop run)");
  check
      ->add_option("plugin", plugin_file,
                   "the plugin .so file (or a name in CTRLBENCH_PLUGIN_PATH)")
      ->required();

  std::string new_plugin_name, new_plugin_directory;
  auto* new_plugin = app.add_subcommand(
      "new-plugin",
      "write a complete controller plugin project (controller source, CMakeLists.txt, a suite "
      "next to aptbc, README) to start from (docs/plugins.md)");
  new_plugin->add_option("name", new_plugin_name, "the controller's name, e.g. pid-aw")->required();
  new_plugin->add_option("--dir", new_plugin_directory,
                         "the project folder, new or empty (default: ./NAME)");

  TimingCommandOptions timing_options;
  auto* timing = app.add_subcommand(
      "timing",
      "time each controller's update: replay a recorded run of the suite through compute() and "
      "print the latency percentiles, CV, instructions, allocations and a real-time verdict "
      "(docs/timing.md)");
  timing->add_option("suite", timing_options.suite_file, "suite JSON file");
  timing->add_option("--controller", timing_options.controller,
                     "without a suite: this controller, with its defaults, on the paper's "
                     "scenario (two-link arm, Section 4's reference and disturbance, 2 s)");
  timing->add_option("--only", timing_options.only,
                     "replay this run (repeatable; default: the first run of each controller)");
  timing->add_option("--passes", timing_options.passes, "timed passes over the recorded states")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  timing
      ->add_option("--rate", timing_options.rate_hz,
                   "control rate in Hz to judge against (default: the run's control period in "
                   "sampled-data mode, else 1000)")
      ->check(kControlRate);
  timing->add_flag("--json", timing_options.as_json, "machine-readable output");
  timing->add_option("--report", timing_options.report_directory,
                     "add the timings to DIR/report.json (written by ctrlbench run from the "
                     "same suite) under \"timing\"");
  timing->add_flag("--allow-suite-plugins", timing_options.allow_suite_plugins,
                   "load the plugins the suite's \"plugins\" list names");
  add_tuned_gains_options(*timing, timing_options.gains);
  plugin_option(timing);

  TableOptions table_options;
  table_options.metrics = default_metric_list();
  auto* table = app.add_subcommand("table", "print a comparison table of a report");
  table->add_option("report", table_options.report_file, "report.json written by ctrlbench run")
      ->required();
  table
      ->add_option("--format", table_options.format,
                   "md (Markdown), csv, latex (booktabs), json or html (a <table>): " +
                       join_names(names_of(kTableFormatNames)))
      ->check(CLI::IsMember(names_of(kTableFormatNames)))
      ->capture_default_str();
  table
      ->add_option("--rows", table_options.rows,
                   "runs, controllers (runs aggregated), groups (a sweep's aggregates), or auto: "
                   "groups for a report with sweeps, else controllers when there are several")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = names_of(kTableRowsNames);
        names.emplace_back("auto");
        return names;
      }()))
      ->capture_default_str();
  table
      ->add_option("--metrics", table_options.metrics,
                   "comma-separated: " + join_names(metric_column_names()))
      ->capture_default_str();
  table->add_option("--out", table_options.output_file, "write the table to this file");
  table->add_flag("--latex-document", table_options.latex_document,
                  "with --format latex: a whole document (article, booktabs) that compiles alone");
  table->add_option("--section", table_options.section,
                    "of a tuned.json with several tuning sections: the table of this one");
  // Paired statistics against a baseline (docs/statistics.md): `table --baseline NAME` and
  // `compare`, which is the same table with the metrics named one by one.
  const auto paired_options = [](CLI::App* command, TableOptions& options) {
    command->add_option("--alpha", options.alpha, "significance level of the Holm-adjusted p")
        ->check(CLI::Range(1e-9, 0.5))
        ->capture_default_str();
    command->add_option("--level", options.level, "confidence level of the bootstrap interval")
        ->check(CLI::Range(0.5, 0.9999))
        ->capture_default_str();
    command->add_option("--resamples", options.resamples, "bootstrap resamples")
        ->check(CLI::Range(std::size_t{100}, std::size_t{1000000}))
        ->capture_default_str();
    command->add_option("--seed", options.seed, "seed of the bootstrap's draws")
        ->check(kWholeNumber)
        ->capture_default_str();
  };
  table->add_option("--baseline", table_options.baseline,
                    "paired statistics of every other controller against this one over a "
                    "sweep's common cases, per metric of --metrics (as ctrlbench compare)");
  paired_options(table, table_options);

  TableOptions compare_options;
  std::vector<std::string> compare_metrics;
  auto* compare = app.add_subcommand(
      "compare",
      "paired statistics over a sweep's common cases: every controller against a baseline, per "
      "metric (median difference, bootstrap interval, Wilcoxon, Holm; docs/statistics.md)");
  compare->add_option("report", compare_options.report_file, "report.json of a suite with sweeps")
      ->required();
  compare->add_option("--baseline", compare_options.baseline, "the controller to compare against")
      ->required();
  compare
      ->add_option("--metric", compare_metrics,
                   "a metric to compare on (repeatable): " + join_names(metric_column_names()))
      ->required();
  compare
      ->add_option("--format", compare_options.format,
                   "md, csv, latex, json or html, as for ctrlbench table")
      ->check(CLI::IsMember(names_of(kTableFormatNames)))
      ->capture_default_str();
  compare->add_option("--out", compare_options.output_file, "write the table to this file");
  compare->add_flag("--latex-document", compare_options.latex_document,
                    "with --format latex: a whole document that compiles alone");
  paired_options(compare, compare_options);

  DiffOptions diff_options;
  diff_options.metrics = default_metric_list();
  auto* diff = app.add_subcommand(
      "diff", "compare two reports run by run; exit 1 when a metric got worse than the tolerance");
  diff->add_option("old", diff_options.old_report, "the reference report")->required();
  diff->add_option("new", diff_options.new_report, "the report to check")->required();
  diff->add_option("--tolerance", diff_options.tolerance,
                   "relative increase allowed before a metric counts as worse")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  diff->add_option("--metrics", diff_options.metrics, "comma-separated metric names")
      ->capture_default_str();

  std::string figure_report, figure_out, figure_metrics;
  auto* plot = app.add_subcommand(
      "plot", "draw a report's figures as PNG and SVG (matplotlib), or a tuning's as SVG");
  plot->add_option("report", figure_report, "report.json of ctrlbench run, or tuned.json")
      ->required();
  plot->add_option("--out", figure_out, "output directory (default: the report's figures/)");
  plot->add_option("--metrics", figure_metrics,
                   "comma-separated metrics of the sweeps' box plots (default: the tables' "
                   "columns and the tuned objective's metrics)");

  // "report" names report.json only; the page's command is "html" ("report" still works).
  std::string page_report, html_out;
  auto* html = app.add_subcommand(
      "html", "write DIR/index.html: provenance, tables, figures and every run, in one page");
  html->alias("report");
  html->add_option("report", page_report, "report.json written by ctrlbench run")->required();
  html->add_option("--out", html_out, "output directory (default: the report's)");

  // CLI11 parses argv-style input in reverse order.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, out, err);
    return code == 0 ? kSuccess : kInvalidInput;
  }
  // Every command refuses bad input itself; what reaches here is a failure no command names:
  // a write or a lock that failed, or memory that ran out. It ends the command with a message
  // and exit 1, never an abort.
  try {
    if (const int status = load_plugins_command(plugins, err); status != kSuccess) return status;
    if (check->parsed()) return check_plugin_command(plugin_file, out, err);
    if (timing->parsed()) return timing_command(timing_options, out, err);
    if (new_plugin->parsed()) {
      return new_plugin_command(new_plugin_name, new_plugin_directory, out, err);
    }
    if (table->parsed()) return table_command(table_options, out, err);
    if (compare->parsed()) {
      compare_options.metrics = fmt::format("{}", fmt::join(compare_metrics, ","));
      compare_options.metrics_option = "--metric";
      return table_command(compare_options, out, err);
    }
    if (diff->parsed()) return diff_command(diff_options, out, err);
    if (plot->parsed()) return plot_command(figure_report, figure_out, figure_metrics, out, err);
    if (html->parsed()) return html_command(page_report, html_out, out, err);
    if (run->parsed()) return run_suite_command(run_options, out, err);
    if (merge->parsed()) return merge_command(merge_options, out, err);
    if (tune->parsed()) return tune_command(tune_options, out, err);
    if (list->parsed()) return list_command(kind, out, err);
    if (schema->parsed()) return schema_command(out);
    if (describe->parsed()) return describe_command(controller, as_json, out, err);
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
