#include "tuning/tuned_file.hpp"

#include "tuning/tuned_document.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

// Each reader follows tuning/tuned_shape.cpp: a required member is read with at(), an optional
// one only when it is there.

std::optional<double> tuned_number(const Json& value) {
  return value.is_number() ? std::optional<double>(value.get<double>()) : std::nullopt;
}

std::optional<double> tuned_optional_number(const Json& object, const char* key) {
  const auto found = object.find(key);
  return found == object.end() ? std::nullopt : tuned_number(*found);
}

TunedCases tuned_cases_of(const Json& json) {
  TunedCases cases;
  cases.sweep = json.at("sweep").get<std::string>();
  cases.cases = json.at("cases").get<std::uint64_t>();
  if (json.contains("seed") && !json.at("seed").is_null()) {
    cases.seed = json.at("seed").get<std::uint64_t>();
  }
  for (const auto& axis : json.value("random", Json::array())) {
    cases.random.push_back(
        {axis.at("path").get<std::string>(), axis.at("distribution").get<std::string>(),
         axis.value("apply", std::string()), tuned_optional_number(axis, "low"),
         tuned_optional_number(axis, "high"), tuned_optional_number(axis, "mean"),
         tuned_optional_number(axis, "std")});
  }
  return cases;
}

TunedCaseMetric tuned_case_metric_of(const Json& json) {
  TunedCaseMetric metric;
  metric.metric = json.at("metric").get<std::string>();
  metric.aggregate = json.at("aggregate").get<std::string>();
  if (json.contains("weight")) metric.weight = json.at("weight").get<double>();
  if (json.contains("at_most")) metric.at_most = json.at("at_most").get<double>();
  if (json.contains("at_most_per_joint")) {
    metric.at_most_per_joint = json.at("at_most_per_joint").get<std::vector<double>>();
  }
  return metric;
}

std::vector<TunedBudgetResult> tuned_budget_results_of(const Json& list) {
  std::vector<TunedBudgetResult> results;
  for (const auto& entry : list) {
    results.push_back({tuned_number(entry.at("value")),
                       tuned_optional_number(entry, "worst_excess"),
                       entry.value("cases_over", std::uint64_t{0})});
  }
  return results;
}

TunedHeldOut tuned_held_out_of(const Json& json) {
  TunedHeldOut held_out;
  held_out.objective = tuned_number(json.at("objective"));
  const Json interval = json.value("objective_interval", Json());
  if (interval.is_array() && interval.size() == 2) {
    held_out.objective_interval = {interval[0].get<double>(), interval[1].get<double>()};
  }
  held_out.cases = json.at("cases").get<std::uint64_t>();
  held_out.failed_cases = json.at("failed_cases").get<std::uint64_t>();
  held_out.budget = tuned_budget_results_of(json.at("budget"));
  for (const auto& metric : json.at("metrics")) {
    TunedMetricMean mean{metric.at("label").get<std::string>(),
                         metric.at("unit").get<std::string>(), tuned_number(metric.at("mean")),
                         std::nullopt, metric.at("cases").get<std::uint64_t>()};
    if (metric.contains("settled")) mean.settled = metric.at("settled").get<std::uint64_t>();
    held_out.metrics.push_back(std::move(mean));
  }
  return held_out;
}

TunedController tuned_controller_of(const Json& json) {
  TunedController c;
  c.type = json.at("type").get<std::string>();
  c.free = json.at("free").get<std::map<std::string, double>>();
  c.feasible = json.at("feasible").get<bool>();
  c.evaluations = json.at("evaluations").get<std::uint64_t>();
  c.at_bound = json.value("at_bound", std::vector<std::string>());
  if (json.contains("converged") && json.at("converged").is_boolean()) {
    c.converged = json.at("converged").get<bool>();
  }
  c.replicate_spread = tuned_optional_number(json, "replicate_spread");
  for (const auto& r : json.value("replicates", Json::array())) {
    c.replicates.push_back({r.at("seed").get<std::uint64_t>(),
                            tuned_number(r.at("training_objective")),
                            tuned_number(r.at("test_objective")), r.at("feasible").get<bool>()});
  }
  for (const auto& s : json.value("stages", Json::array())) {
    c.stages.push_back({s.at("stage").get<std::string>(), s.at("algorithm").get<std::string>(),
                        s.at("stopped").get<std::string>(),
                        s.at("evaluations").get<std::uint64_t>(),
                        s.at("restarts").get<std::uint64_t>()});
  }
  for (const auto& value : json.at("convergence")) c.convergence.push_back(tuned_number(value));
  c.local_from_evaluation = json.value("local_from_evaluation", std::uint64_t{0});
  c.training_objective = tuned_number(json.at("training").at("objective"));
  c.training_budget = tuned_budget_results_of(json.at("training").at("budget"));
  c.tuned = tuned_held_out_of(json.at("test").at("tuned"));
  c.untuned = tuned_held_out_of(json.at("test").at("untuned"));
  const Json& runs = json.at("training_runs");
  c.training_runs = runs.at("total").get<std::uint64_t>();
  c.stopped_over_budget = runs.at("stopped_early").at("budget").get<std::uint64_t>();
  c.stopped_by_incumbent = runs.at("stopped_early").at("incumbent").get<std::uint64_t>();
  if (json.contains("certificate")) {
    const Json& certificate = json.at("certificate");
    for (const auto& b : certificate.at("budgets")) {
      TunedCertificate t;
      t.budget = b.at("budget").get<std::size_t>();
      t.requirement = b.at("requirement").get<std::string>();
      t.violated = b.at("violated").get<bool>();
      if (b.contains("worst")) {
        t.worst_value = tuned_number(b.at("worst").at("value"));
        t.worst_margin = b.at("worst").at("margin").get<double>();
        t.worst_inputs = b.at("worst").at("inputs");
      }
      t.held_out_cases = b.at("held_out").at("cases").get<std::uint64_t>();
      t.held_out_violations = b.at("held_out").at("violations").get<std::uint64_t>();
      t.upper_bound = b.at("held_out").at("upper_bound").get<double>();
      t.confidence = certificate.at("confidence").get<double>();
      t.epsilon_if_convex = tuned_number(b.at("scenario").at("epsilon_if_convex"));
      c.certificates.push_back(std::move(t));
    }
  }
  if (json.contains("robust")) {
    const Json& robust = json.at("robust");
    const Json& held = robust.at("held_out_violations");
    const std::size_t rounds = robust.at("rounds").size();
    c.robust = TunedRobust{rounds == 0 ? 0 : rounds - 1, robust.at("ended").get<std::string>(),
                           held.at("first_round").get<std::vector<std::uint64_t>>(),
                           held.at("last_round").get<std::vector<std::uint64_t>>()};
  }
  return c;
}

TunedSection tuned_section_of(const Json& json) {
  TunedSection s;
  s.id = json.at("id").get<std::string>();
  s.description = json.value("description", std::string());
  const Json search = json.value("search", Json::object());
  for (const auto& [type, ranges] : search.items()) {
    auto& list = s.search[type];
    for (const auto& r : ranges) {
      list.push_back({r.at("name").get<std::string>(), r.at("low").get<double>(),
                      r.at("high").get<double>(), r.at("scale").get<std::string>()});
    }
  }
  s.training = tuned_cases_of(json.at("training"));
  s.test = tuned_cases_of(json.at("test"));
  for (const auto& term : json.at("objective")) s.objective.push_back(tuned_case_metric_of(term));
  for (const auto& budget : json.at("budget")) s.budget.push_back(tuned_case_metric_of(budget));
  const Json& o = json.at("optimizer");
  s.optimizer = {o.at("global").get<std::string>(),
                 o.at("local").get<std::string>(),
                 o.at("global_evaluations").get<std::uint64_t>(),
                 o.at("local_evaluations").get<std::uint64_t>(),
                 o.at("seed").get<std::uint64_t>(),
                 tuned_optional_number(o, "replicate_tolerance")};
  s.early_stopping = json.value("early_stopping", true);
  if (json.contains("front")) {
    const Json& f = json.at("front");
    s.front = TunedFrontPoint{f.at("id").get<std::string>(), f.at("metric").get<std::string>(),
                              f.at("budget").get<std::size_t>(), f.at("at_most").get<double>()};
  }
  s.variant_of = json.value("variant_of", std::string());
  if (json.contains("replicate_ranking")) {
    s.ranked_replicates = json.at("replicate_ranking").at("replicates").get<std::uint64_t>();
    s.same_ranking = json.at("replicate_ranking").at("same_ranking").get<bool>();
  }
  for (const auto& controller : json.at("controllers")) {
    s.controllers.push_back(tuned_controller_of(controller));
  }
  s.declared = {{"objective", json.at("objective")},
                {"budget", json.at("budget")},
                {"optimizer", json.at("optimizer")},
                {"early_stopping", s.early_stopping}};
  return s;
}

}  // namespace

std::uint64_t TunedHeldOut::cases_held(std::size_t b) const {
  // Counts as a file holds them (up to 2^64 - 1): none held when the others exceed the cases.
  const std::uint64_t over = budget.at(b).cases_over;
  if (over > cases || failed_cases > cases - over) return 0;
  return cases - over - failed_cases;
}

const TunedSection* TunedFile::section(const std::string& id) const {
  for (const auto& s : sections) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

TunedFile tuned_file_of(const Json& checked) {
  TunedFile file;
  const Json& suite = checked.at("suite");
  file.suite_name = suite.at("name").get<std::string>();
  file.suite_sha256 = suite.at("sha256").get<std::string>();
  file.suite_run_hash = suite.at("run_hash").get<std::string>();
  for (const auto& section : checked.at("sections"))
    file.sections.push_back(tuned_section_of(section));
  return file;
}

TunedFile read_tuned_file(const std::filesystem::path& file) {
  return tuned_file_of(read_tuned_document(file));
}

}  // namespace ctrlbench
