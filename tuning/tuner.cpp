#include "tuning/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "core/execute/parallel_runs.hpp"
#include "core/metrics/sample_statistics.hpp"
#include "core/sim/simulator.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

double aggregate(std::vector<double> values, CaseAggregate how) {
  switch (how) {
    case CaseAggregate::kMean:
      return sample_statistics(values).mean;
    case CaseAggregate::kP95:
      std::sort(values.begin(), values.end());
      return quantile_of_sorted(values, 0.95);
    case CaseAggregate::kMax:
      return *std::max_element(values.begin(), values.end());
  }
  return 0.0;
}

/// The value one case gives a metric: its number, or for a run that never settled the horizon
/// plus the penalty.
double case_value(const CaseMetric& metric, const Json& metrics, double horizon, double penalty) {
  const MetricValue value = metric.column.read(metrics);
  if (value.kind == MetricValue::Kind::kValue) return value.value;
  if (value.kind == MetricValue::Kind::kUnsettled) return horizon + penalty;
  throw std::runtime_error(fmt::format("the run has no metric '{}' (tuning needs it on every case)",
                                       metric.column.name));
}

/// Thrown when a stage asks for an evaluation past its budget: the stage ends there.
struct EvaluationsSpent {};

/// The optimizer's side: evaluates candidates (or replays them), keeps the best.
class CandidateEvaluator {
 public:
  CandidateEvaluator(const TuningDefinition& definition, std::size_t controller_index,
                     const std::vector<const RunSpec*>& training, const TunerOptions& options)
      : definition_(definition),
        tuning_(definition.controllers[controller_index]),
        training_(training),
        options_(options) {}

  const CandidateEvaluation& evaluate(const double* x) {
    std::vector<double> values(tuning_.free.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = value_at(tuning_.free[i], x[i]);
    // NLopt asks for the objective and then each constraint at the same point. A point the
    // global stage scored on runs stopped early is run again in full for a stage that may not
    // see truncated values (a model-based local method would fit its models to lower bounds).
    if (const auto it = cache_.find(values); it != cache_.end()) {
      if (watched_ || it->second.complete()) return it->second;
      it->second = recorded_or_run(values, false);
      if (has_best_ && best_.values == values) best_ = it->second;  // its true numbers
      consider(it->second);
      return it->second;
    }
    CandidateEvaluation evaluation = recorded_or_run(values, watched_);
    consider(evaluation);
    return cache_.emplace(values, std::move(evaluation)).first->second;
  }

  /// The best candidate evaluated again with every case run to its horizon, when some of its
  /// runs were stopped early: the least violating candidate of an infeasible tuning is then
  /// reported with its true numbers rather than the lower bounds it was ranked by.
  void complete_best() {
    if (!has_best_ || best_.complete()) return;
    const std::string stage = std::exchange(stage_, "final");
    best_ = recorded_or_run(best_.values, false);
    stage_ = stage;
    convergence_.push_back(best_.feasible ? Json(best_.objective) : Json());
  }

  void set_stage(std::string stage) { stage_ = std::move(stage); }
  /// The stage may evaluate until evaluations() reaches `limit`.
  void set_limit(long long limit) { limit_ = limit; }
  /// Whether the stage's evaluations may stop runs early: the rank-based global stage may, the
  /// local stage never.
  void set_watched(bool watched) { watched_ = watched; }
  void set_spent() { spent_ = true; }
  /// Whether the last stage ended on its budget; clears the mark.
  bool take_spent() { return std::exchange(spent_, false); }
  void fail(std::exception_ptr failure) { failure_ = std::move(failure); }
  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  long long evaluations() const { return evaluations_; }
  long long replayed() const { return replayed_; }
  long long stopped_by_budget() const { return stopped_by_budget_; }
  long long stopped_by_incumbent() const { return stopped_by_incumbent_; }
  bool has_best() const { return has_best_; }
  /// Counts the changes of the best candidate: a stage compares it before and after a run.
  long long best_serial() const { return best_serial_; }
  const CandidateEvaluation& best() const { return best_; }
  const std::vector<Json>& convergence() const { return convergence_; }
  const TuningDefinition& definition() const { return definition_; }

 private:
  /// The next evaluation: from the replayed history, or run (watched for an early stop when
  /// `watched`) and handed to on_evaluation.
  CandidateEvaluation recorded_or_run(const std::vector<double>& values, bool watched) {
    if (options_.stop_requested != nullptr && options_.stop_requested->load()) {
      throw std::runtime_error("stopped by a signal; --resume continues from the history");
    }
    // NLopt's own count is of its calls, and AUGLAG's overshoots; the stage's budget is of
    // evaluations, and the same for every method.
    if (evaluations_ >= limit_) throw EvaluationsSpent();
    CandidateEvaluation evaluation;
    const auto index = static_cast<std::size_t>(evaluations_);
    if (index < options_.replay.size()) {
      evaluation = options_.replay[index];
      if (evaluation.values != values || evaluation.stage != stage_) {
        throw std::runtime_error(fmt::format(
            "the history's evaluation {} of '{}' is of other gains than the tuner asks for: the "
            "history is of another suite, seed or build",
            index, tuning_.type));
      }
      ++replayed_;
    } else {
      evaluation = run_cases(values, watched);
      evaluation.values = values;
      evaluation.index = evaluations_;
      evaluation.replicate = options_.replicate;
      evaluation.round = options_.round;
      evaluation.stage = stage_;
      if (options_.on_evaluation) options_.on_evaluation(evaluation);
    }
    ++evaluations_;
    stopped_by_budget_ += evaluation.stopped_by_budget;
    stopped_by_incumbent_ += evaluation.stopped_by_incumbent;
    return evaluation;
  }

  /// Every training case with `values`, each watched for an early stop when the definition
  /// allows one; the incumbent is the best feasible objective before this candidate.
  CandidateEvaluation run_cases(const std::vector<double>& values, bool watched) const {
    const std::vector<RunSpec> cases = with_free_values(tuning_, training_, values);
    std::vector<std::unique_ptr<CaseWatch>> watches;
    if (watched && can_stop_early(definition_)) {
      const std::optional<double> incumbent =
          has_best_ && best_.feasible ? std::optional<double>(best_.objective) : std::nullopt;
      for (const RunSpec& run : cases) {
        watches.push_back(std::make_unique<CaseWatch>(definition_, cases.size(), incumbent,
                                                      Simulator(run.settings).expected_samples()));
      }
    }
    // The cases in lockstep groups (core/execute/parallel_runs.hpp): the results of each alone.
    std::vector<const RunSpec*> specs;
    for (const RunSpec& run : cases) specs.push_back(&run);
    std::vector<RunWatch*> run_watches;
    for (const auto& watch : watches) run_watches.push_back(watch.get());
    const std::vector<RunResult> results = execute_runs(specs, options_.jobs, {}, run_watches);
    return evaluate_results(definition_, cases, results, watches.empty() ? nullptr : &watches);
  }

  /// Feasible beats infeasible; then the lower objective. Between infeasible ones, fewer failed
  /// cases win, then the smaller violation. A candidate stopped for the incumbent has an
  /// objective above it, so it never wins; one stopped over the budget is ranked by the excess
  /// seen at the stop (complete_best gives the winner its true numbers).
  void consider(const CandidateEvaluation& candidate) {
    if (!has_best_ || candidate.better_than(best_, definition_)) {
      best_ = candidate;
      has_best_ = true;
      ++best_serial_;
    }
    convergence_.push_back(best_.feasible ? Json(best_.objective) : Json());
  }

  const TuningDefinition& definition_;
  const ControllerTuning& tuning_;
  const std::vector<const RunSpec*>& training_;
  const TunerOptions& options_;
  std::map<std::vector<double>, CandidateEvaluation> cache_;
  std::string stage_ = "global";
  bool watched_ = true;
  bool spent_ = false;
  long long limit_ = std::numeric_limits<long long>::max();
  long long evaluations_ = 0;
  long long replayed_ = 0;
  long long stopped_by_budget_ = 0;
  long long stopped_by_incumbent_ = 0;
  bool has_best_ = false;
  long long best_serial_ = 0;
  CandidateEvaluation best_;
  std::vector<Json> convergence_;
  std::exception_ptr failure_;
};

struct ConstraintData {
  CandidateEvaluator* evaluator;
  std::size_t budget;  ///< index into the budget; SIZE_MAX: the failed-cases constraint
};

/// NLopt's C++ wrapper turns an exception in a callback into a bare "nlopt failure": the
/// evaluator keeps it, and run_stage rethrows it once NLopt has stopped.
template <class Compute>
double guarded(CandidateEvaluator& evaluator, const Compute& compute) {
  try {
    return compute();
  } catch (const EvaluationsSpent&) {
    evaluator.set_spent();
    throw nlopt::forced_stop();
  } catch (...) {
    evaluator.fail(std::current_exception());
    throw nlopt::forced_stop();
  }
}

double objective_callback(unsigned, const double* x, double*, void* data) {
  auto& evaluator = *static_cast<CandidateEvaluator*>(data);
  return guarded(evaluator, [&] { return evaluator.evaluate(x).objective; });
}

/// <= 0 when it holds: the budget's relative excess, (aggregate - at_most) / at_most, or the
/// count of failed cases.
double constraint_callback(unsigned, const double* x, double*, void* data) {
  const auto* constraint = static_cast<const ConstraintData*>(data);
  CandidateEvaluator& evaluator = *constraint->evaluator;
  return guarded(evaluator, [&] {
    const CandidateEvaluation& evaluation = evaluator.evaluate(x);
    if (constraint->budget == std::numeric_limits<std::size_t>::max()) {
      return static_cast<double>(evaluation.failed_cases);
    }
    const double at_most = evaluator.definition().budget[constraint->budget].at_most;
    const double value = evaluation.budget[constraint->budget];
    return std::isnan(value) ? 1.0 : (value - at_most) / at_most;
  });
}

/// Why NLopt ended a run, by the names tuned.json records (StageReport::stopped).
std::string stop_reason(nlopt::result result) {
  switch (result) {
    case nlopt::MAXEVAL_REACHED:
      return "evaluations";
    case nlopt::MAXTIME_REACHED:
      return "wall_time";
    case nlopt::XTOL_REACHED:
      return "step_tolerance";
    case nlopt::FTOL_REACHED:
      return "value_tolerance";
    default:
      return "converged";
  }
}

/// The local stage's first step on the unit cube (a tenth of each range), and the smallest
/// first step a restart takes before the stage counts as converged.
constexpr double kLocalFirstStep = 0.1;
constexpr double kLocalSmallestStep = 1e-3;

/// Runs one NLopt stage from `x` (on the unit cube) and says why it ended; NLopt's own stops
/// (budget, tolerance, round-off) end the stage normally, errors of the evaluation propagate.
/// A local method starts with steps of `step` and stops when they fall below step / 1000.
std::string run_stage(nlopt::algorithm algorithm, long long max_evaluations, double seconds,
                      long long population, double step, CandidateEvaluator& evaluator,
                      std::vector<double>& x) {
  const auto n = static_cast<unsigned>(x.size());
  const bool augmented = algorithm == nlopt::LN_BOBYQA || algorithm == nlopt::LN_SBPLX;
  nlopt::opt optimizer(augmented ? nlopt::AUGLAG : algorithm, n);
  optimizer.set_lower_bounds(std::vector<double>(n, 0.0));
  optimizer.set_upper_bounds(std::vector<double>(n, 1.0));
  optimizer.set_min_objective(objective_callback, &evaluator);
  std::vector<ConstraintData> constraints;
  constraints.push_back({&evaluator, std::numeric_limits<std::size_t>::max()});
  for (std::size_t b = 0; b < evaluator.definition().budget.size(); ++b) {
    constraints.push_back({&evaluator, b});
  }
  for (auto& constraint : constraints) {
    optimizer.add_inequality_constraint(constraint_callback, &constraint, 0.0);
  }
  optimizer.set_maxeval(static_cast<int>(max_evaluations));
  if (seconds > 0.0) optimizer.set_maxtime(seconds);
  if (algorithm == nlopt::GN_ISRES && population > 0) {
    optimizer.set_population(static_cast<unsigned>(population));
  }
  const std::vector<double> first_step(n, step), tolerance(n, step * 1e-3);
  if (augmented) {
    // AUGLAG carries the constraints; the bound-constrained method minimises each Lagrangian.
    nlopt::opt inner(algorithm, n);
    inner.set_initial_step(first_step);
    inner.set_xtol_abs(tolerance);
    optimizer.set_local_optimizer(inner);
    optimizer.set_xtol_abs(tolerance);
  } else if (algorithm != nlopt::GN_ISRES) {
    optimizer.set_initial_step(first_step);
    optimizer.set_xtol_abs(tolerance);
  }
  double value = 0.0;
  try {
    return stop_reason(optimizer.optimize(x, value));
  } catch (const nlopt::roundoff_limited&) {
    // The local stage cannot improve further at double precision: a normal end.
    return "round_off";
  } catch (const nlopt::forced_stop&) {
    evaluator.rethrow_failure();
    if (evaluator.take_spent()) return "evaluations";
    throw std::runtime_error("the optimizer stopped without a reason");
  } catch (...) {
    evaluator.rethrow_failure();
    throw;
  }
}

nlopt::algorithm nlopt_local(LocalAlgorithm local) {
  switch (local) {
    case LocalAlgorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case LocalAlgorithm::kSubplex:
      return nlopt::LN_SBPLX;
    default:
      return nlopt::LN_COBYLA;
  }
}

}  // namespace

Json StageReport::to_json() const {
  return {{"stage", stage},
          {"algorithm", algorithm},
          {"evaluations", evaluations},
          {"restarts", restarts},
          {"stopped", stopped}};
}

double value_at(const FreeParameter& free, double x) {
  return free.scale == ParameterScale::kLog ? free.low * std::pow(free.high / free.low, x)
                                            : free.low + x * (free.high - free.low);
}

double unit_of(const FreeParameter& free, double value) {
  const double clamped = std::clamp(value, free.low, free.high);
  return free.scale == ParameterScale::kLog
             ? std::log(clamped / free.low) / std::log(free.high / free.low)
             : (clamped - free.low) / (free.high - free.low);
}

bool CandidateEvaluation::better_than(const CandidateEvaluation& other,
                                      const TuningDefinition& definition) const {
  if (feasible != other.feasible) return feasible;
  if (feasible) return objective < other.objective;
  if (failed_cases != other.failed_cases) return failed_cases < other.failed_cases;
  return violation(definition) < other.violation(definition);
}

double CandidateEvaluation::violation(const TuningDefinition& definition) const {
  double total = static_cast<double>(failed_cases);
  for (std::size_t b = 0; b < budget.size(); ++b) {
    const double at_most = definition.budget[b].at_most;
    total += std::isnan(budget[b]) ? 1.0 : std::max(0.0, (budget[b] - at_most) / at_most);
  }
  return total;
}

Json CandidateEvaluation::to_json() const {
  Json budgets = Json::array();
  for (const double b : budget) budgets.push_back(std::isnan(b) ? Json() : Json(b));
  Json out = {{"index", index},
              {"stage", stage},
              {"values", values},
              {"objective", objective},
              {"budget", budgets},
              {"failed_cases", failed_cases},
              {"stopped_by_budget", stopped_by_budget},
              {"stopped_by_incumbent", stopped_by_incumbent},
              {"feasible", feasible}};
  if (replicate > 0) out["replicate"] = replicate;  // the first replicate's lines as before
  if (round > 0) out["round"] = round;              // and a plain tuning's lines
  return out;
}

CandidateEvaluation CandidateEvaluation::from_json(const Json& record) {
  CandidateEvaluation e;
  e.index = record.at("index").get<long long>();
  e.replicate = record.value("replicate", 0LL);
  e.round = record.value("round", 0LL);
  e.stage = record.at("stage").get<std::string>();
  e.values = record.at("values").get<std::vector<double>>();
  e.objective = record.at("objective").get<double>();
  for (const auto& b : record.at("budget")) {
    e.budget.push_back(b.is_null() ? std::numeric_limits<double>::quiet_NaN() : b.get<double>());
  }
  e.failed_cases = record.at("failed_cases").get<long long>();
  e.stopped_by_budget = record.at("stopped_by_budget").get<long long>();
  e.stopped_by_incumbent = record.at("stopped_by_incumbent").get<long long>();
  e.feasible = record.at("feasible").get<bool>();
  return e;
}

std::vector<RunSpec> with_free_values(const ControllerTuning& tuning,
                                      const std::vector<const RunSpec*>& runs,
                                      const std::vector<double>& values) {
  std::vector<RunSpec> out;
  out.reserve(runs.size());
  for (const RunSpec* run : runs) {
    RunSpec copy = *run;
    for (std::size_t i = 0; i < tuning.free.size(); ++i) {
      const FreeParameter& free = tuning.free[i];
      Json& param = copy.controller.params[free.parameter];
      if (!param.is_array()) {
        param = values[i];
      } else if (free.entry.has_value()) {
        param[*free.entry] = values[i];
      } else {
        for (auto& entry : param) entry = values[i];
      }
    }
    out.push_back(std::move(copy));
  }
  return out;
}

std::vector<double> free_values_of(const ControllerTuning& tuning, const Json& params) {
  std::vector<double> out;
  for (const FreeParameter& free : tuning.free) {
    const Json& param = params.at(free.parameter);
    out.push_back(param.is_array() ? param.at(free.entry.value_or(0)).get<double>()
                                   : param.get<double>());
  }
  return out;
}

CandidateEvaluation evaluate_results(const TuningDefinition& definition,
                                     const std::vector<RunSpec>& cases,
                                     const std::vector<RunResult>& results,
                                     const std::vector<std::unique_ptr<CaseWatch>>* stops) {
  CandidateEvaluation evaluation;
  std::vector<std::vector<double>> objective_values(definition.objective.size());
  std::vector<std::vector<double>> budget_values(definition.budget.size());
  // A stopped case counts with what its watch saw; a metric it could not bound is left out.
  const auto add_seen = [](std::vector<std::vector<double>>& into,
                           const std::vector<double>& seen) {
    for (std::size_t i = 0; i < into.size(); ++i) {
      if (!std::isnan(seen[i])) into[i].push_back(seen[i]);
    }
  };
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k].status == RunStatus::kStopped && stops != nullptr) {
      const CaseWatch& watch = *(*stops)[k];
      ++(watch.cause() == EarlyStopCause::kBudget ? evaluation.stopped_by_budget
                                                  : evaluation.stopped_by_incumbent);
      add_seen(objective_values, watch.objective_values());
      add_seen(budget_values, watch.budget_values());
      continue;
    }
    if (results[k].status != RunStatus::kOk) {
      ++evaluation.failed_cases;
      continue;
    }
    const double horizon = cases[k].settings.horizon;
    for (std::size_t t = 0; t < definition.objective.size(); ++t) {
      objective_values[t].push_back(case_value(definition.objective[t], results[k].metrics, horizon,
                                               definition.unsettled_penalty));
    }
    for (std::size_t b = 0; b < definition.budget.size(); ++b) {
      budget_values[b].push_back(case_value(definition.budget[b], results[k].metrics, horizon,
                                            definition.unsettled_penalty));
    }
  }
  for (std::size_t b = 0; b < definition.budget.size(); ++b) {
    evaluation.budget.push_back(budget_values[b].empty()
                                    ? std::numeric_limits<double>::quiet_NaN()
                                    : aggregate(budget_values[b], definition.budget[b].aggregate));
  }
  if (evaluation.failed_cases > 0) {
    evaluation.objective = kFailedCandidateObjective;
  } else {
    evaluation.objective = 0.0;
    for (std::size_t t = 0; t < definition.objective.size(); ++t) {
      if (objective_values[t].empty()) continue;  // every case stopped, none could bound it
      evaluation.objective += definition.objective[t].weight *
                              aggregate(objective_values[t], definition.objective[t].aggregate);
    }
  }
  // An objective that is not finite (a metric or the weighted sum overflowed) ranks and is
  // recorded as a failed candidate: a finite value the history holds and --resume reads back.
  const bool finite_objective = std::isfinite(evaluation.objective);
  if (!finite_objective) evaluation.objective = kFailedCandidateObjective;
  evaluation.feasible = evaluation.failed_cases == 0 && finite_objective;
  for (std::size_t b = 0; b < definition.budget.size(); ++b) {
    if (!(evaluation.budget[b] <= definition.budget[b].at_most)) evaluation.feasible = false;
  }
  return evaluation;
}

TuningOutcome tune_controller(const TuningDefinition& definition, std::size_t controller_index,
                              const std::vector<const RunSpec*>& training,
                              const TunerOptions& options) {
  const ControllerTuning& tuning = definition.controllers[controller_index];
  const OptimizerSettings& settings = definition.optimizer;
  CandidateEvaluator evaluator(definition, controller_index, training, options);
  // The search starts at the controller's default gains, clamped into the bounds.
  // (or at the given start: a front point's warm start).
  const std::vector<double> defaults =
      options.start.empty() ? free_values_of(tuning, training.front()->controller.params)
                            : options.start;
  std::vector<double> x(tuning.free.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = unit_of(tuning.free[i], defaults[i]);
  // NLopt draws from one global generator: reseeded here, every controller's search is the
  // same whatever ran before it.
  nlopt::srand(settings.seed);
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_left = [&] {
    if (settings.wall_time <= 0.0) return 0.0;
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::max(1e-3, settings.wall_time - spent);
  };
  TuningOutcome outcome;
  outcome.type = tuning.type;
  const auto out_of_time = [&] {
    return settings.wall_time > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
               settings.wall_time;
  };
  if (settings.global == GlobalAlgorithm::kIsres && settings.global_evaluations > 0) {
    evaluator.set_stage("global");
    StageReport report;
    report.stage = "global";
    report.algorithm = std::string(name_of(kGlobalAlgorithmNames, settings.global));
    evaluator.set_limit(settings.global_evaluations);
    report.stopped = run_stage(nlopt::GN_ISRES, settings.global_evaluations, seconds_left(),
                               settings.population, 0.0, evaluator, x);
    report.evaluations = evaluator.evaluations();
    outcome.stages.push_back(std::move(report));
  }
  if (settings.local != LocalAlgorithm::kNone && settings.local_evaluations > 0) {
    // Whole runs only, and restarts from the best point while evaluations remain: a local
    // method stops on its step tolerance, often before the budget is spent and short of the
    // optimum (the battery of known optima, docs/tuning.md). A restart that finds nothing
    // better tries again with a first step ten times smaller, until kLocalSmallestStep.
    evaluator.set_stage("local");
    evaluator.set_watched(false);
    StageReport report;
    report.stage = "local";
    report.algorithm = std::string(name_of(kLocalAlgorithmNames, settings.local));
    const long long first = evaluator.evaluations();
    const long long end = first + settings.local_evaluations;
    evaluator.set_limit(end);
    double step = kLocalFirstStep;
    for (bool restart = false;; restart = true) {
      if (evaluator.evaluations() >= end) {
        report.stopped = "evaluations";
        break;
      }
      if (out_of_time()) {
        report.stopped = "wall_time";
        break;
      }
      if (evaluator.has_best()) {
        for (std::size_t i = 0; i < x.size(); ++i) {
          x[i] = unit_of(tuning.free[i], evaluator.best().values[i]);
        }
      }
      if (restart) ++report.restarts;
      const long long before = evaluator.evaluations();
      const long long best_before = evaluator.best_serial();
      report.stopped = run_stage(nlopt_local(settings.local), end - before, seconds_left(), 0, step,
                                 evaluator, x);
      if (report.stopped == "wall_time") break;
      if (evaluator.best_serial() == best_before || evaluator.evaluations() == before) {
        step /= 10.0;
      }
      if (step < kLocalSmallestStep * 0.999) {
        report.stopped = "converged";
        break;
      }
    }
    report.evaluations = evaluator.evaluations() - first;
    if (report.evaluations > 0) outcome.local_from_evaluation = first + 1;
    outcome.stages.push_back(std::move(report));
  }
  evaluator.set_limit(std::numeric_limits<long long>::max());  // the final evaluation
  evaluator.complete_best();
  outcome.stopped_by_wall_time = out_of_time();
  outcome.best = evaluator.best();
  outcome.params =
      with_free_values(tuning, {training.front()}, outcome.best.values).front().controller.params;
  outcome.evaluations = evaluator.evaluations();
  outcome.training_runs = outcome.evaluations * static_cast<long long>(training.size());
  outcome.stopped_by_budget = evaluator.stopped_by_budget();
  outcome.stopped_by_incumbent = evaluator.stopped_by_incumbent();
  outcome.replayed = evaluator.replayed();
  outcome.convergence = evaluator.convergence();
  return outcome;
}

std::vector<std::vector<double>> objective_case_values(const TuningDefinition& definition,
                                                       const std::vector<RunSpec>& cases,
                                                       const std::vector<RunResult>& results) {
  std::vector<std::vector<double>> values(definition.objective.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k].status != RunStatus::kOk) continue;
    for (std::size_t t = 0; t < definition.objective.size(); ++t) {
      values[t].push_back(case_value(definition.objective[t], results[k].metrics,
                                     cases[k].settings.horizon, definition.unsettled_penalty));
    }
  }
  return values;
}

double objective_of_cases(const TuningDefinition& definition,
                          const std::vector<std::vector<double>>& values,
                          const std::vector<std::size_t>& indices) {
  double objective = 0.0;
  std::vector<double> picked(indices.size());
  for (std::size_t t = 0; t < definition.objective.size(); ++t) {
    for (std::size_t i = 0; i < indices.size(); ++i) picked[i] = values[t][indices[i]];
    objective +=
        definition.objective[t].weight * aggregate(picked, definition.objective[t].aggregate);
  }
  return objective;
}

}  // namespace ctrlbench
