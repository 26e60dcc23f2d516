// ctrlbench tune SUITE: every controller of every section of the suite's "tuning" tuned on the
// section's training sweep, then judged with its tuned and its default gains on its held-out
// test sweep. Each (section, controller) is a job (tuning/tuning_job.hpp); the jobs run one
// after another, or a slice of them per process (--shard K/N, joined by --merge), or over MPI
// ranks (--mpi). DIR/history.jsonl gets every evaluation as it ends; DIR/tuned.json the
// result, the same bytes for the same suite and seeds at any --jobs, in shards or over MPI
// (wall times go to DIR/tuning-timing.json).
#include <algorithm>
#include <map>
#include <memory>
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
#include "reports/tuning_table.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {
namespace {

using Json = nlohmann::json;

/// tuned.json, its table and its web page, and the wall times, for a whole tuning; then what
/// the table says, and the warnings a reader of it must see.
void write_whole_result(const std::filesystem::path& dir, const Json& document, const Json& timing,
                        bool quiet, std::ostream& out) {
  const TunedFile tuned = write_tuning_outputs(dir, document, timing);
  if (quiet) return;
  const bool several = tuned.sections.size() > 1;
  fmt::print(out, "{:<32} {:>14} {:>14} {:>14} {:>19} {:>12}\n", "controller", "train obj.",
             "test tuned", "test default", "feasible (training)", "held on test");
  const auto number = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.6g}", *v) : std::string("failed");
  };
  std::vector<std::string> warnings;
  for (const auto& section : tuned.sections) {
    for (const auto& c : section.controllers) {
      const std::string name = several ? fmt::format("{}/{}", section.id, c.type) : c.type;
      // Feasible says the training cases; the test cases' count is apart, each budget's held
      // cases the fewest of them.
      const TunedHeldOut& test = c.tuned;
      std::string held = "-";
      std::uint64_t fewest = test.cases;
      for (std::size_t b = 0; b < test.budget.size(); ++b) {
        fewest = std::min(fewest, test.cases_held(b));
        held = fmt::format("{}/{}", fewest, test.cases);
      }
      fmt::print(out, "{:<32} {:>14} {:>14} {:>14} {:>19} {:>12}\n", name,
                 number(c.training_objective), number(test.objective), number(c.untuned.objective),
                 c.feasible ? "yes" : "no", held);
      if (c.converged == false) {
        warnings.push_back(fmt::format(
            "{}: not converged: its {} replicates' held-out objectives differ by more than the "
            "tolerance",
            name, c.replicates.size()));
      }
      if (!c.at_bound.empty()) {
        warnings.push_back(
            fmt::format("{}: at bound: {} within 0.1 % of an end of the range; widen "
                        "the range and tune again",
                        name, fmt::join(c.at_bound, ", ")));
      }
    }
  }
  for (const auto& section : tuned.sections) {
    if (!section.ranked_replicates) continue;
    fmt::print(out, "{}ranking by held-out objective {} under all {} replicates\n",
               several ? section.id + ": " : std::string(),
               section.same_ranking.value_or(false) ? "the same" : "NOT the same",
               *section.ranked_replicates);
  }
  for (const auto& warning : warnings) fmt::print(out, "warning: {}\n", warning);
  fmt::print(out, "\ntuned: {}\nhistory: {}\ncomparison: {}\nweb page: {}\n",
             (dir / "tuned.json").string(), (dir / "history.jsonl").string(),
             (dir / "comparison.md").string(), (dir / "index.html").string());
}

}  // namespace

int tune_command(const TuneOptions& options, std::ostream& out, std::ostream& err) {
  const auto fail = [&](const std::exception& error, int status) {
    fmt::print(err, "error: {}\n", error.what());
    return status;
  };
  try {
    refuse_conflicting_batch_options(options, options.merge, "history");
  } catch (const InputError& error) {
    return fail(error, kInvalidInput);
  }
  std::optional<BatchRanks> ranks;
  if (const int joined = join_batch_ranks(ranks, options.mpi, err); joined != kSuccess) {
    return joined;
  }
  const bool mpi = ranks->mpi();
  // Under MPI, rank 0 speaks for all: the others load the same suite and stay silent.
  const bool root = ranks->root();
  const auto all_agree = [&](int status) { return ranks->agree(status); };
  std::ostream& progress = err;
  const bool quiet = options.quiet || !root;

  TuningPlan plan;
  std::optional<BatchShard> shard;
  int status = kSuccess;
  try {
    if (!options.shard.empty()) {
      shard = parse_batch_shard(options.shard);
    }
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    TuningChoice choice;
    choice.sections = options.sections;
    choice.controllers = options.controllers;
    choice.replicates = static_cast<int>(options.replicates);
    plan = load_tuning_plan(options.suite_file, suite_options, choice);
  } catch (const InputError& error) {
    if (root) fmt::print(err, "error: {}\n", error.what());
    status = kInvalidInput;
  }
  if (all_agree(status) != kSuccess) return kInvalidInput;
  const std::filesystem::path dir =
      options.output_directory.empty()
          ? std::filesystem::path("results") / (plan.suite.name + "-tuning")
          : std::filesystem::path(options.output_directory);
  if (options.merge) {
    try {
      merge_tuning_shards(plan, dir, options.force, [&](const MergedTuning& merged) {
        write_whole_result(dir, merged.tuned, merged.timing, options.quiet, out);
      });
      return kSuccess;
    } catch (const InputError& error) {
      return fail(error, kInvalidInput);
    } catch (const std::exception& error) {
      return fail(error, kRunFailed);
    }
  }

  const auto tuned_file = dir / shard_file_name("tuned", ".json", shard);
  const auto history_file = dir / shard_file_name("history", ".jsonl", shard);
  const Json header = history_header(plan.suite, plan.declarations, shard);
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.lock_name = shard ? tuned_file.stem().string() : std::string();
  layout.journal = history_file;
  layout.outputs = {tuned_file};
  layout.batch = "tuning";
  layout.interrupted = [&]() -> std::optional<std::string> {
    if (std::filesystem::exists(tuned_file)) return std::nullopt;
    return std::string("the history of an interrupted tuning");
  };
  std::optional<BatchFolder> folder;
  // In this process each evaluation goes to the history as it ends, so a kill or a power cut
  // loses none (--resume); an MPI rank sends its lines with the unit.
  std::optional<JournalWriter> history;
  RecordedEvaluations recorded;
  if (root) {
    try {
      folder.emplace(layout, options.earlier_outputs());
      if (folder->resumes()) {
        ResumedHistory resumed = resume_history(history_file, header);
        history.emplace(std::move(resumed.journal));
        recorded = std::move(resumed.recorded);
      } else {
        history.emplace(JournalWriter::create(history_file, header, history_key(header)));
      }
    } catch (const std::exception& error) {
      fmt::print(err, "error: {}\n", error.what());
      status = kInvalidInput;
    }
  }
  if (all_agree(status) != kSuccess) return kInvalidInput;

  // The units of the batch this process runs: whole units, a job or a controller's
  // warm-started front, so that shards and ranks never split a front.
  std::vector<std::size_t> selected;
  std::size_t selected_jobs = 0;
  for (std::size_t u = 0; u < plan.units.size(); ++u) {
    if (!shard || shard->takes(u)) {
      selected.push_back(u);
      selected_jobs += plan.units[u].size();
    }
  }
  TuningUnitOptions unit_options;
  unit_options.jobs = options.jobs == 0 ? hardware_jobs() : options.jobs;
  unit_options.stop_requested = &StopOnSignals::requested();
  unit_options.recorded = &recorded;
  unit_options.history_header = &header;
  unit_options.collect_history = mpi;
  unit_options.on_evaluation = [&](const TuningJob& job, const CandidateEvaluation& evaluation,
                                   const Json& line) {
    if (mpi) return;
    history->append_signed(line);
    if (!quiet) {
      fmt::print(progress, "\r{}: evaluation {} ({}), objective {:.6g}{}   ", plan.job_name(job),
                 evaluation.index + 1, evaluation.stage, evaluation.objective,
                 evaluation.feasible ? "" : " infeasible");
    }
  };
  unit_options.on_job = [&](const TuningJob& job, const TuningJobResult& result) {
    if (quiet) return;
    const TuningOutcome& outcome = result.outcome;
    const std::string name = plan.job_name(job);
    fmt::print(progress,
               "{}{}: {} evaluations ({} from the history), {} training runs, {} stopped "
               "early ({} over the budget, {} unable to beat the best); training {:.1f} s, "
               "test cases {:.1f} s\n",
               mpi ? "" : "\n", name, outcome.evaluations, outcome.replayed, outcome.training_runs,
               outcome.stopped_by_budget + outcome.stopped_by_incumbent, outcome.stopped_by_budget,
               outcome.stopped_by_incumbent, result.training_seconds, result.test_seconds);
    if (!outcome.best.feasible) {
      fmt::print(progress,
                 "warning: no evaluated gains of '{}' meet the budget on every training "
                 "case; tuned.json gives the least violating ones\n",
                 name);
    }
  };
  // A unit's payload: per job its entry, its history lines (an MPI rank's) and its wall time,
  // or the error that ended the unit.
  const auto compute = [&](std::size_t u) {
    return unit_payload(tune_unit(plan, u, unit_options));
  };
  TuningResults results;
  const auto record = [&](std::size_t u, std::string&& payload) {
    const std::vector<FinishedTuningJob> finished = unit_of_payload(payload);
    for (const auto& job : finished) {
      for (const auto& line : job.history) history->append_signed(line);
    }
    results.add(plan, u, finished);
  };
  const StopOnSignals stop_on_signals;
  if (!root) {
    ranks->serve(compute, plan.suite.run_hash);
    return kSuccess;
  }
  try {
    // Units one after another here: each tunes its training cases on --jobs threads.
    ranks->dispatch(selected, 1, compute, record, &StopOnSignals::requested(), plan.suite.run_hash);
  } catch (const std::exception& error) {
    fmt::print(err, "\nerror: {}\n", error.what());
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }
  if (!results.errors.empty() || results.entries.size() != selected_jobs) {
    for (const auto& error : results.errors) fmt::print(err, "error: {}\n", error);
    if (StopOnSignals::requested()) fmt::print(err, "error: stopped by a signal\n");
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }

  const Json timing = tuning_timing(plan, results.seconds);
  if (!shard) {
    write_whole_result(dir, whole_tuned_document(plan, results.entries), timing, options.quiet,
                       out);
    return kSuccess;
  }
  Json document = tuned_document_of(plan, results.entries);
  document["shard"] = {shard->index, shard->count};
  document["sha256"] = shard_document_checksum(document);
  write_file_atomically(tuned_file, [&](std::ostream& file) { file << document.dump(1) << '\n'; });
  write_file_atomically(dir / shard_file_name("tuning-timing", ".json", shard),
                        [&](std::ostream& file) { file << timing.dump(1) << '\n'; });
  if (!options.quiet) {
    fmt::print(out,
               "shard {}/{}: {} of {} tuning jobs in {}\nwhen every shard has finished, join "
               "them with\n  ctrlbench tune {} --out {} --merge\n",
               shard->index, shard->count, selected_jobs, plan.jobs.size(), tuned_file.string(),
               options.suite_file, dir.string());
  }
  return kSuccess;
}

void register_tune_command(CommandLine& line) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App& tune =
      line.add("tune",
               "tune every controller of a suite's \"tuning\" section to the same budget on its "
               "training cases, then compare them on its held-out cases (DIR/tuned.json)",
               [options, &line] { return tune_command(*options, line.out, line.err); });
  add_batch_options(
      tune, *options,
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
  tune.add_option("--controllers", options->controllers,
                  "tune only these controllers of the tuning sections (comma-separated): each "
                  "one's result is the same as in a tuning of all")
      ->delimiter(',');
  tune.add_option("--sections", options->sections,
                  "tune only these sections of an array \"tuning\" (comma-separated ids; a "
                  "budget front's id selects all its points)")
      ->delimiter(',');
  tune.add_flag("--merge", options->merge,
                "join the finished shards in DIR into tuned.json, history.jsonl, comparison.md "
                "and index.html, the bytes one unsharded tuning writes");
  tune.add_option("--replicates", options->replicates,
                  "tune every job K times, from seeds seed, seed + 1, ... (every section's "
                  "\"replicates\"); the result is the best feasible replicate, and replicates "
                  "whose held-out objectives differ by more than the tolerance mark it not "
                  "converged")
      ->check(CLI::Range(1LL, kMaxReplicates));
  line.accept_plugins(tune);
}

}  // namespace ctrlbench::cli
