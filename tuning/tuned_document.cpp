#include "tuning/tuned_document.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_reader.hpp"
#include "core/support/printable_text.hpp"
#include "tuning/tuned_shape.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

Json optimizer_json(const OptimizerSettings& settings) {
  Json out = {{"global", std::string(name_of(kGlobalAlgorithmNames, settings.global))},
              {"global_evaluations", settings.global_evaluations},
              {"local", std::string(name_of(kLocalAlgorithmNames, settings.local))},
              {"local_evaluations", settings.local_evaluations},
              {"population", settings.population},
              {"seed", settings.seed},
              {"wall_time", settings.wall_time}};
  // Written when there are several, so that a tuning of one replicate keeps its bytes.
  if (settings.replicates > 1) {
    out["replicates"] = settings.replicates;
    out["replicate_tolerance"] = settings.replicate_tolerance;
  }
  return out;
}

}  // namespace

Json case_metric_json(const CaseMetric& metric, bool is_budget) {
  Json out = {{"metric", metric.column.name},
              {"aggregate", std::string(name_of(kCaseAggregateNames, metric.aggregate))}};
  if (is_budget && !metric.at_most_per_joint.empty()) {
    out["at_most_per_joint"] = metric.at_most_per_joint;
  } else if (is_budget) {
    out["at_most"] = metric.at_most;
  } else {
    out["weight"] = metric.weight;
  }
  return out;
}

std::string training_hash(const std::vector<std::vector<const RunSpec*>>& training) {
  Json resolved = Json::array();
  for (const auto& runs : training) {
    for (const RunSpec* run : runs) resolved.push_back(run->resolved_json());
  }
  return sha256_hex(resolved.dump());
}

Json section_declaration_json(const TuningDefinition& section, const Suite& suite,
                              const std::string& training_cases_hash) {
  // What a paper states of the cases: how many per controller, and how they were drawn.
  const auto cases_json = [&](const std::string& sweep_id) {
    const auto sweep = std::find_if(suite.sweeps.begin(), suite.sweeps.end(),
                                    [&](const SweepDefinition& s) { return s.id == sweep_id; });
    const Json summary = sweep->summary_json();
    return Json{{"sweep", sweep_id},
                {"cases", runs_per_controller(section, suite, sweep_id).front().size()},
                {"seed", summary.at("samples") == 0 ? Json() : summary.at("seed")},
                {"random", summary.at("random")}};
  };
  Json training = cases_json(section.training_sweep);
  training["hash"] = training_cases_hash;
  Json objective = Json::array();
  for (const auto& term : section.objective) objective.push_back(case_metric_json(term, false));
  Json budget = Json::array();
  for (const auto& b : section.budget) budget.push_back(case_metric_json(b, true));
  // The search box of every controller, as a paper states it: each free parameter's bounds,
  // scale and unit.
  Json search = Json::object();
  for (const ControllerTuning& tuning : section.controllers) {
    Json free = Json::array();
    for (const FreeParameter& parameter : tuning.free) {
      free.push_back({{"name", parameter.name},
                      {"low", parameter.low},
                      {"high", parameter.high},
                      {"scale", std::string(name_of(kParameterScaleNames, parameter.scale))},
                      {"unit", parameter.unit}});
    }
    search[tuning.type] = std::move(free);
  }
  Json out = {{"id", section.id},
              {"description", section.description},
              {"search", std::move(search)},
              {"training", std::move(training)},
              {"test", cases_json(section.test_sweep)},
              {"objective", objective},
              {"budget", budget},
              {"unsettled_penalty", section.unsettled_penalty},
              {"optimizer", optimizer_json(section.optimizer)},
              {"early_stopping", section.early_stopping}};
  if (section.front) {
    const FrontPoint& front = *section.front;
    out["front"] = {{"id", front.id},
                    {"budget", front.budget},
                    {"metric", section.budget[front.budget].column.name},
                    {"at_most", front.at_most},
                    {"point", front.point},
                    {"points", front.points},
                    {"warm_start_from", front.warm_from.empty() ? Json() : Json(front.warm_from)}};
  }
  if (!section.variant_of.empty()) out["variant_of"] = section.variant_of;
  return out;
}

Json tuned_document(const Suite& suite, const std::vector<Json>& declarations,
                    const std::vector<Json>& controllers) {
  Json sections = Json::array();
  for (std::size_t s = 0; s < declarations.size(); ++s) {
    Json section = declarations[s];
    section["controllers"] = controllers[s];
    sections.push_back(std::move(section));
  }
  return {{"schema_version", kTunedSchemaVersion},
          {"suite", {{"name", suite.name}, {"sha256", suite.sha256}, {"run_hash", suite.run_hash}}},
          {"sections", sections}};
}

void add_replicate_rankings(Json& tuned) {
  for (auto& section : tuned.at("sections")) {
    const Json& controllers = section.at("controllers");
    std::size_t replicates = 0;
    for (const auto& controller : controllers) {
      replicates = controller.contains("replicates") ? controller.at("replicates").size() : 0;
      if (replicates < 2) break;
    }
    if (replicates < 2 || controllers.empty()) continue;
    Json rankings = Json::array();
    for (std::size_t r = 0; r < replicates; ++r) {
      std::vector<std::pair<double, std::string>> order;
      for (const auto& controller : controllers) {
        const Json& objective = controller.at("replicates").at(r).at("test_objective");
        order.emplace_back(objective.is_number() ? objective.get<double>() : HUGE_VAL,
                           controller.at("type").get<std::string>());
      }
      std::stable_sort(order.begin(), order.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      Json ranking = Json::array();
      for (const auto& [objective, type] : order) ranking.push_back(type);
      rankings.push_back(std::move(ranking));
    }
    const bool same = std::all_of(rankings.begin(), rankings.end(),
                                  [&](const Json& ranking) { return ranking == rankings.front(); });
    section["replicate_ranking"] = {
        {"replicates", replicates}, {"rankings", rankings}, {"same_ranking", same}};
  }
}

Json tuned_document_from_text(const std::string& text, const std::filesystem::path& file) {
  Json document;
  try {
    document = parse_json_text(text, file.string());
  } catch (const InputError& error) {
    // A path in a suite may name any readable file: what it holds is not quoted back.
    throw InputError(file.string(), "",
                     "not a JSON document; allowed: a tuned.json written by `ctrlbench tune`",
                     error.line());
  }
  return checked_tuned_document(std::move(document), text, file);
}

Json checked_tuned_document(Json document, const std::string& text,
                            const std::filesystem::path& file) {
  if (!document.is_object()) {
    throw InputError(
        file.string(), "",
        "expected the object `ctrlbench tune` writes, got " + json_type_name(document));
  }
  const Json version = document.value("schema_version", Json());
  if (version != kTunedSchemaVersion) {
    throw InputError(
        file.string(), "schema_version",
        fmt::format("tuned.json of schema version {}; allowed: {} (this ctrlbench "
                    "reads version {}; tune again to update an older file)",
                    printable_excerpt(version.dump()), kTunedSchemaVersion, kTunedSchemaVersion))
        .at_line(JsonLineMap(text).line_of("schema_version"));
  }
  auto problem = tuned_shape().check(document, "");
  if (!problem) problem = tuned_consistency_problem(document);
  if (problem) {
    throw InputError(file.string(), problem->path,
                     problem->detail + "; allowed: a tuned.json as `ctrlbench tune` wrote it",
                     JsonLineMap(text).line_of(problem->path));
  }
  return document;
}

Json read_tuned_document(const std::filesystem::path& file) {
  return tuned_document_from_text(read_text_file(file, FileKind::kOther), file);
}

}  // namespace ctrlbench
