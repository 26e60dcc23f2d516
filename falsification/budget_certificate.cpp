#include "falsification/budget_certificate.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "falsification/falsify_settings.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// The controller's run of the test sweep at its grid point, before the sweep's draws.
const SweepRun& test_point_of(const std::vector<SweepRun>& points, const std::string& sweep,
                              const std::string& type) {
  for (const SweepRun& point : points) {
    if (point.run.at("controller").value("type", std::string()) == type) return point;
  }
  throw std::logic_error(fmt::format("sweep '{}' has no run of '{}'", sweep, type));
}

/// How a case's run JSON becomes a run: as the suite reads its runs.
std::function<RunSpec(const Json&)> suite_run_reader(const Suite& suite) {
  const std::filesystem::path base = std::filesystem::path(suite.file).parent_path();
  return [&suite, base](const Json& run) { return parse_run(run, suite.file, base, suite.limits); };
}

}  // namespace

Requirement budget_requirement(const CaseMetric& budget) {
  Requirement requirement;
  requirement.column = budget.column;
  requirement.sense = RequirementSense::kAtMost;
  requirement.bound = budget.at_most;
  requirement.per_joint = budget.at_most_per_joint;
  requirement.json_path = budget.json_path;
  return requirement;
}

bool TuningCertificate::violated() const {
  return std::any_of(budgets.begin(), budgets.end(),
                     [](const BudgetSearch& b) { return b.found.violated(); });
}

void check_certificate_box(const TuningDefinition& section, const Suite& suite) {
  const auto read_run = suite_run_reader(suite);
  const std::vector<SweepRun> points = sweep_grid_points(suite, section.test_sweep);
  for (const ControllerTuning& tuning : section.controllers) {
    const SweepRun& point = test_point_of(points, section.test_sweep, tuning.type);
    SearchBox(section.certify.value().box, read_run(point.run).resolved_json())
        .check_extremes(point.run, point.id, [&](const Json& run) { read_run(run); });
  }
}

TuningCertificate certify_budgets(const TuningDefinition& section, std::size_t controller,
                                  const Suite& suite, const Json& params) {
  const CertifySettings& settings = section.certify.value();
  const std::string& type = section.controllers.at(controller).type;
  Json nominal =
      test_point_of(sweep_grid_points(suite, section.test_sweep), section.test_sweep, type).run;
  nominal["controller"]["params"] = params;
  const auto read_run = suite_run_reader(suite);
  const Json resolved = read_run(nominal).resolved_json();
  TuningCertificate certificate;
  Json budgets = Json::array();
  for (std::size_t b = 0; b < section.budget.size(); ++b) {
    const CaseMetric& budget = section.budget[b];
    if (budget.aggregate != CaseAggregate::kMax) continue;
    BudgetSearch search;
    search.budget = b;
    search.requirement = budget_requirement(budget);
    // A certificate reports the worst case found: no early stop at the first violation.
    const FalsifyTarget target{&search.requirement,
                               &settings.search,
                               false,
                               nominal,
                               SearchBox(settings.box, resolved),
                               read_run};
    search.found = search_with_baseline(target, fmt::format("{}.{}.b{}", section.id, type, b + 1));
    Json entry = {{"budget", b}, {"requirement", search.requirement.text()}};
    entry.update(falsify_result_json(target, search.found, std::string()));
    if (const SearchOutcome* worst = search.found.worst()) {
      const std::vector<double>& values = worst->cases[*worst->worst].values;
      search.inputs = target.box.inputs(values);
      if (worst->worst_check().violated) search.counterexample = target.box.run_at(nominal, values);
    }
    if (entry.contains("worst")) entry["worst"].erase("counterexample");
    budgets.push_back(std::move(entry));
    if (certificate.json.is_null()) {
      certificate.json = {{"box", target.box.to_json()},
                          {"search", falsify_settings::search().to_json(settings.search)},
                          {"confidence", settings.confidence}};
    }
    certificate.budgets.push_back(std::move(search));
  }
  certificate.json["budgets"] = std::move(budgets);
  return certificate;
}

}  // namespace ctrlbench
