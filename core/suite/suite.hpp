// Suite files: a list of runs, each a plant, a controller, a reference, a disturbance, an initial
// state and simulation settings, with shared settings given once under "defaults".
// Reading a suite validates everything (keys, types, ranges, names, step divisibility) before
// any run starts; the format is documented in docs/suite-format.md. One run is read by
// core/suite/run_reader.hpp; this layer adds what belongs to the suite: its plugins, "defaults",
// sweeps, unique ids, limits and the hash of what it runs.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/run_limits.hpp"
#include "core/suite/run_spec.hpp"
#include "core/sweep/sweep_definition.hpp"

namespace ctrlbench {

struct Suite {
  std::string name;
  std::string description;
  std::string file;                  ///< as given on the command line
  std::string sha256;                ///< of the file's bytes
  std::vector<std::string> plugins;  ///< the "plugins" entries, as given
  std::vector<SweepDefinition> sweeps;
  /// The "tuning" section as written (null without one): `ctrlbench tune` reads it
  /// (tuning/tuning_definition.hpp); running the suite does not.
  nlohmann::json tuning;
  /// The "falsify" section as written (null without one): `ctrlbench falsify` reads it
  /// (falsification/falsify_definition.hpp); running the suite does not.
  nlohmann::json falsify;
  /// The "defaults" object as written, and the limits every run was read with: what a run made
  /// after the suite was read (a falsify search's case) is read with too.
  nlohmann::json defaults;
  RunLimits limits;
  /// The "tuned" file, relative to the working directory ("" without one): `ctrlbench run`
  /// applies its gains unless told otherwise (tuning/tuned_parameters.hpp).
  std::string tuned_file;
  /// Which tuned file set the runs' gains (null: none), as the report's provenance records it:
  /// {"file" (its name), "sha256", "sections": [{"id", "sweeps", "controllers": {type:
  /// {"feasible", "at_bound", "converged"}}}]}, so that a comparison of the runs can say when
  /// gains never met their budget (tuning/tuned_parameters.hpp sets it).
  nlohmann::json tuned_provenance;
  std::vector<RunSpec> runs;  ///< the "runs" entries, then each sweep's runs in order
  /// SHA-256 of every run with its defaults filled in: two suites with the same run_hash run
  /// the same simulations, however their files are written.
  std::string run_hash;

  const RunSpec* find(const std::string& id) const;
  std::vector<std::string> ids() const;
};

/// The most runs a suite may expand to unless the user raises it (`ctrlbench run --max-runs`): a
/// typo in a sweep's count should not start a week of computing.
inline constexpr std::size_t kDefaultMaxRuns = 100000;

/// How a suite is read: the bounds on what it may ask for, and what it may make ctrlbench do.
/// Every bound is checked before anything runs; docs/hardening.md gives the defaults and why.
struct SuiteOptions {
  std::size_t max_runs = kDefaultMaxRuns;  ///< runs the suite may expand to (--max-runs)
  /// Bounds on one run, from the suite's "limits" object unless set here (the command line's
  /// --max-steps and --max-log-mb); 0: the suite's value, or the default.
  double max_steps = 0.0;
  double max_log_megabytes = 0.0;
  /// The "plugins" a suite file names are loaded (their code runs at load time) only with the
  /// user's consent (--allow-suite-plugins); never under --dry-run.
  bool allow_suite_plugins = false;
  bool load_plugins = true;
};

/// A command's own checks of a suite it has read (`ctrlbench tune` checks the "tuning" section);
/// an InputError it throws gets the file and line like the suite reader's own.
using SuiteCheck = std::function<void(const Suite&)>;

/// \brief Reads, parses and validates a suite file, then runs `check` on it. Throws InputError
/// naming the file, the line, the JSON path and the allowed values.
Suite load_suite(const std::filesystem::path& file, const SuiteOptions& options = {},
                 const SuiteCheck& check = {});

/// \brief One run from its JSON object (the format of an entry of a suite's "runs"), validated
/// and resolved exactly as a suite's run is, and checked against `limits`. Relative "file"
/// parameters start at `base_directory`; `file` names the source in messages. Throws InputError.
RunSpec parse_run(const nlohmann::json& run, const std::string& file,
                  const std::filesystem::path& base_directory = {}, const RunLimits& limits = {});

/// SHA-256 of every run with its defaults filled in (Suite::run_hash).
std::string suite_run_hash(const std::vector<RunSpec>& runs);

/// \brief Validates already-parsed suite JSON; `file` is used in messages only.
Suite parse_suite(const nlohmann::json& document, const std::string& file,
                  const SuiteOptions& options = {});

}  // namespace ctrlbench
