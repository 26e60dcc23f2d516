// `ctrlbench falsify SUITE`: for every falsify section of the suite, a search for the case that
// breaks each requirement of each controller, beside as many random cases (docs/falsification.md).
// Each job (section, nominal run, requirement) is a unit of the batch: the jobs run on --jobs
// threads, a slice of them per process (--shard K/N, joined by --merge), or over MPI ranks
// (--mpi). DIR/history.jsonl gets every case as it ends (--resume continues from it);
// DIR/falsified.json, DIR/falsified.md, DIR/index.html and, when a requirement broke,
// DIR/counterexamples.json (a suite of the worst cases to replay) are the result, the same bytes
// at any --jobs, in shards or over MPI.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/stop_signals.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "falsification/falsification_api.hpp"

namespace ctrlbench::cli {

namespace {

using Json = nlohmann::json;

/// One line per job: what the search found, beside the random baseline.
void print_job(const FalsifyPlan& plan, const FalsifyJob& job, const FalsifyJobResult& result,
               std::ostream& out) {
  const auto count_found = [](const std::vector<SearchOutcome>& outcomes) {
    return std::count_if(outcomes.begin(), outcomes.end(),
                         [](const SearchOutcome& o) { return o.violated(); });
  };
  const SearchOutcome* worst = result.worst();
  std::string line = fmt::format("{}: ", plan.job_name(job));
  if (worst == nullptr) {
    line += "no case ran";
  } else if (worst->worst_check().violated) {
    const RequirementCheck& check = worst->worst_check();
    line += fmt::format("VIOLATED (search {}/{}), worst margin {:.4g}{} -> {}",
                        count_found(result.searches), result.searches.size(), check.margin,
                        check.value ? fmt::format(", value {:.6g}", *check.value) : std::string(),
                        plan.counterexample_id(job));
  } else {
    long long runs = 0;
    for (const auto& outcome : result.searches)
      runs += static_cast<long long>(outcome.cases.size());
    line += fmt::format("no violation in {} runs, worst margin {:.4g}", runs,
                        worst->worst_check().margin);
  }
  if (!result.sampled.empty()) {
    line += fmt::format("; random {}/{}", count_found(result.sampled), result.sampled.size());
  }
  long long replayed = 0;
  for (const auto* outcomes : {&result.searches, &result.sampled}) {
    for (const auto& outcome : *outcomes) replayed += outcome.from_history;
  }
  if (replayed > 0) line += fmt::format(" ({} cases from the history)", replayed);
  fmt::print(out, "{}\n", line);
}

void print_outputs(const std::filesystem::path& dir, const FalsifyOutputs& outputs,
                   std::ostream& out) {
  fmt::print(out, "\nfalsified: {}\ntable: {}\nweb page: {}\n", (dir / "falsified.json").string(),
             (dir / "falsified.md").string(), (dir / "index.html").string());
  if (outputs.counterexamples) {
    fmt::print(out, "counterexamples: {} (ctrlbench run {} --only ID)\n",
               (dir / "counterexamples.json").string(), (dir / "counterexamples.json").string());
  }
}

}  // namespace

int falsify_command(const FalsifyOptions& options, std::ostream& out, std::ostream& err) {
  try {
    refuse_conflicting_batch_options(options, options.merge, "history");
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  std::optional<BatchRanks> ranks;
  if (const int joined = join_batch_ranks(ranks, options.mpi, err); joined != kSuccess) {
    return joined;
  }
  const bool mpi = ranks->mpi();
  const bool root = ranks->root();  // under MPI, rank 0 reads, prints and writes for all
  const bool quiet = options.quiet || !root;

  FalsifyPlan plan;
  std::optional<BatchShard> shard;
  int status = kSuccess;
  try {
    if (!options.shard.empty()) shard = parse_batch_shard(options.shard);
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    FalsifyChoice choice;
    choice.sections = options.sections;
    choice.controllers = options.controllers;
    choice.gains = options.gains;
    plan = load_falsify_plan(options.suite_file, suite_options, choice);
  } catch (const InputError& error) {
    if (root) fmt::print(err, "error: {}\n", error.what());
    status = kInvalidInput;
  }
  if (ranks->agree(status) != kSuccess) return kInvalidInput;
  const std::filesystem::path dir =
      options.output_directory.empty()
          ? std::filesystem::path("results") / (plan.suite.name + "-falsify")
          : std::filesystem::path(options.output_directory);
  if (options.merge) {
    try {
      std::vector<FalsifyJobResult> results;
      const FalsifyOutputs outputs = merge_falsify_shards(plan, dir, options.force, results);
      if (!options.quiet) {
        for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
          print_job(plan, plan.jobs[k], results[k], out);
        }
        print_outputs(dir, outputs, out);
      }
      return kSuccess;
    } catch (const std::exception& error) {
      return report_error(error, err);
    }
  }

  const auto falsified_file = dir / shard_file_name("falsified", ".json", shard);
  const auto history_file = dir / shard_file_name("history", ".jsonl", shard);
  const Json header = falsify_history_header(plan, shard);
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.lock_name = shard ? falsified_file.stem().string() : std::string();
  layout.journal = history_file;
  layout.outputs = {falsified_file};
  layout.batch = "falsification";
  layout.interrupted = [&]() -> std::optional<std::string> {
    if (std::filesystem::exists(falsified_file)) return std::nullopt;
    return std::string("the history of an interrupted falsification");
  };
  std::optional<BatchFolder> folder;
  std::optional<JournalWriter> history;
  RecordedCases recorded;
  if (root) {
    try {
      folder.emplace(layout, options.earlier_outputs());
      if (folder->resumes()) {
        ResumedFalsifyHistory resumed = resume_falsify_history(history_file, header);
        history.emplace(std::move(resumed.journal));
        recorded = std::move(resumed.recorded);
      } else {
        history.emplace(JournalWriter::create(history_file, header, falsify_history_key(header)));
      }
    } catch (const std::exception& error) {
      fmt::print(err, "error: {}\n", error.what());
      status = kInvalidInput;
    }
  }
  if (ranks->agree(status) != kSuccess) return kInvalidInput;

  std::vector<std::size_t> selected;
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    if (!shard || shard->takes(k)) selected.push_back(k);
  }
  // Locally, the jobs' threads append their cases to the one history, a line at a time.
  std::mutex history_mutex;
  FalsifyUnitOptions unit_options;
  unit_options.stop_requested = &StopOnSignals::requested();
  unit_options.recorded = &recorded;
  unit_options.history_header = &header;
  unit_options.collect_history = mpi;
  unit_options.on_case = [&](const FalsifyJob&, const FalsifyCase&, const Json& line) {
    if (mpi) return;
    const std::lock_guard<std::mutex> lock(history_mutex);
    history->append_signed(line);
  };
  const auto compute = [&](std::size_t k) {
    return falsify_unit_payload(falsify_unit(plan, k, unit_options));
  };
  std::map<std::size_t, FalsifyJobResult> results;
  std::vector<std::string> errors;
  const auto record = [&](std::size_t k, std::string&& payload) {
    FinishedFalsifyJob finished = falsify_unit_of_payload(payload);
    for (const auto& line : finished.history) history->append_signed(line);
    if (!finished.error.empty()) {
      errors.push_back(finished.error);
      return;
    }
    if (!quiet) print_job(plan, plan.jobs[k], finished.result, out);
    results.emplace(k, std::move(finished.result));
  };
  const StopOnSignals stop_on_signals;
  if (!root) {
    ranks->serve(compute, plan.suite.run_hash);
    return kSuccess;
  }
  if (!quiet) {
    fmt::print(err, "{} jobs{}\n", selected.size(),
               shard ? fmt::format(" (shard {}/{})", shard->index, shard->count) : std::string());
  }
  try {
    const unsigned jobs = options.jobs == 0 ? hardware_jobs() : options.jobs;
    ranks->dispatch(selected, jobs, compute, record, &StopOnSignals::requested(),
                    plan.suite.run_hash);
  } catch (const std::exception& error) {
    fmt::print(err, "error: {}\n", error.what());
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }
  if (!errors.empty() || results.size() != selected.size()) {
    for (const auto& error : errors) fmt::print(err, "error: {}\n", error);
    if (StopOnSignals::requested()) fmt::print(err, "error: stopped by a signal\n");
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }
  try {
    if (shard) {
      const Json document = falsify_shard_document(plan, *shard, results);
      write_file_atomically(falsified_file,
                            [&](std::ostream& file) { file << document.dump(1) << '\n'; });
      if (!options.quiet) {
        fmt::print(out,
                   "shard {}/{}: {} of {} jobs in {}\nwhen every shard has finished, join them "
                   "with\n  ctrlbench falsify {} --out {} --merge\n",
                   shard->index, shard->count, selected.size(), plan.jobs.size(),
                   falsified_file.string(), options.suite_file, dir.string());
      }
      return kSuccess;
    }
    std::vector<FalsifyJobResult> ordered;
    for (auto& [k, result] : results) ordered.push_back(std::move(result));
    const FalsifyOutputs outputs = write_falsify_outputs(plan, ordered, dir);
    if (!options.quiet) print_outputs(dir, outputs, out);
  } catch (const std::exception& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kRunFailed;
  }
  return kSuccess;
}

void register_falsify_command(CommandLine& line) {
  auto options = std::make_shared<FalsifyOptions>();
  CLI::App& falsify = line.add(
      "falsify",
      "search each controller of a suite's \"falsify\" sections for a case that breaks its "
      "requirements, beside as many random cases (DIR/falsified.json, DIR/counterexamples.json)",
      [options, &line] { return falsify_command(*options, line.out, line.err); });
  add_batch_options(
      falsify, *options,
      {"suite JSON file with a \"falsify\" section",
       "output directory (default: results/<suite name>-falsify)",
       "jobs (section x run x requirement) searched in parallel (default 0: one per hardware "
       "thread); falsified.json is the same for any value",
       "continue an interrupted falsification from DIR/history.jsonl: its cases are replayed, "
       "not run again, and the result is the uninterrupted one",
       "replace an earlier DIR/falsified.json",
       "K/N: search every N-th job from the K-th into DIR/falsified-K-of-N.json and "
       "DIR/history-K-of-N.jsonl; shards may run at once",
       "distribute the jobs over MPI ranks (mpirun -np P ctrlbench falsify SUITE --mpi); rank 0 "
       "writes every file",
       "load the plugins the suite's \"plugins\" list names"});
  falsify
      .add_option("--sections", options->sections,
                  "search only these sections of an array \"falsify\" (comma-separated ids)")
      ->delimiter(',');
  falsify
      .add_option("--controllers", options->controllers,
                  "search only these controllers (comma-separated types)")
      ->delimiter(',');
  falsify.add_flag("--merge", options->merge,
                   "join the finished shards in DIR into falsified.json, history.jsonl, "
                   "falsified.md, index.html and counterexamples.json");
  add_tuned_gains_options(falsify, options->gains);
  line.accept_plugins(falsify);
}

}  // namespace ctrlbench::cli
