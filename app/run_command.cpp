#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/progress_meter.hpp"
#include "app/run_payload.hpp"
#include "app/stop_signals.hpp"
#include "app/suite_report.hpp"
#include "core/run/catalogue.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {

namespace {

using Json = nlohmann::json;

/// How many of the selected runs an unfinished results file of these same runs holds; 0 when the
/// file is missing, unreadable, complete or of other runs (then replacing it loses nothing a
/// --resume could use).
std::size_t interrupted_runs(const std::filesystem::path& file, const Json& header) {
  if (!std::filesystem::exists(file)) return 0;
  try {
    const ResultsFile previous = read_results_file(file);
    require_same_run(header, previous.header, file, true);
    const auto selected = header.at("selected_count").get<std::size_t>();
    return previous.records.size() < selected ? previous.records.size() : 0;
  } catch (const InputError&) {
    return 0;
  }
}

/// Where the runs are recorded, and the runs the file already holds.
struct Recorder {
  std::filesystem::path directory;
  std::optional<ResultsLog> log;
  std::map<std::size_t, Json> entries;
};

/// --dry-run loads no plugin a suite names: say which (those from the `first`-th entry of
/// suite_plugins_not_loaded() on: this suite's), since a run naming one of their controllers
/// cannot be checked.
void print_plugins_not_loaded(std::size_t first, std::ostream& stream) {
  const auto& not_loaded = suite_plugins_not_loaded();
  for (std::size_t k = first; k < not_loaded.size(); ++k) {
    const std::string& given = not_loaded[k];
    fmt::print(stream,
               "note: plugin '{}' not loaded: --dry-run runs no plugin code, so its controllers "
               "are unknown to this check (load it with --plugin to check them)\n",
               given);
  }
}

}  // namespace

int run_suite_command(const RunOptions& options, std::ostream& out, std::ostream& err) {
  std::optional<BatchRanks> ranks;
  if (const int joined = join_batch_ranks(ranks, options.mpi, err); joined != kSuccess) {
    return joined;
  }
  // Under MPI, rank 0 speaks for all: the others load the same suite and stay silent.
  const bool root = ranks->root();
  const auto all_agree = [&](int status) { return ranks->agree(status); };

  Suite suite;
  RunSelection selection;
  int status = kSuccess;
  const std::size_t not_loaded_before = suite_plugins_not_loaded().size();
  try {
    SuiteOptions suite_options;
    suite_options.max_runs = options.max_runs;
    suite_options.max_steps = options.max_steps;
    suite_options.max_log_megabytes = options.max_log_megabytes;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    suite_options.load_plugins = !options.dry_run;
    suite = load_suite(options.suite_file, suite_options);
    apply_tuned_gains(suite, options.gains);
    selection = select_runs(suite, RunChoice{options.only, options.sweeps}, options.shard);
  } catch (const InputError& error) {
    if (root) fmt::print(err, "error: {}\n", error.what());
    if (root && options.dry_run) print_plugins_not_loaded(not_loaded_before, err);
    status = kInvalidInput;
  }
  if (all_agree(status) != kSuccess) return kInvalidInput;
  if (options.dry_run) {
    if (root) {
      print_plugins_not_loaded(not_loaded_before, out);
      print_dry_run(suite, selection.indices, out);
    }
    return kSuccess;
  }

  Recorder recorder;
  recorder.directory = options.output_directory.empty()
                           ? std::filesystem::path("results") / suite.name
                           : std::filesystem::path(options.output_directory);
  const Json header = results_header(suite, selection.description, selection.indices.size());
  const std::optional<BatchShard> shard =
      options.shard.empty() ? std::nullopt : std::optional(parse_batch_shard(options.shard));
  const std::filesystem::path results_file =
      recorder.directory / shard_file_name("results", ".jsonl", shard);
  const bool sharded = shard.has_value();
  BatchFolderLayout layout;
  layout.directory = recorder.directory;
  layout.lock_name = sharded ? results_file.stem().string() : std::string();
  layout.journal = results_file;
  if (!sharded) layout.outputs.push_back(recorder.directory / "report.json");
  layout.batch = "run";
  layout.interrupted = [&]() -> std::optional<std::string> {
    const std::size_t held = interrupted_runs(results_file, header);
    if (held == 0) return std::nullopt;
    return fmt::format("{} of the {} runs of an interrupted run of this suite", held,
                       selection.indices.size());
  };
  std::optional<BatchFolder> folder;
  if (root) {
    try {
      folder.emplace(layout, options.earlier_outputs());
      const RunHashes run_hashes = selected_run_hashes(suite, selection.indices);
      recorder.log.emplace(folder->resumes()
                               ? ResultsLog::resume(results_file, header, run_hashes)
                               : ResultsLog::create(results_file, header, run_hashes));
      for (const Json& record : recorder.log->previous_records()) {
        recorder.entries.emplace(record.at("index").get<std::size_t>(), record.at("run"));
      }
    } catch (const InputError& error) {
      fmt::print(err, "error: {}\n", error.what());
      status = kInvalidInput;
    } catch (const std::exception& error) {
      fmt::print(err, "error: cannot write the results file {}: {}\n", results_file.string(),
                 error.what());
      status = kRunFailed;
    }
  }
  if (const int agreed = all_agree(status); agreed != kSuccess) return agreed;

  // The CSV of a sweep's run is kept when the sweep asks for it, or when the run is replayed
  // alone with --only.
  const bool replaying = !options.only.empty();
  const auto payload_of = [&](const RunSpec& spec, const RunResult& result) {
    // A run a signal stopped is no result: an empty payload, not recorded, rerun by --resume.
    if (result.status == RunStatus::kInterrupted) return std::string();
    return run_payload(spec, result, spec.write_timeseries || replaying);
  };
  const auto compute = [&](std::size_t index) {
    const RunSpec& spec = suite.runs[index];
    return payload_of(spec, execute_run(spec, &StopOnSignals::requested()));
  };
  // Runs that integrate in lockstep go to a worker in groups (the same payloads as alone).
  const auto compute_group = [&](const std::vector<std::size_t>& items) {
    std::vector<const RunSpec*> specs;
    for (const std::size_t index : items) specs.push_back(&suite.runs[index]);
    const std::vector<RunResult> results = execute_run_group(specs, &StopOnSignals::requested());
    std::vector<std::string> payloads;
    for (std::size_t k = 0; k < items.size(); ++k)
      payloads.push_back(payload_of(*specs[k], results[k]));
    return payloads;
  };
  if (!root) {
    // mpirun forwards SIGTERM to every rank: a worker's run in flight stops too, and its empty
    // payload tells rank 0 it is no result.
    const StopOnSignals signals;
    ranks->serve(compute, suite.run_hash);
    return kSuccess;
  }

  std::vector<std::size_t> pending;
  for (const std::size_t index : selection.indices) {
    if (recorder.entries.find(index) == recorder.entries.end()) pending.push_back(index);
  }
  const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO) == 1;
  ProgressMeter meter(err, selection.indices.size(), selection.indices.size() - pending.size(),
                      terminal, options.quiet);
  // One record at a time: the CSV first, then the line in the results file, so a recorded run
  // always has its complete CSV.
  const auto record = [&](std::size_t index, std::string&& payload) {
    if (payload.empty()) return;  // interrupted by a signal
    FinishedRun run = parse_run_payload(std::move(payload));
    if (!run.csv().empty()) {
      write_timeseries(recorder.directory, run.entry.at("id").get<std::string>(), run.csv());
    }
    recorder.log->append(index, run.entry);
    meter.finished(run.entry);
    recorder.entries.emplace(index, std::move(run.entry));
  };

  const StopOnSignals signals;
  try {
    std::vector<std::string> keys;
    for (const std::size_t index : pending) keys.push_back(lockstep_key(suite.runs[index]));
    ranks->dispatch_grouped(pending, keys, static_cast<std::size_t>(kMaxLanes),
                            options.jobs == 0 ? hardware_jobs() : options.jobs, compute_group,
                            record, &StopOnSignals::requested(), suite.run_hash);
  } catch (const std::exception& error) {
    meter.close();
    fmt::print(err, "error: cannot record a run in {}: {}\n", recorder.directory.string(),
               error.what());
    return kRunFailed;
  }
  meter.close();

  const std::size_t recorded = recorder.entries.size();
  if (recorded < selection.indices.size()) {
    fmt::print(err,
               "interrupted by a signal: the runs in flight were stopped and not recorded; {} of "
               "{} runs are recorded in {}; the same command with --resume runs the other {}\n",
               recorded, selection.indices.size(), results_file.string(),
               selection.indices.size() - recorded);
    return kInterrupted;
  }
  // A write that did not reach its file (the folder removed or replaced meanwhile) fails the run.
  const auto outputs_in_place = [&](bool with_report) {
    try {
      require_outputs_in_place(*recorder.log, recorder.directory, recorder.entries, with_report);
      return true;
    } catch (const std::exception& error) {
      fmt::print(err, "error: {}\n", error.what());
      return false;
    }
  };
  if (!outputs_in_place(false)) return kRunFailed;
  const bool any_error =
      std::any_of(recorder.entries.begin(), recorder.entries.end(),
                  [](const auto& e) { return e.second.at("status") == "error"; });
  if (sharded) {
    fmt::print(out,
               "shard {}: {} runs recorded in {}\nwhen every shard has finished, join them with\n"
               "  ctrlbench merge {} --out {}\n",
               options.shard, recorded, results_file.string(),
               (recorder.directory / fmt::format("results-*-of-{}.jsonl", shard->count)).string(),
               recorder.directory.string());
    return any_error ? kRunFailed : kSuccess;
  }

  const Json report = complete_report(header, recorder.entries);
  try {
    write_report(recorder.directory, report);
    if (!outputs_in_place(true)) return kRunFailed;
  } catch (const std::exception& error) {
    fmt::print(err, "error: cannot write the report to {}: {}\n", recorder.directory.string(),
               error.what());
    return kRunFailed;
  }
  print_report_summary(report, recorder.directory, out);
  return any_error ? kRunFailed : kSuccess;
}

void register_run_command(CommandLine& line) {
  auto options = std::make_shared<RunOptions>();
  CLI::App& run =
      line.add("run", "run a suite file and write DIR/report.json and CSVs",
               [options, &line] { return run_suite_command(*options, line.out, line.err); });
  add_batch_options(
      run, *options,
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
  run.add_option("--only", options->only, "run only the run with this id (repeatable)");
  run.add_option("--sweep", options->sweeps,
                 "run only the runs of this sweep (repeatable; with --only, the runs of both)");
  run.add_flag("--dry-run", options->dry_run,
               "print the run count and the first runs of the expanded suite; run nothing");
  run.add_option("--max-runs", options->max_runs,
                 "refuse a suite that expands to more runs than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  run.add_option("--max-steps", options->max_steps,
                 "refuse a run that would take more integrator steps and control updates than "
                 "this (default: the suite's limits.max_steps_per_run, 1e8)")
      ->check(CLI::PositiveNumber);
  run.add_option("--max-log-mb", options->max_log_megabytes,
                 "refuse a run whose time series would take more MiB than this (default: the "
                 "suite's limits.max_log_megabytes_per_run, 1024)")
      ->check(CLI::PositiveNumber);
  add_tuned_gains_options(run, options->gains);
  line.accept_plugins(run);
}

}  // namespace ctrlbench::cli
