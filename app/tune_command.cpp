// ctrlbench tune SUITE: every controller of the suite's "tuning" section tuned on the training
// sweep, then judged with its tuned and its default gains on the held-out test sweep.
// DIR/history.jsonl gets every evaluation as it ends; DIR/tuned.json the result, the same bytes
// for the same suite and seed at any --jobs (wall times go to DIR/tuning-timing.json).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <ostream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/commands.hpp"
#include "app/stop_signals.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_page.hpp"
#include "reports/tuning_table.hpp"
#include "tuning/tuning_api.hpp"

namespace ctrlbench::cli {
namespace {

using Json = nlohmann::json;

/// An objective term or a budget as declared; the overload with `value` adds a candidate's
/// aggregate.
Json case_metric_json(const CaseMetric& metric, bool is_budget) {
  Json out = {{"metric", metric.column.name},
              {"aggregate", std::string(name_of(kCaseAggregateNames, metric.aggregate))}};
  if (is_budget) {
    out["at_most"] = metric.at_most;
  } else {
    out["weight"] = metric.weight;
  }
  return out;
}

Json case_metric_json(const CaseMetric& metric, double value, bool is_budget) {
  Json out = case_metric_json(metric, is_budget);
  out["value"] = std::isnan(value) ? Json() : Json(value);
  return out;
}

/// A candidate's numbers as tuned.json records them.
Json evaluation_json(const TuningDefinition& definition, const CandidateEvaluation& evaluation,
                     std::size_t cases) {
  Json budget = Json::array();
  for (std::size_t b = 0; b < definition.budget.size(); ++b) {
    budget.push_back(case_metric_json(definition.budget[b], evaluation.budget[b], true));
  }
  return {{"cases", cases},
          {"objective", evaluation.failed_cases > 0 ? Json() : Json(evaluation.objective)},
          {"budget", budget},
          {"failed_cases", evaluation.failed_cases},
          {"feasible", evaluation.feasible}};
}

/// The test cases with the given parameters: the objective and budgets as on the training
/// cases, and per budget how many cases broke it and by how much at worst.
Json held_out_json(const TuningDefinition& definition, const ControllerTuning& tuning,
                   const std::vector<const RunSpec*>& test, const std::vector<double>& values,
                   unsigned jobs) {
  const std::vector<RunSpec> cases = with_free_values(tuning, test, values);
  std::vector<const RunSpec*> pointers;
  for (const auto& run : cases) pointers.push_back(&run);
  const std::vector<RunResult> results = execute_runs(pointers, jobs);
  Json out =
      evaluation_json(definition, evaluate_results(definition, cases, results), cases.size());
  out["metrics"] = held_out_metrics(held_out_column_names(cases.front().settling_bands), results);
  for (std::size_t b = 0; b < definition.budget.size(); ++b) {
    const CaseMetric& metric = definition.budget[b];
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

Json optimizer_json(const OptimizerSettings& settings) {
  return {{"global", std::string(name_of(kGlobalAlgorithmNames, settings.global))},
          {"global_evaluations", settings.global_evaluations},
          {"local", std::string(name_of(kLocalAlgorithmNames, settings.local))},
          {"local_evaluations", settings.local_evaluations},
          {"population", settings.population},
          {"seed", settings.seed},
          {"wall_time", settings.wall_time}};
}

std::string training_hash(const std::vector<std::vector<const RunSpec*>>& training) {
  Json resolved = Json::array();
  for (const auto& runs : training) {
    for (const RunSpec* run : runs) resolved.push_back(run->resolved_json());
  }
  return sha256_hex(resolved.dump());
}

/// The evaluations an interrupted tuning recorded, per controller type, from its history: the
/// header must be this tuning's (same suite bytes, training cases and optimizer), and a line
/// cut short by a kill is dropped. The file is rewritten without that line.
std::map<std::string, std::vector<CandidateEvaluation>> resume_history(
    const std::filesystem::path& file, const Json& header) {
  const std::string text = read_text_file(file, FileKind::kResults);
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // the last line was cut short: dropped
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  const auto refuse = [&](const std::string& problem) {
    throw InputError(file.string(), "",
                     fmt::format("{}; allowed: the history of an interrupted `ctrlbench tune` of "
                                 "this suite, or a fresh start with --force",
                                 problem));
  };
  if (lines.empty() || !Json::accept(lines[0]) || Json::parse(lines[0]) != header) {
    refuse("it is not the history of this tuning (another suite, training set or optimizer)");
  }
  std::map<std::string, std::vector<CandidateEvaluation>> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (!Json::accept(lines[i])) refuse(fmt::format("line {} is not JSON", i + 1));
    try {
      const Json record = Json::parse(lines[i]);
      out[record.at("controller").get<std::string>()].push_back(
          CandidateEvaluation::from_json(record));
    } catch (const Json::exception&) {
      refuse(fmt::format("line {} is not an evaluation record", i + 1));
    }
  }
  write_file_atomically(file, [&](std::ostream& stream) {
    for (const auto& line : lines) stream << line << '\n';
  });
  return out;
}

/// Drops the controllers not in `types` (none when `types` is empty). Each controller is tuned
/// on its own, from its own seed, so a subset gives the same entries as the whole.
void keep_controllers(TuningDefinition& definition, const std::vector<std::string>& types) {
  if (types.empty()) return;
  std::vector<std::string> known;
  for (const auto& tuning : definition.controllers) known.push_back(tuning.type);
  for (const auto& type : types) {
    if (std::find(known.begin(), known.end(), type) == known.end()) {
      throw InputError("", "--controllers",
                       fmt::format("'{}' is not tuned by this suite; allowed: {}", type,
                                   fmt::join(known, ", ")));
    }
  }
  std::erase_if(definition.controllers, [&](const ControllerTuning& tuning) {
    return std::find(types.begin(), types.end(), tuning.type) == types.end();
  });
}

}  // namespace

int tune_command(const TuneOptions& options, std::ostream& out, std::ostream& err) {
  Suite suite;
  TuningDefinition definition;
  try {
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    suite = load_suite(options.suite_file, suite_options, [&](const Suite& read) {
      if (read.tuning.is_null()) {
        throw InputError("", "tuning",
                         "the suite has no \"tuning\" section; allowed: the section "
                         "docs/tuning.md describes");
      }
      definition = read_tuning_definition(read.tuning, read);
      keep_controllers(definition, options.controllers);
    });
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  const std::filesystem::path dir =
      options.output_directory.empty() ? std::filesystem::path("results") / (suite.name + "-tuning")
                                       : std::filesystem::path(options.output_directory);
  std::optional<OutputFolderLock> lock;
  try {
    std::filesystem::create_directories(dir);
    lock.emplace(dir);
    if (std::filesystem::exists(dir / "tuned.json") && !options.force) {
      if (options.resume) {
        throw InputError("", "",
                         fmt::format("{} is complete: there is nothing to resume; allowed: "
                                     "--force to tune again",
                                     (dir / "tuned.json").string()));
      }
      throw InputError("", "",
                       fmt::format("{} holds the result of an earlier tuning; allowed: --force "
                                   "to replace it, or another --out",
                                   (dir / "tuned.json").string()));
    }
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  } catch (const std::exception& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }

  const unsigned jobs =
      options.jobs == 0 ? std::max(1U, std::thread::hardware_concurrency()) : options.jobs;
  const auto training = runs_per_controller(definition, suite, definition.training_sweep);
  const auto test = runs_per_controller(definition, suite, definition.test_sweep);
  const StopOnSignals stop_on_signals;
  Json controllers = Json::array();
  Json timing = Json::array();
  const Json header = {{"suite", suite.name},
                       {"suite_sha256", suite.sha256},
                       {"training_hash", training_hash(training)},
                       {"optimizer", optimizer_json(definition.optimizer)},
                       {"early_stopping", definition.early_stopping}};
  const auto history_file = dir / "history.jsonl";
  std::map<std::string, std::vector<CandidateEvaluation>> recorded;
  if (options.resume && std::filesystem::exists(history_file)) {
    try {
      recorded = resume_history(history_file, header);
    } catch (const InputError& error) {
      fmt::print(err, "error: {}\n", error.what());
      return kInvalidInput;
    }
  }
  try {
    if (recorded.empty()) {
      write_file_atomically(history_file,
                            [&](std::ostream& file) { file << header.dump() << '\n'; });
    }
    // Each evaluation on disk as it ends: a kill or a power cut loses none (--resume).
    DurableAppendFile history(history_file);
    for (std::size_t c = 0; c < definition.controllers.size(); ++c) {
      const ControllerTuning& tuning = definition.controllers[c];
      const auto start = std::chrono::steady_clock::now();
      TunerOptions tuner_options;
      tuner_options.jobs = jobs;
      tuner_options.stop_requested = &StopOnSignals::requested();
      if (const auto it = recorded.find(tuning.type); it != recorded.end()) {
        tuner_options.replay = it->second;
      }
      tuner_options.on_evaluation = [&](const CandidateEvaluation& evaluation) {
        Json record = evaluation.to_json();
        record["controller"] = tuning.type;
        history.append_line(record.dump());
        if (!options.quiet) {
          fmt::print(err, "\r{}: evaluation {} ({}), objective {:.6g}{}   ", tuning.type,
                     evaluation.index + 1, evaluation.stage, evaluation.objective,
                     evaluation.feasible ? "" : " infeasible");
        }
      };
      const TuningOutcome outcome = tune_controller(definition, c, training[c], tuner_options);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!options.quiet) {
        fmt::print(err,
                   "\n{}: {} evaluations ({} from the history), {} training runs, {} stopped "
                   "early ({} over the budget, {} unable to beat the best), {:.1f} s\n",
                   tuning.type, outcome.evaluations, outcome.replayed, outcome.training_runs,
                   outcome.stopped_by_budget + outcome.stopped_by_incumbent,
                   outcome.stopped_by_budget, outcome.stopped_by_incumbent, seconds);
      }
      Json free = Json::object();
      for (std::size_t i = 0; i < tuning.free.size(); ++i) {
        free[tuning.free[i].name] = outcome.best.values[i];
      }
      const std::vector<double> defaults =
          free_values_of(tuning, training[c].front()->controller.params);
      Json controller = {
          {"type", tuning.type},
          {"free", free},
          {"params", outcome.params},
          {"feasible", outcome.best.feasible},
          {"training", evaluation_json(definition, outcome.best, training[c].size())},
          {"evaluations", outcome.evaluations},
          {"training_runs",
           {{"total", outcome.training_runs},
            {"stopped_early",
             {{"budget", outcome.stopped_by_budget},
              {"incumbent", outcome.stopped_by_incumbent}}}}},
          {"stopped_by_wall_time", outcome.stopped_by_wall_time},
          {"convergence", outcome.convergence},
          {"local_from_evaluation", outcome.local_from_evaluation},
          {"test",
           {{"tuned", held_out_json(definition, tuning, test[c], outcome.best.values, jobs)},
            {"untuned", held_out_json(definition, tuning, test[c], defaults, jobs)}}}};
      if (!outcome.best.feasible) {
        fmt::print(err,
                   "warning: no evaluated gains of '{}' meet the budget on every training case; "
                   "tuned.json gives the least violating ones\n",
                   tuning.type);
      }
      controllers.push_back(std::move(controller));
      timing.push_back({{"type", tuning.type}, {"wall_seconds", seconds}});
    }
  } catch (const std::exception& error) {
    fmt::print(err, "\nerror: {}\n", error.what());
    return StopOnSignals::requested() ? kInterrupted : kRunFailed;
  }
  Json objective = Json::array();
  for (const auto& term : definition.objective) objective.push_back(case_metric_json(term, false));
  Json budget = Json::array();
  for (const auto& b : definition.budget) budget.push_back(case_metric_json(b, true));
  const Json tuned = {
      {"schema_version", 1},
      {"suite", {{"name", suite.name}, {"sha256", suite.sha256}, {"run_hash", suite.run_hash}}},
      {"training", {{"sweep", definition.training_sweep}, {"hash", training_hash(training)}}},
      {"test", {{"sweep", definition.test_sweep}}},
      {"objective", objective},
      {"budget", budget},
      {"unsettled_penalty", definition.unsettled_penalty},
      {"optimizer", optimizer_json(definition.optimizer)},
      {"early_stopping", definition.early_stopping},
      {"controllers", controllers}};
  write_file_atomically(dir / "tuned.json",
                        [&](std::ostream& file) { file << tuned.dump(1) << '\n'; });
  write_file_atomically(dir / "tuning-timing.json",
                        [&](std::ostream& file) { file << timing.dump(1) << '\n'; });
  write_file_atomically(dir / "comparison.md", [&](std::ostream& file) {
    file << render_table(tuning_comparison_table(tuned), TableFormat::kMarkdown);
  });
  write_file_atomically(dir / "index.html",
                        [&](std::ostream& file) { file << render_tuning_page(tuned); });
  if (!options.quiet) {
    fmt::print(out, "{:<20} {:>14} {:>14} {:>14} {:>10}\n", "controller", "train obj.",
               "test tuned", "test default", "feasible");
    for (const auto& c : controllers) {
      const auto number = [](const Json& v) {
        return v.is_null() ? std::string("failed") : fmt::format("{:.6g}", v.get<double>());
      };
      fmt::print(out, "{:<20} {:>14} {:>14} {:>14} {:>10}\n", c["type"].get<std::string>(),
                 number(c["training"]["objective"]), number(c["test"]["tuned"]["objective"]),
                 number(c["test"]["untuned"]["objective"]),
                 c["feasible"].get<bool>() ? "yes" : "no");
    }
    fmt::print(out, "\ntuned: {}\nhistory: {}\ncomparison: {}\nweb page: {}\n",
               (dir / "tuned.json").string(), (dir / "history.jsonl").string(),
               (dir / "comparison.md").string(), (dir / "index.html").string());
  }
  return kSuccess;
}

}  // namespace ctrlbench::cli
