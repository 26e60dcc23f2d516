// The "tuning" section of a suite: which parameters of each controller are free, the objective,
// the budget every controller must meet, and the optimizer's settings. The cases come from two
// sweeps of the same suite, named by id: the training sweep, on which every controller is
// tuned, and the test sweep, on which the tuned controllers are compared and which no tuner
// sees. Both sweeps give every controller the same cases (common random numbers), and
// `ctrlbench run` on the suite runs them with the default gains: the untuned comparison.
// docs/tuning.md documents the section; read_tuning_definition checks it against the suite.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"
#include "core/params/name_table.hpp"
#include "core/suite/suite.hpp"
#include "falsification/falsify_definition.hpp"

namespace ctrlbench {

/// How a free parameter is searched: on its own scale, or on the log of it (gains that span
/// decades).
enum class ParameterScale { kLinear, kLog };
inline constexpr NameTable<ParameterScale, 2> kParameterScaleNames{{
    {ParameterScale::kLinear, "linear"},
    {ParameterScale::kLog, "log"},
}};

/// How one number per training case becomes one number for the candidate.
enum class CaseAggregate { kMean, kP95, kMax };
inline constexpr NameTable<CaseAggregate, 3> kCaseAggregateNames{{
    {CaseAggregate::kMean, "mean"},
    {CaseAggregate::kP95, "p95"},
    {CaseAggregate::kMax, "max"},
}};

/// One free parameter: a number parameter of the controller, or one entry of a joint vector
/// ("kp[1]"); a joint vector named whole takes the same value on every joint.
struct FreeParameter {
  std::string name;                  ///< as written: "kp" or "kp[1]"
  std::string parameter;             ///< the controller's parameter: "kp"
  std::optional<std::size_t> entry;  ///< the joint, for "kp[1]"
  double low = 0.0;
  double high = 0.0;
  ParameterScale scale = ParameterScale::kLinear;
  std::string unit;  ///< the parameter's unit, from its schema
};

struct ControllerTuning {
  std::string type;
  std::vector<FreeParameter> free;
};

/// A metric per case, aggregated over the cases: a term of the objective, or a budget.
struct CaseMetric {
  MetricColumn column;
  CaseAggregate aggregate = CaseAggregate::kMean;
  double weight = 1.0;   ///< objective terms: its weight in the sum
  double at_most = 0.0;  ///< budgets: the aggregate must not exceed it
  /// Budgets bounding each joint on its own ("at_most_per_joint": a datasheet's torque limits):
  /// the limit of each joint. The column then reads max_i value_i / limit_i, and at_most is 1.
  std::vector<double> at_most_per_joint;
  /// A budget front ("at_most": [b1, b2, ...], increasing): the section is tuned once per
  /// value (docs/tuning.md, Fronts). Empty once the section is expanded into its points.
  std::vector<double> front_at_most;
  std::string json_path;  ///< where the suite declares it, for messages
};

/// NLopt's algorithms, by the names the suite uses (docs/tuning.md says why these).
enum class GlobalAlgorithm { kIsres, kNone };
inline constexpr NameTable<GlobalAlgorithm, 2> kGlobalAlgorithmNames{{
    {GlobalAlgorithm::kIsres, "isres"},
    {GlobalAlgorithm::kNone, "none"},
}};
/// The local stage's method. BOBYQA and Subplex take bounds only, so they run inside NLopt's
/// augmented Lagrangian (AUGLAG), which carries the budgets' constraints; COBYLA takes them
/// itself. docs/tuning.md compares them on the battery of known optima.
enum class LocalAlgorithm { kCobyla, kBobyqa, kSubplex, kNone };
inline constexpr NameTable<LocalAlgorithm, 4> kLocalAlgorithmNames{{
    {LocalAlgorithm::kCobyla, "cobyla"},
    {LocalAlgorithm::kBobyqa, "bobyqa"},
    {LocalAlgorithm::kSubplex, "subplex"},
    {LocalAlgorithm::kNone, "none"},
}};

/// Replicates of one tuning job (OptimizerSettings::replicates): at most this many, and by
/// default a 1 % spread of their held-out objectives marks the job not converged.
inline constexpr long long kMaxReplicates = 100;
inline constexpr double kDefaultReplicateTolerance = 0.01;

struct OptimizerSettings {
  GlobalAlgorithm global = GlobalAlgorithm::kIsres;
  LocalAlgorithm local = LocalAlgorithm::kCobyla;
  long long global_evaluations = 0;  ///< candidates the global stage may evaluate
  long long local_evaluations = 0;   ///< candidates the local polish may evaluate
  long long population = 0;          ///< ISRES population; 0: NLopt's 20 (n + 1)
  std::uint64_t seed = 0;            ///< NLopt's random numbers, reset per controller
  /// Stops a controller's tuning after this many seconds (0: never). A stop by time depends on
  /// the machine, so tuned.json records it and is then not reproducible.
  double wall_time = 0.0;
  /// Each controller is tuned this many times, from seeds seed, seed + 1, ...; the result is
  /// the best feasible replicate by training objective (docs/tuning.md, Replicates).
  long long replicates = 1;
  /// Replicates whose held-out objectives differ by more than this fraction of the smallest
  /// mark the tuning "not converged".
  double replicate_tolerance = kDefaultReplicateTolerance;
};

/// The confidence of a certificate's violation bounds by default, and the most rounds of a
/// counterexample-guided tuning.
inline constexpr double kDefaultCertifyConfidence = 0.95;
inline constexpr long long kMaxRobustRounds = 20;

/// A section's "certify" (and "robust"): after tuning, each budget of aggregate max, a claim on
/// every case, is falsified over the support of the test sweep's distribution, the box of its
/// random axes (falsification/falsifier.hpp); docs/tuning.md, Certify.
struct CertifySettings {
  SearchSettings search;  ///< the falsify search of each budget (early stopping off)
  double confidence = kDefaultCertifyConfidence;  ///< 1 - beta of the violation bounds
  /// "robust": {"rounds": R}: counterexample-guided tuning, at most R rounds of tuning again
  /// with the worst cases found added to the training cases; 0 for a plain certificate.
  long long robust_rounds = 0;
  std::vector<RandomAxis> box;  ///< the test sweep's random axes
};

/// A section that is one point of a budget front: the section written in the suite, tuned
/// with one value of its budget's "at_most" array. The points run from the tightest budget to
/// the loosest, and with warm starts each starts from its tighter neighbour's optimum, which
/// its looser budget admits (docs/tuning.md, Fronts).
struct FrontPoint {
  std::string id;          ///< the section as written; the point's own id is "ID-VALUE"
  std::size_t budget = 0;  ///< the index of the budget whose bound varies
  double at_most = 0.0;    ///< this point's bound
  std::size_t point = 0;   ///< 0-based, in increasing bound
  std::size_t points = 0;
  bool warm_start = true;  ///< from the previous point's optimum (not for the first)
  std::string warm_from;   ///< the id of the point it starts from ("" for none)
};

/// One section of a suite's "tuning": a set of controllers tuned to one objective and one
/// budget. A suite may hold several (an array), for example the same controllers under a
/// budget constraint and under an actuator limit; each controller of each section is a tuning
/// job of its own.
struct TuningDefinition {
  std::string id;              ///< names the section in tuned.json; "tuning" for a lone object
  std::string description;     ///< as written ("" for none)
  std::string json_path;       ///< "tuning", or "tuning[1]" in an array
  std::string training_sweep;  ///< id of the sweep whose runs are the training cases
  std::string test_sweep;      ///< id of the held-out sweep
  std::vector<ControllerTuning> controllers;
  std::vector<CaseMetric> objective;  ///< the weighted sum of these terms is minimised
  std::vector<CaseMetric> budget;     ///< every one must hold
  /// A settling time of a case that never settled counts as the horizon plus this [s].
  double unsettled_penalty = 1.0;
  OptimizerSettings optimizer;
  /// A training run ends as soon as its candidate has broken a budget or can no longer beat the
  /// best candidate so far (tuning/early_stop.hpp); false runs every case to its horizon.
  bool early_stopping = true;
  std::optional<FrontPoint> front;         ///< set when the section is a point of a budget front
  std::optional<CertifySettings> certify;  ///< "certify" or "robust" given
  /// "variant_of": the id of another section of the array with the same training and test
  /// sweeps, tuned here with other settings (robust tuning beside a plain one, say). Both land
  /// in tuned.json; `ctrlbench run` applies the other one unless --section names this one.
  std::string variant_of;
};

/// \brief Reads and checks every section of `tuning` (the suite's "tuning" value: one section,
/// or an array of sections with distinct ids) against `suite`: the sweeps exist and hold one
/// run per controller and case, the training and test cases share no seed, every free parameter
/// is a number of its controller's schema with bounds inside its range, every metric is
/// declared, every budget is positive. A section with a budget front becomes one section per
/// bound, in increasing order (FrontPoint). Throws InputError naming the JSON path.
std::vector<TuningDefinition> read_tuning_sections(const nlohmann::json& tuning,
                                                   const Suite& suite);

/// \brief One section, at JSON path `path` ("tuning" or "tuning[1]"); as read_tuning_sections,
/// but a budget front stays one definition (its bounds in `front_at_most`, the first in
/// `at_most`): read_tuning_sections expands it into its points.
TuningDefinition read_tuning_definition(const nlohmann::json& section, const Suite& suite,
                                        const std::string& path = "tuning");

/// \brief "at_most_per_joint" of a budget or a falsify requirement: one limit > 0 per joint, for a
/// metric with a value per joint. Throws InputError at `metric_path` for a metric without one
/// (naming those that have one), and at `limits_path` for a limit list that is not one.
std::vector<double> read_joint_limits(const MetricColumn& column, const nlohmann::json& limits,
                                      const std::string& metric_path,
                                      const std::string& limits_path);

/// The training (or test) runs of `definition`, per controller in the order of
/// `definition.controllers`, each in sample order.
std::vector<std::vector<const RunSpec*>> runs_per_controller(const TuningDefinition& definition,
                                                             const Suite& suite,
                                                             const std::string& sweep_id);

}  // namespace ctrlbench
