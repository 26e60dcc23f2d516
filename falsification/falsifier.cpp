#include "falsification/falsifier.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "core/execute/run_executor.hpp"
#include "core/sim/simulator.hpp"
#include "core/sweep/random_stream.hpp"

namespace ctrlbench {

namespace {

/// Thrown from the objective to end NLopt's stage: the budget is spent, or (early stopping) a
/// violation was found.
struct SearchEnds {};

/// The local stage's first step on the unit cube (a tenth of each side), and its tolerance.
constexpr double kSearchFirstStep = 0.1;
constexpr double kSearchTolerance = 1e-4;

class CaseRecorder {
 public:
  CaseRecorder(const FalsifyTarget& target, SearchOutcome& outcome, long long limit,
               const CaseLog& log)
      : target_(target), outcome_(outcome), limit_(limit), log_(log) {}

  double evaluate(const std::vector<double>& unit, const std::string& stage) {
    // NLopt may call again before it notices the stop: those calls run nothing.
    if (ended()) throw SearchEnds();
    FalsifyCase evaluated = next_case(unit, stage, target_.early_stopping);
    const double margin = evaluated.check.margin;
    outcome_.cases.push_back(std::move(evaluated));
    const std::size_t index = outcome_.cases.size() - 1;
    if (!outcome_.worst || margin < outcome_.cases[*outcome_.worst].check.margin) {
      outcome_.worst = index;
    }
    outcome_.convergence.push_back(outcome_.cases[*outcome_.worst].check.margin);
    if (outcome_.cases.back().check.violated && !outcome_.first_violation) {
      outcome_.first_violation = static_cast<long long>(outcome_.cases.size());
    }
    if (target_.early_stopping && outcome_.first_violation) throw SearchEnds();
    return margin;
  }

  /// The case at `unit`: the log's next recorded one, or run now and handed to the log.
  FalsifyCase next_case(const std::vector<double>& unit, const std::string& stage, bool watched) {
    if (log_.stop_requested != nullptr && log_.stop_requested->load()) {
      throw std::runtime_error("stopped by a signal; --resume continues from the history");
    }
    if (next_recorded_ < log_.recorded.size()) {
      const FalsifyCase& recorded = log_.recorded[next_recorded_];
      if (recorded.unit != unit || recorded.stage != stage) {
        throw std::runtime_error(fmt::format(
            "the history's case {} of seed {} is not the one the search asks for: the history "
            "is of another suite, seed or build",
            next_recorded_ + 1, outcome_.seed));
      }
      ++next_recorded_;
      ++outcome_.from_history;
      return recorded;
    }
    FalsifyCase evaluated = evaluate_case(target_, unit, stage, watched);
    if (log_.on_case) log_.on_case(evaluated);
    return evaluated;
  }

  void fail(std::exception_ptr error) { failure_ = error; }
  void rethrow_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }
  bool ended() const {
    return (target_.early_stopping && outcome_.first_violation) ||
           static_cast<long long>(outcome_.cases.size()) >= limit_;
  }
  void set_stage(std::string stage) { stage_ = std::move(stage); }
  const std::string& stage() const { return stage_; }

 private:
  const FalsifyTarget& target_;
  SearchOutcome& outcome_;
  long long limit_;
  const CaseLog& log_;
  std::size_t next_recorded_ = 0;
  std::string stage_ = "global";
  std::exception_ptr failure_;
};

double search_margin_callback(unsigned n, const double* x, double*, void* data) {
  auto& recorder = *static_cast<CaseRecorder*>(data);
  try {
    return recorder.evaluate(std::vector<double>(x, x + n), recorder.stage());
  } catch (const SearchEnds&) {
    throw nlopt::forced_stop();
  } catch (...) {
    // NLopt's C++ wrapper turns an exception in a callback into a bare failure: keep it.
    recorder.fail(std::current_exception());
    throw nlopt::forced_stop();
  }
}

nlopt::algorithm falsify_global_algorithm(FalsifyGlobal global) {
  switch (global) {
    case FalsifyGlobal::kIsres:
      return nlopt::GN_ISRES;
    case FalsifyGlobal::kDirect:
      return nlopt::GN_DIRECT_L;
    default:
      return nlopt::GN_CRS2_LM;
  }
}

nlopt::algorithm falsify_local_algorithm(FalsifyLocal local) {
  switch (local) {
    case FalsifyLocal::kCobyla:
      return nlopt::LN_COBYLA;
    case FalsifyLocal::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    default:
      return nlopt::LN_BOBYQA;
  }
}

/// Runs one stage of at most `evaluations` runs from `x`; says why it ended.
std::string run_search_stage(nlopt::algorithm algorithm, long long evaluations, bool local,
                             CaseRecorder& recorder, std::vector<double>& x) {
  const auto n = static_cast<unsigned>(x.size());
  nlopt::opt optimizer(algorithm, n);
  optimizer.set_lower_bounds(std::vector<double>(n, 0.0));
  optimizer.set_upper_bounds(std::vector<double>(n, 1.0));
  optimizer.set_min_objective(search_margin_callback, &recorder);
  optimizer.set_maxeval(
      static_cast<int>(std::min<long long>(evaluations, std::numeric_limits<int>::max())));
  if (local) {
    optimizer.set_initial_step(std::vector<double>(n, kSearchFirstStep));
    optimizer.set_xtol_abs(std::vector<double>(n, kSearchTolerance));
  }
  double value = 0.0;
  try {
    const nlopt::result result = optimizer.optimize(x, value);
    return result == nlopt::MAXEVAL_REACHED ? "evaluations" : "converged";
  } catch (const nlopt::roundoff_limited&) {
    return "round_off";
  } catch (const nlopt::forced_stop&) {
    recorder.rethrow_failure();
    return "stopped";
  } catch (...) {
    recorder.rethrow_failure();
    throw;
  }
}

/// With early stopping, the counterexample's run was cut at its violation: run it to its
/// horizon for its whole margin and value.
void replay_worst_case(SearchOutcome& outcome, CaseRecorder& recorder) {
  if (!outcome.worst) return;
  const FalsifyCase& worst = outcome.cases[*outcome.worst];
  if (worst.check.outcome != "stopped") return;
  outcome.replayed = recorder.next_case(worst.unit, "replay", false).check;
}

nlohmann::json check_json(const RequirementCheck& check) {
  return {{"margin", check.margin},
          {"violated", check.violated},
          {"value", check.value ? nlohmann::json(*check.value) : nlohmann::json()},
          {"bound", check.bound},
          {"outcome", check.outcome}};
}

RequirementCheck check_of_json(const nlohmann::json& json) {
  RequirementCheck check;
  check.margin = json.at("margin").get<double>();
  check.violated = json.at("violated").get<bool>();
  if (!json.at("value").is_null()) check.value = json.at("value").get<double>();
  check.bound = json.at("bound").get<double>();
  check.outcome = json.at("outcome").get<std::string>();
  return check;
}

std::string search_end_reason(const FalsifyTarget& target, const SearchOutcome& outcome,
                              const std::string& last_stage_end) {
  if (target.early_stopping && outcome.first_violation) return "violation";
  const long long budget = target.search->global_evaluations + target.search->local_evaluations;
  if (static_cast<long long>(outcome.cases.size()) >= budget) return "evaluations";
  return last_stage_end;
}

}  // namespace

nlohmann::json FalsifyCase::to_json() const {
  return {{"stage", stage}, {"unit", unit}, {"values", values}, {"check", check_json(check)}};
}

FalsifyCase FalsifyCase::from_json(const nlohmann::json& json) {
  FalsifyCase out;
  out.stage = json.at("stage").get<std::string>();
  out.unit = json.at("unit").get<std::vector<double>>();
  out.values = json.at("values").get<std::vector<double>>();
  out.check = check_of_json(json.at("check"));
  return out;
}

nlohmann::json SearchOutcome::to_json() const {
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& c : cases) listed.push_back(c.to_json());
  return {
      {"seed", seed},
      {"cases", std::move(listed)},
      {"worst", worst ? nlohmann::json(*worst) : nlohmann::json()},
      {"first_violation", first_violation ? nlohmann::json(*first_violation) : nlohmann::json()},
      {"convergence", convergence},
      {"stopped", stopped},
      {"local_starts", local_starts},
      {"replayed", replayed ? check_json(*replayed) : nlohmann::json()},
      {"from_history", from_history}};
}

SearchOutcome SearchOutcome::from_json(const nlohmann::json& json) {
  SearchOutcome out;
  out.seed = json.at("seed").get<std::uint64_t>();
  for (const auto& c : json.at("cases")) out.cases.push_back(FalsifyCase::from_json(c));
  if (!json.at("worst").is_null()) out.worst = json.at("worst").get<std::size_t>();
  if (!json.at("first_violation").is_null()) {
    out.first_violation = json.at("first_violation").get<long long>();
  }
  out.convergence = json.at("convergence").get<std::vector<double>>();
  out.stopped = json.at("stopped").get<std::string>();
  out.local_starts = json.at("local_starts").get<long long>();
  if (!json.at("replayed").is_null()) out.replayed = check_of_json(json.at("replayed"));
  out.from_history = json.at("from_history").get<long long>();
  return out;
}

const RequirementCheck& SearchOutcome::worst_check() const {
  if (!worst) throw std::logic_error("a search without a case has no worst one");
  return replayed ? *replayed : cases[*worst].check;
}

FalsifyCase evaluate_case(const FalsifyTarget& target, const std::vector<double>& unit,
                          const std::string& stage, bool watched) {
  FalsifyCase out;
  out.stage = stage;
  out.unit = unit;
  out.values = target.box.values_at(unit);
  const RunSpec spec = target.read_run(target.box.run_at(target.nominal, out.values));
  std::optional<RequirementWatch> watch;
  if (watched && RequirementWatch::can_stop(*target.requirement)) {
    watch.emplace(*target.requirement, Simulator(spec.settings).expected_samples());
  }
  const RunResult result = execute_run(spec, nullptr, watch ? &*watch : nullptr);
  out.check = check_requirement(*target.requirement, spec, result, watch ? &*watch : nullptr);
  return out;
}

SearchOutcome search_counterexample(const FalsifyTarget& target, std::uint64_t seed,
                                    const CaseLog& log) {
  const SearchSettings& search = *target.search;
  SearchOutcome outcome;
  outcome.seed = seed;
  CaseRecorder recorder(target, outcome, search.global_evaluations + search.local_evaluations, log);
  nlopt::srand(seed);
  std::vector<double> x(target.box.dimension(), 0.5);
  std::string ended = "evaluations";
  if (search.global != FalsifyGlobal::kNone && search.global_evaluations > 0) {
    recorder.set_stage("global");
    ended = run_search_stage(falsify_global_algorithm(search.global), search.global_evaluations,
                             false, recorder, x);
  }
  if (!recorder.ended() && search.local != FalsifyLocal::kNone && search.local_evaluations > 0) {
    // From the worst case so far: the local method refines the global stage's best lead. When it
    // converges with runs left, it starts again from the next lowest margin of the global stage,
    // so that the budget goes to other leads rather than unused.
    std::vector<std::size_t> leads(outcome.cases.size());
    for (std::size_t i = 0; i < leads.size(); ++i) leads[i] = i;
    std::stable_sort(leads.begin(), leads.end(), [&](std::size_t a, std::size_t b) {
      return outcome.cases[a].check.margin < outcome.cases[b].check.margin;
    });
    if (leads.empty()) leads.push_back(std::numeric_limits<std::size_t>::max());  // the centre
    recorder.set_stage("local");
    const long long budget = search.global_evaluations + search.local_evaluations;
    for (const std::size_t lead : leads) {
      if (recorder.ended()) break;
      if (lead < outcome.cases.size()) x = outcome.cases[lead].unit;
      const long long left = budget - static_cast<long long>(outcome.cases.size());
      ended = run_search_stage(falsify_local_algorithm(search.local), left, true, recorder, x);
      ++outcome.local_starts;
    }
  }
  outcome.stopped = search_end_reason(target, outcome, ended);
  replay_worst_case(outcome, recorder);
  return outcome;
}

SearchOutcome sample_counterexample(const FalsifyTarget& target, std::uint64_t seed,
                                    long long count, const CaseLog& log) {
  SearchOutcome outcome;
  outcome.seed = seed;
  CaseRecorder recorder(target, outcome, count, log);
  recorder.set_stage("random");
  // Case k's coordinates from the stream of (seed, k): the same cases whatever else runs.
  try {
    for (long long k = 0; k < count; ++k) {
      RandomStream stream =
          RandomStream::for_axis(sample_seed(seed, static_cast<std::size_t>(k)), "falsify");
      std::vector<double> unit(target.box.dimension());
      for (double& u : unit) u = stream.uniform01();
      recorder.evaluate(unit, "random");
    }
  } catch (const SearchEnds&) {
  }
  outcome.stopped = search_end_reason(target, outcome, "evaluations");
  replay_worst_case(outcome, recorder);
  return outcome;
}

}  // namespace ctrlbench
