// The typed reader of tuned.json (tuning/tuned_file.hpp) on the committed tunings: every field
// it gives is the member the file holds, read here straight from the parsed JSON (a null where
// the type has none), and the held cases are the closed form cases - over - failed.
#include <catch2/catch.hpp>

#include <optional>
#include <string>

#include "support/test_paths.hpp"
#include "tuning/tuned_file.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

std::optional<double> json_number(const Json& value) {
  return value.is_number() ? std::optional<double>(value.get<double>()) : std::nullopt;
}

void check_held_out(const TunedHeldOut& typed, const Json& json) {
  CHECK(typed.objective == json_number(json.at("objective")));
  const Json interval = json.value("objective_interval", Json());
  REQUIRE(typed.objective_interval.has_value() == interval.is_array());
  if (interval.is_array()) {
    CHECK(typed.objective_interval->first == interval[0].get<double>());
    CHECK(typed.objective_interval->second == interval[1].get<double>());
  }
  CHECK(typed.cases == json.at("cases").get<std::uint64_t>());
  CHECK(typed.failed_cases == json.at("failed_cases").get<std::uint64_t>());
  REQUIRE(typed.budget.size() == json.at("budget").size());
  for (std::size_t b = 0; b < typed.budget.size(); ++b) {
    const Json& budget = json.at("budget")[b];
    CHECK(typed.budget[b].value == json_number(budget.at("value")));
    CHECK(typed.budget[b].worst_excess == json_number(budget.at("worst_excess")));
    const auto over = budget.at("cases_over").get<std::uint64_t>();
    CHECK(typed.cases_held(b) == typed.cases - over - typed.failed_cases);
  }
  REQUIRE(typed.metrics.size() == json.at("metrics").size());
  for (std::size_t m = 0; m < typed.metrics.size(); ++m) {
    const Json& metric = json.at("metrics")[m];
    CHECK(typed.metrics[m].label == metric.at("label"));
    CHECK(typed.metrics[m].unit == metric.at("unit"));
    CHECK(typed.metrics[m].mean == json_number(metric.at("mean")));
    CHECK(typed.metrics[m].settled.has_value() == metric.contains("settled"));
    CHECK(typed.metrics[m].cases == metric.at("cases").get<std::uint64_t>());
  }
}

void check_controller(const TunedController& typed, const Json& json) {
  CHECK(typed.type == json.at("type"));
  CHECK(Json(typed.free) == json.at("free"));
  CHECK(typed.feasible == json.at("feasible").get<bool>());
  CHECK(typed.evaluations == json.at("evaluations").get<std::uint64_t>());
  CHECK(Json(typed.at_bound) == json.value("at_bound", Json::array()));
  const Json converged = json.value("converged", Json());
  CHECK(typed.converged.has_value() == converged.is_boolean());
  if (converged.is_boolean()) CHECK(*typed.converged == converged.get<bool>());
  REQUIRE(typed.replicates.size() == json.value("replicates", Json::array()).size());
  for (std::size_t r = 0; r < typed.replicates.size(); ++r) {
    const Json& replicate = json.at("replicates")[r];
    CHECK(typed.replicates[r].seed == replicate.at("seed").get<std::uint64_t>());
    CHECK(typed.replicates[r].test_objective == json_number(replicate.at("test_objective")));
  }
  REQUIRE(typed.convergence.size() == json.at("convergence").size());
  for (std::size_t k = 0; k < typed.convergence.size(); ++k) {
    CHECK(typed.convergence[k] == json_number(json.at("convergence")[k]));
  }
  CHECK(typed.local_from_evaluation == json.value("local_from_evaluation", std::uint64_t{0}));
  CHECK(typed.stages.size() == json.value("stages", Json::array()).size());
  CHECK(typed.training_objective == json_number(json.at("training").at("objective")));
  CHECK(typed.training_runs == json.at("training_runs").at("total").get<std::uint64_t>());
  check_held_out(typed.tuned, json.at("test").at("tuned"));
  check_held_out(typed.untuned, json.at("test").at("untuned"));
}

}  // namespace

TEST_CASE("the typed tuned.json holds what the committed files hold, field by field") {
  for (const char* name :
       {"benchmarks/tuned/fair-compare/tuned.json", "benchmarks/tuned/pareto/tuned.json"}) {
    INFO(name);
    const auto file = test::source_path(name);
    const TunedFile typed = read_tuned_file(file);
    const Json json = Json::parse(test::file_text(file));
    CHECK(typed.suite_name == json.at("suite").at("name"));
    CHECK(typed.suite_run_hash == json.at("suite").at("run_hash"));
    REQUIRE(typed.sections.size() == json.at("sections").size());
    for (std::size_t s = 0; s < typed.sections.size(); ++s) {
      const TunedSection& section = typed.sections[s];
      const Json& declared = json.at("sections")[s];
      CHECK(section.id == declared.at("id"));
      CHECK(typed.section(section.id) == &section);
      CHECK(section.training.sweep == declared.at("training").at("sweep"));
      CHECK(section.test.cases == declared.at("test").at("cases").get<std::uint64_t>());
      CHECK(section.test.random.size() ==
            declared.at("test").value("random", Json::array()).size());
      CHECK(section.objective.size() == declared.at("objective").size());
      REQUIRE(section.budget.size() == declared.at("budget").size());
      for (std::size_t b = 0; b < section.budget.size(); ++b) {
        CHECK(section.budget[b].metric == declared.at("budget")[b].at("metric"));
      }
      CHECK(section.optimizer.seed == declared.at("optimizer").at("seed").get<std::uint64_t>());
      CHECK(section.front.has_value() == declared.contains("front"));
      if (section.front) CHECK(section.front->at_most == declared.at("front").at("at_most"));
      CHECK(section.same_ranking.has_value() == declared.contains("replicate_ranking"));
      CHECK(section.declared.at("optimizer") == declared.at("optimizer"));
      REQUIRE(section.controllers.size() == declared.at("controllers").size());
      for (std::size_t c = 0; c < section.controllers.size(); ++c) {
        check_controller(section.controllers[c], declared.at("controllers")[c]);
      }
    }
    CHECK(typed.section("no-such-section") == nullptr);
  }
}

TEST_CASE("held cases are none when a file's counts do not add up") {
  TunedHeldOut held;
  held.cases = 10;
  held.failed_cases = 3;
  held.budget = {TunedBudgetResult{std::nullopt, std::nullopt, 7},
                 {std::nullopt, std::nullopt, 8},
                 {std::nullopt, std::nullopt, 11}};
  CHECK(held.cases_held(0) == 0);  // 10 - 7 - 3
  CHECK(held.cases_held(1) == 0);  // more over and failed than cases
  CHECK(held.cases_held(2) == 0);  // more over than cases
  held.failed_cases = 1;
  CHECK(held.cases_held(0) == 2);
}
