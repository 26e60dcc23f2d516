#include "tuning/certified_tuning.hpp"

#include <deque>
#include <filesystem>

#include <fmt/format.h>

#include "core/statistics/violation_bounds.hpp"
#include "falsification/budget_certificate.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// Per certified budget: how many held-out cases broke it (over the budget, or failed), with
/// the exact upper bound on the violation probability; and the scenario approach's epsilon for
/// a convex program of the same size.
void add_bounds(Json& certificate, const Json& entry, const TuningDefinition& section,
                std::size_t free_parameters, std::size_t training_cases, bool iid_training) {
  const double confidence = section.certify->confidence;
  const Json& test = entry.at("test").at("tuned");
  const auto cases = test.at("cases").get<std::uint64_t>();
  const auto failed = test.at("failed_cases").get<std::uint64_t>();
  for (Json& budget : certificate.at("budgets")) {
    const auto b = budget.at("budget").get<std::size_t>();
    const std::uint64_t broken =
        std::min(cases, test.at("budget").at(b).at("cases_over").get<std::uint64_t>() + failed);
    budget["held_out"] = {
        {"cases", cases},
        {"violations", broken},
        {"violation_rate",
         cases == 0 ? Json() : Json(static_cast<double>(broken) / static_cast<double>(cases))},
        {"upper_bound", clopper_pearson_upper(cases, broken, confidence)}};
    // Campi and Garatti (2008) hold for a convex program met on i.i.d. cases; a tuning is not
    // convex, and a robust one's added cases are not drawn from the distribution.
    budget["scenario"] = {
        {"training_cases", training_cases},
        {"free_parameters", free_parameters},
        {"feasible", entry.at("feasible")},
        {"epsilon_if_convex",
         iid_training && entry.at("feasible").get<bool>()
             ? Json(convex_scenario_epsilon(training_cases, free_parameters, confidence))
             : Json()}};
  }
}

/// A round's record: what it added, what it reached, what its certificate found.
Json round_json(long long round, const Json& added, const Json& entry,
                const TuningCertificate& certificate) {
  Json worst = Json::array();
  for (const BudgetSearch& b : certificate.budgets) {
    const SearchOutcome* found = b.found.worst();
    worst.push_back(
        {{"requirement", b.requirement.text()},
         {"violated", b.found.violated()},
         {"worst_margin", found ? Json(found->worst_check().margin) : Json()},
         {"worst_value",
          found && found->worst_check().value ? Json(*found->worst_check().value) : Json()}});
  }
  return {{"round", round},
          {"cases_added", added},
          {"free", entry.at("free")},
          {"feasible", entry.at("feasible")},
          {"training_objective", entry.at("training").at("objective")},
          {"budgets", std::move(worst)}};
}

/// Each budget's held-out violations of an entry: over the budget, or failed.
Json held_out_violations(const Json& entry) {
  const Json& test = entry.at("test").at("tuned");
  Json out = Json::array();
  for (const Json& budget : test.at("budget")) {
    out.push_back(budget.at("cases_over").get<std::uint64_t>() +
                  test.at("failed_cases").get<std::uint64_t>());
  }
  return out;
}

}  // namespace

TuningJobResult run_certified_tuning_job(const TuningDefinition& section, std::size_t controller,
                                         const Suite& suite,
                                         const std::vector<const RunSpec*>& training,
                                         const std::vector<const RunSpec*>& test,
                                         const TunerOptions& options) {
  const CertifySettings& settings = section.certify.value();
  const ControllerTuning& tuning = section.controllers.at(controller);
  TuningJobResult result = run_tuning_job(section, controller, training, test, options);
  TuningCertificate certificate =
      certify_budgets(section, controller, suite, result.entry.at("params"));
  if (settings.robust_rounds == 0) {
    add_bounds(certificate.json, result.entry, section, tuning.free.size(), training.size(), true);
    result.entry["certificate"] = std::move(certificate.json);
    return result;
  }
  const Json before = held_out_violations(result.entry);
  Json rounds = Json::array({round_json(0, Json::array(), result.entry, certificate)});
  // The cases the rounds add, kept where the training list points to them.
  std::deque<RunSpec> added;
  std::vector<const RunSpec*> cases = training;
  const std::filesystem::path base = std::filesystem::path(suite.file).parent_path();
  long long round = 0;
  while (certificate.violated() && round < settings.robust_rounds) {
    ++round;
    Json added_now = Json::array();
    for (const BudgetSearch& b : certificate.budgets) {
      if (b.counterexample.is_null()) continue;
      Json run = b.counterexample;
      run["id"] = fmt::format("{}.{}.robust-r{}-b{}", section.id, tuning.type, round, b.budget + 1);
      added.push_back(parse_run(run, suite.file, base, suite.limits));
      cases.push_back(&added.back());
      added_now.push_back({{"id", run["id"]}, {"budget", b.budget}, {"inputs", b.inputs}});
    }
    TunerOptions round_options = options;
    round_options.round = round;
    round_options.start = free_values_of(tuning, result.entry.at("params"));
    // A round starts at the gains before, which met every case but the added ones: as a warm
    // point of a budget front, a quarter of the global evaluations, all of the local ones.
    TuningDefinition warm = section;
    warm.optimizer.global_evaluations = section.optimizer.global_evaluations / 4;
    const TuningJobResult tuned = run_tuning_job(warm, controller, cases, test, round_options);
    result.entry = tuned.entry;
    result.outcome = tuned.outcome;
    result.training_seconds += tuned.training_seconds;
    result.test_seconds += tuned.test_seconds;
    certificate = certify_budgets(section, controller, suite, result.entry.at("params"));
    rounds.push_back(round_json(round, added_now, result.entry, certificate));
  }
  add_bounds(certificate.json, result.entry, section, tuning.free.size(), cases.size(), round == 0);
  result.entry["certificate"] = std::move(certificate.json);
  result.entry["robust"] = {
      {"rounds", std::move(rounds)},
      {"ended", certificate.violated() ? "rounds spent" : "no violation found"},
      {"training_cases", cases.size()},
      {"held_out_violations",
       {{"first_round", before}, {"last_round", held_out_violations(result.entry)}}}};
  return result;
}

}  // namespace ctrlbench
