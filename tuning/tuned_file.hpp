// tuned.json as the programs that read it see it: one typed value, read once. The file's shape
// is declared in tuning/tuned_shape.hpp and checked by read_tuned_document; tuned_file_of turns
// the checked document into these types, so that the tables, the fronts, the web page, `plot`
// and the commands read fields, never string keys. docs/tuning.md, "tuned.json", says what each
// member means.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// A random axis of a sweep's cases, as declared: {path, distribution, apply, low/high or
/// mean/std}.
struct TunedCaseAxis {
  std::string path;
  std::string distribution;
  std::string apply;  ///< "add" or "scale"; "" when not given
  std::optional<double> low, high, mean, std;
};

/// The cases of a tuning's training or test sweep.
struct TunedCases {
  std::string sweep;
  std::uint64_t cases = 0;            ///< per controller
  std::optional<std::uint64_t> seed;  ///< none: a sweep without random samples
  std::vector<TunedCaseAxis> random;
};

/// A term of the objective ({metric, aggregate, weight}) or a budget ({metric, aggregate,
/// at_most or at_most_per_joint}).
struct TunedCaseMetric {
  std::string metric;
  std::string aggregate;
  double weight = 1.0;                    ///< objective terms
  double at_most = 0.0;                   ///< budgets on the whole value
  std::vector<double> at_most_per_joint;  ///< budgets per joint; empty otherwise
  bool per_joint() const { return !at_most_per_joint.empty(); }
};

struct TunedSearchRange {
  std::string name;
  double low = 0.0, high = 0.0;
  std::string scale;  ///< "linear" or "log"
};

struct TunedOptimizer {
  std::string global, local;
  std::uint64_t global_evaluations = 0, local_evaluations = 0;
  std::uint64_t seed = 0;
  std::optional<double> replicate_tolerance;  ///< a tuning with replicates has one
};

/// The point of a budget front a section is.
struct TunedFrontPoint {
  std::string id;
  std::string metric;
  std::size_t budget = 0;  ///< the index of the section's budget the front varies
  double at_most = 0.0;
};

/// A budget's value over some cases; the held-out ones also say how far and how often it was
/// exceeded.
struct TunedBudgetResult {
  std::optional<double> value;  ///< none: a case failed
  std::optional<double> worst_excess;
  std::uint64_t cases_over = 0;
};

/// The mean of a held-out metric over the test cases.
struct TunedMetricMean {
  std::string label, unit;
  std::optional<double> mean;
  std::optional<std::uint64_t> settled;  ///< settling times: over the cases that settled
  std::uint64_t cases = 0;
};

/// One set of gains on the test cases (tuning/held_out_metrics.hpp).
struct TunedHeldOut {
  std::optional<double> objective;
  std::optional<std::pair<double, double>> objective_interval;  ///< 95 % bootstrap interval
  std::uint64_t cases = 0, failed_cases = 0;
  std::vector<TunedBudgetResult> budget;  ///< per budget of the section
  std::vector<TunedMetricMean> metrics;

  /// The cases on which budget `b` held: those that finished within it (a case over the
  /// budget, or one that failed, did not).
  std::uint64_t cases_held(std::size_t b) const;
};

struct TunedReplicate {
  std::uint64_t seed = 0;
  std::optional<double> training_objective, test_objective;
  bool feasible = false;
};

/// Why an optimizer stage stopped.
struct TunedStage {
  std::string stage, algorithm, stopped;
  std::uint64_t evaluations = 0, restarts = 0;
};

/// A tuned budget's certificate: the worst case a search found over the test distribution's
/// support, and the held-out violations with their exact upper bound.
struct TunedCertificate {
  std::size_t budget = 0;
  std::string requirement;
  bool violated = false;
  std::optional<double> worst_value;
  std::optional<double> worst_margin;
  nlohmann::json worst_inputs;  ///< by axis path
  std::uint64_t held_out_cases = 0, held_out_violations = 0;
  double upper_bound = 1.0;  ///< of the violation probability, at `confidence`
  double confidence = 0.95;
  std::optional<double> epsilon_if_convex;
};

/// A robust tuning's rounds, and the held-out violations of its first and last gains.
struct TunedRobust {
  std::uint64_t rounds = 0;  ///< after the first tuning
  std::string ended;
  std::vector<std::uint64_t> first_violations, last_violations;  ///< per budget
};

struct TunedController {
  std::string type;
  std::map<std::string, double> free;  ///< the tuned free parameters
  bool feasible = false;               ///< the budget held on every training case
  std::uint64_t evaluations = 0;
  std::vector<std::string> at_bound;  ///< free parameters that ended on a bound of their range
  std::optional<bool> converged;      ///< with replicates: whether they agreed
  std::optional<double> replicate_spread;
  std::vector<TunedReplicate> replicates;
  std::vector<TunedStage> stages;
  std::vector<std::optional<double>> convergence;  ///< best feasible objective per evaluation
  std::uint64_t local_from_evaluation = 0;         ///< 0: no local stage
  std::optional<double> training_objective;
  std::vector<TunedBudgetResult> training_budget;
  TunedHeldOut tuned, untuned;  ///< on the test cases
  std::uint64_t training_runs = 0;
  std::uint64_t stopped_over_budget = 0, stopped_by_incumbent = 0;
  std::vector<TunedCertificate> certificates;  ///< with "certify": per budget of aggregate max
  std::optional<TunedRobust> robust;
};

struct TunedSection {
  std::string id;
  std::string description;
  std::map<std::string, std::vector<TunedSearchRange>> search;  ///< by controller type
  TunedCases training, test;
  std::vector<TunedCaseMetric> objective;
  std::vector<TunedCaseMetric> budget;
  TunedOptimizer optimizer;
  bool early_stopping = true;
  std::optional<TunedFrontPoint> front;
  /// The section whose alternative this one is ("variant_of"; "" for none): `run` applies it
  /// only when --section names it.
  std::string variant_of;
  std::optional<std::uint64_t> ranked_replicates;  ///< replicate_ranking.replicates
  std::optional<bool> same_ranking;                ///< replicate_ranking.same_ranking
  std::vector<TunedController> controllers;
  /// The declaration as the file gives it (objective, budget, optimizer, early_stopping), for
  /// a page that shows it verbatim.
  nlohmann::json declared;
};

struct TunedFile {
  std::string suite_name, suite_sha256, suite_run_hash;
  std::vector<TunedSection> sections;

  /// The section `id`, or nullptr.
  const TunedSection* section(const std::string& id) const;
};

/// \brief The typed value of a tuned.json that read_tuned_document (or checked_tuned_document)
/// has checked against its shape. On anything else the behaviour is that of nlohmann::json's
/// at(): an exception.
TunedFile tuned_file_of(const nlohmann::json& checked);

/// \brief read_tuned_document, then tuned_file_of. Throws InputError naming the file and line.
TunedFile read_tuned_file(const std::filesystem::path& file);

}  // namespace ctrlbench
