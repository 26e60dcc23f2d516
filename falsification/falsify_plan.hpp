// A suite's falsification as a plan of jobs: its "falsify" sections read and checked once, and
// one job per (section, nominal run, requirement), a nominal run being a grid point of the
// section's sweep (its runs before the sweep's random draws). A job is replicated searches and,
// beside each, a random sampling of the same budget (falsification/falsifier.hpp). The documents
// made of the jobs' results: falsified.json, and counterexamples.json, a suite whose runs are the
// worst cases that broke a requirement, so that `ctrlbench run counterexamples.json --only ID`
// replays one with its time series. `ctrlbench falsify` stands on it (docs/falsification.md).
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/suite.hpp"
#include "falsification/falsifier.hpp"
#include "falsification/falsify_definition.hpp"
#include "tuning/tuned_parameters.hpp"

namespace ctrlbench {

/// Which part of a suite's falsification to run: all of it by default.
struct FalsifyChoice {
  std::vector<std::string> sections;     ///< section ids; empty: all
  std::vector<std::string> controllers;  ///< controller types; empty: all
  /// How the caller names the two lists in messages.
  std::string sections_option = "--sections";
  std::string controllers_option = "--controllers";
  /// The gains the searched controllers run with: a tuned file's (--params, or the suite's
  /// "tuned"), applied to the sweep's runs as `run` applies them, or the runs' own.
  TunedGainsSource gains;
};

struct FalsifyJob {
  std::size_t section = 0;
  std::size_t requirement = 0;
  std::string nominal_id;  ///< the grid point's run id ("bounds.aptbc")
  std::string controller;
  /// The run as the suite writes it, defaults merged; with tuned gains, its controller's
  /// parameters are those the tuned file set in the sweep's runs.
  nlohmann::json nominal;
  nlohmann::json resolved;  ///< the same with every default filled in
};

/// Not copyable: the jobs' targets point into its sections.
struct FalsifyPlan {
  FalsifyPlan() = default;
  FalsifyPlan(FalsifyPlan&&) = default;
  FalsifyPlan& operator=(FalsifyPlan&&) = default;
  FalsifyPlan(const FalsifyPlan&) = delete;
  FalsifyPlan& operator=(const FalsifyPlan&) = delete;
  ~FalsifyPlan() = default;

  Suite suite;
  std::filesystem::path base_directory;  ///< the suite file's folder
  std::vector<FalsifyDefinition> sections;
  std::vector<FalsifyJob> jobs;

  /// "SECTION/RUN: REQUIREMENT", as progress lines and messages name a job.
  std::string job_name(const FalsifyJob& job) const;
  /// The id of a job's counterexample run: "SECTION.RUN.rK" (requirement K, from 1).
  std::string counterexample_id(const FalsifyJob& job) const;
  /// What the job's searches run.
  FalsifyTarget target(const FalsifyJob& job) const;
  /// A case's run JSON read as the suite reads its runs (its folder, its limits).
  RunSpec read_run(const nlohmann::json& run) const;
};

/// The grid points of sweep `sweep_id` of `suite` as runs the suite would write them: the sweep
/// without its random axes, each point's run before its random draws.
std::vector<SweepRun> sweep_grid_points(const Suite& suite, const std::string& sweep_id);

/// \brief The suite in `file` read with its falsify sections, `choice` applied. Throws
/// InputError (with the file and line where known) for a suite without a "falsify" section, a
/// section that does not check, an axis whose low or high a run refuses, a declared_bound
/// requirement on a controller that declares none or a horizon that ends before it, or a choice
/// the suite does not have.
FalsifyPlan load_falsify_plan(const std::string& file, const SuiteOptions& options,
                              const FalsifyChoice& choice);

/// What one job found: each replicate's search and, beside it, its random sampling.
struct FalsifyJobResult {
  std::vector<SearchOutcome> searches;
  std::vector<SearchOutcome> sampled;  ///< empty without a random baseline

  /// The outcome whose worst case has the lowest margin, of the searches and the samplings (a
  /// search on a tie); null when no case ran. A case the sampling found breaks the requirement
  /// as surely as one the search found.
  const SearchOutcome* worst() const;
  /// Whether any search or sampling found a violation.
  bool violated() const;
};

/// Which search a case belongs to: the job's counterexample id, the replicate (from 0), and
/// "search" or "random" (the random baseline).
using FalsifySearchKey = std::tuple<std::string, long long, std::string>;

/// The recorded cases of each search, in the order they ran (an interrupted falsification's).
using RecordedCases = std::map<FalsifySearchKey, std::vector<FalsifyCase>>;

/// What a job writes down as it runs, and what an interrupted run of it recorded.
struct FalsifyJobLog {
  const RecordedCases* recorded = nullptr;  ///< replayed in place of running (CaseLog)
  /// Each case run, with its search; called on the thread that runs the job.
  std::function<void(const FalsifySearchKey&, const FalsifyCase&)> on_case;
  const std::atomic<bool>* stop_requested = nullptr;
};

/// \brief The replicates of a search of `target` (seeds seed, seed + 1, ... of its settings),
/// each followed by its random baseline when the settings ask for one; `id` names the searches'
/// cases in `log`.
FalsifyJobResult search_with_baseline(const FalsifyTarget& target, const std::string& id,
                                      const FalsifyJobLog& log = {});

/// \brief Runs job `job` of `plan`: search_with_baseline of its target.
FalsifyJobResult run_falsify_job(const FalsifyPlan& plan, std::size_t job,
                                 const FalsifyJobLog& log = {});

/// \brief What one job found, as falsified.json records it: {"violated", "success", "worst"
/// (its case, found_by, seed, evaluation, counterexample: `counterexample_id` when it broke the
/// requirement, else null), "replicates", "random"}.
nlohmann::json falsify_result_json(const FalsifyTarget& target, const FalsifyJobResult& found,
                                   const std::string& counterexample_id);

/// \brief falsified.json of the plan's jobs, `results` in job order: per section its box and
/// search, per job the worst case found, whether it broke the requirement, the replicates and the
/// random baseline.
nlohmann::json falsified_document(const FalsifyPlan& plan,
                                  const std::vector<FalsifyJobResult>& results);

/// \brief counterexamples.json: a suite of the jobs' worst cases that broke their requirement,
/// to be written into `out_dir` (relative plugin and plant file paths are rewritten from the
/// suite's folder to it). Null when no job found a violation.
nlohmann::json counterexample_suite(const FalsifyPlan& plan,
                                    const std::vector<FalsifyJobResult>& results,
                                    const std::filesystem::path& out_dir);

}  // namespace ctrlbench
