#include "tuning/tuning_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/execute/parallel_runs.hpp"
#include "core/plugin/plugin_abi.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/statistics/bootstrap_interval.hpp"
#include "tuning/held_out_metrics.hpp"
#include "tuning/tuned_document.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// The test cases with the given values of the free parameters: the objective and budgets as
/// on the training cases, per budget how many cases broke it and by how much at worst, and the
/// held-out metrics.
Json held_out_json(const TuningDefinition& section, const ControllerTuning& tuning,
                   const std::vector<const RunSpec*>& test, const std::vector<double>& values,
                   unsigned jobs) {
  const std::vector<RunSpec> cases = with_free_values(tuning, test, values);
  std::vector<const RunSpec*> pointers;
  for (const auto& run : cases) pointers.push_back(&run);
  const std::vector<RunResult> results = execute_runs(pointers, jobs);
  const CandidateEvaluation evaluation = evaluate_results(section, cases, results);
  Json out = evaluation_json(section, evaluation, cases.size());
  if (section.front && evaluation.failed_cases == 0) {
    // A front's error bars: how much the objective would move on other test cases.
    const auto case_values = objective_case_values(section, cases, results);
    const BootstrapInterval interval = bootstrap_interval(
        cases.size(),
        [&](const std::vector<std::size_t>& indices) {
          return objective_of_cases(section, case_values, indices);
        },
        kFrontIntervalLevel, kFrontIntervalResamples, 1);
    out["objective_interval"] = {interval.low, interval.high};
  }
  out["metrics"] = held_out_metrics(held_out_column_names(cases.front().settling_bands), results);
  for (std::size_t b = 0; b < section.budget.size(); ++b) {
    const CaseMetric& metric = section.budget[b];
    long long broken = 0;
    double worst_excess = 0.0;
    for (const auto& result : results) {
      if (result.status != RunStatus::kOk) continue;
      const MetricValue value = metric.column.read(result.metrics);
      const double x = value.kind == MetricValue::Kind::kValue ? value.value : HUGE_VAL;
      if (x > metric.at_most) {
        ++broken;
        worst_excess = std::max(worst_excess, x - metric.at_most);
      }
    }
    out["budget"][b]["cases_over"] = broken;
    out["budget"][b]["worst_excess"] = worst_excess;
  }
  return out;
}

}  // namespace

std::vector<TuningJob> tuning_jobs(const std::vector<TuningDefinition>& sections) {
  std::vector<TuningJob> jobs;
  std::size_t units = 0;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const TuningDefinition& section = sections[s];
    for (std::size_t c = 0; c < section.controllers.size(); ++c) {
      TuningJob job{s, c, std::nullopt, 0};
      const std::string& type = section.controllers[c].type;
      if (section.front && !section.front->warm_from.empty()) {
        const auto neighbour = std::find_if(jobs.begin(), jobs.end(), [&](const TuningJob& j) {
          return sections[j.section].id == section.front->warm_from &&
                 sections[j.section].controllers[j.controller].type == type;
        });
        if (neighbour == jobs.end()) {
          throw InputError("", "--sections",
                           fmt::format("the front point '{}' of '{}' starts from its neighbour "
                                       "'{}', which is not selected; allowed: select both (or "
                                       "the whole front), or \"warm_start\": false",
                                       section.id, type, section.front->warm_from));
        }
        job.warm_from = static_cast<std::size_t>(neighbour - jobs.begin());
        job.unit = neighbour->unit;
      } else {
        job.unit = units++;
      }
      jobs.push_back(job);
    }
  }
  return jobs;
}

std::vector<std::vector<std::size_t>> tuning_units(const std::vector<TuningJob>& jobs) {
  std::vector<std::vector<std::size_t>> units;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].unit >= units.size()) units.resize(jobs[j].unit + 1);
    units[jobs[j].unit].push_back(j);
  }
  return units;
}

Json evaluation_json(const TuningDefinition& section, const CandidateEvaluation& evaluation,
                     std::size_t cases) {
  Json budget = Json::array();
  for (std::size_t b = 0; b < section.budget.size(); ++b) {
    Json entry = case_metric_json(section.budget[b], true);
    const double value = evaluation.budget[b];
    entry["value"] = std::isnan(value) ? Json() : Json(value);
    budget.push_back(std::move(entry));
  }
  return {{"cases", cases},
          {"objective", evaluation.failed_cases > 0 ? Json() : Json(evaluation.objective)},
          {"budget", budget},
          {"failed_cases", evaluation.failed_cases},
          {"feasible", evaluation.feasible}};
}

namespace {

/// The free parameters whose tuned value lies within kAtBoundFraction of an end of its range,
/// measured on the parameter's search scale: the optimum may lie beyond, so the range should
/// be widened.
Json at_bound_json(const ControllerTuning& tuning, const std::vector<double>& values) {
  Json out = Json::array();
  for (std::size_t i = 0; i < tuning.free.size(); ++i) {
    const double x = unit_of(tuning.free[i], values[i]);
    if (x <= kAtBoundFraction || x >= 1.0 - kAtBoundFraction) {
      out.push_back(tuning.free[i].name);
    }
  }
  return out;
}

/// Where the controller's code came from: built in, a class registered from Python (the
/// registry's origin "python"), or a plugin named by its file, the SHA-256 of its bytes and the
/// build fingerprint it was loaded under (the loader refuses any other).
Json origin_json(const std::string& type) {
  for (const LoadedPlugin& plugin : loaded_plugins()) {
    if (std::find(plugin.controllers.begin(), plugin.controllers.end(), type) !=
        plugin.controllers.end()) {
      return {{"kind", "plugin"},
              {"file", plugin.file.filename().string()},
              {"sha256", plugin.sha256},
              {"fingerprint", build_fingerprint()}};
    }
  }
  const auto* entry = Registry<Controller>::instance().find(type);
  if (entry != nullptr && entry->origin == kPythonOrigin) return {{"kind", "python"}};
  return {{"kind", "built-in"}};
}

Json stages_json(const std::vector<StageReport>& stages) {
  Json out = Json::array();
  for (const StageReport& stage : stages) out.push_back(stage.to_json());
  return out;
}
}  // namespace

TuningJobResult run_tuning_job(const TuningDefinition& section, std::size_t controller,
                               const std::vector<const RunSpec*>& training,
                               const std::vector<const RunSpec*>& test,
                               const TunerOptions& options) {
  const ControllerTuning& tuning = section.controllers[controller];
  TuningJobResult result;
  // Each replicate is the same tuning from the next seed; each is judged on the test cases.
  struct Replicate {
    TuningOutcome outcome;
    Json test;
  };
  std::vector<Replicate> replicates;
  for (long long r = 0; r < section.optimizer.replicates; ++r) {
    TuningDefinition replica = section;
    replica.optimizer.seed = section.optimizer.seed + static_cast<std::uint64_t>(r);
    TunerOptions replica_options = options;
    replica_options.replicate = r;
    replica_options.replay.clear();
    for (const CandidateEvaluation& recorded : options.replay) {
      if (recorded.replicate == r && recorded.round == options.round) {
        replica_options.replay.push_back(recorded);
      }
    }
    const auto start = std::chrono::steady_clock::now();
    TuningOutcome outcome = tune_controller(replica, controller, training, replica_options);
    const auto tuned = std::chrono::steady_clock::now();
    Json held_out = held_out_json(section, tuning, test, outcome.best.values, options.jobs);
    result.training_seconds += std::chrono::duration<double>(tuned - start).count();
    result.test_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tuned).count();
    replicates.push_back({std::move(outcome), std::move(held_out)});
  }
  // The result is the best replicate by what the tuner saw, the training cases, ranked as the
  // tuner ranks candidates; the test cases never choose.
  std::size_t chosen = 0;
  for (std::size_t r = 1; r < replicates.size(); ++r) {
    if (replicates[r].outcome.best.better_than(replicates[chosen].outcome.best, section)) {
      chosen = r;
    }
  }
  const auto start_untuned = std::chrono::steady_clock::now();
  const std::vector<double> defaults = free_values_of(tuning, training.front()->controller.params);
  Json untuned = held_out_json(section, tuning, test, defaults, options.jobs);
  result.test_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_untuned).count();
  result.outcome = replicates[chosen].outcome;
  const TuningOutcome& outcome = result.outcome;
  const auto free_json = [&](const std::vector<double>& values) {
    Json free = Json::object();
    for (std::size_t i = 0; i < tuning.free.size(); ++i) free[tuning.free[i].name] = values[i];
    return free;
  };
  result.entry = {
      {"type", tuning.type},
      {"origin", origin_json(tuning.type)},
      {"free", free_json(outcome.best.values)},
      {"at_bound", at_bound_json(tuning, outcome.best.values)},
      {"params", outcome.params},
      {"feasible", outcome.best.feasible},
      {"training", evaluation_json(section, outcome.best, training.size())},
      {"evaluations", outcome.evaluations},
      {"training_runs",
       {{"total", outcome.training_runs},
        {"stopped_early",
         {{"budget", outcome.stopped_by_budget}, {"incumbent", outcome.stopped_by_incumbent}}}}},
      {"stopped_by_wall_time", outcome.stopped_by_wall_time},
      {"convergence", outcome.convergence},
      {"local_from_evaluation", outcome.local_from_evaluation},
      {"stages", stages_json(outcome.stages)},
      {"test", {{"tuned", replicates[chosen].test}, {"untuned", std::move(untuned)}}}};
  if (replicates.size() > 1) {
    // Every replicate's numbers, and whether their held-out objectives agree.
    Json list = Json::array();
    std::vector<double> objectives;
    bool every_finished = true;
    for (std::size_t r = 0; r < replicates.size(); ++r) {
      const TuningOutcome& o = replicates[r].outcome;
      const Json& test_objective = replicates[r].test.at("objective");
      if (test_objective.is_number()) {
        objectives.push_back(test_objective.get<double>());
      } else {
        every_finished = false;
      }
      list.push_back(
          {{"replicate", r},
           {"seed", section.optimizer.seed + r},
           {"free", free_json(o.best.values)},
           {"feasible", o.best.feasible},
           {"evaluations", o.evaluations},
           {"training_objective", o.best.failed_cases > 0 ? Json() : Json(o.best.objective)},
           {"test_objective", test_objective}});
    }
    const auto [low, high] = std::minmax_element(objectives.begin(), objectives.end());
    const Json spread =
        every_finished && !objectives.empty() && *low > 0.0 ? Json((*high - *low) / *low) : Json();
    result.entry["replicates"] = std::move(list);
    result.entry["chosen_replicate"] = chosen;
    result.entry["replicate_spread"] = spread;
    result.entry["converged"] =
        spread.is_number() && spread.get<double>() <= section.optimizer.replicate_tolerance;
  }
  return result;
}

}  // namespace ctrlbench
