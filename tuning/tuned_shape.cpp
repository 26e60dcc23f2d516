#include "tuning/tuned_shape.hpp"

#include <map>
#include <string>

#include <fmt/format.h>

#include "core/json/json_path.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "core/params/identifier.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;
using S = JsonShape;

/// An objective term as declared: {metric, aggregate, weight}.
S objective_term_shape() {
  return S::object({required_member("metric", S::string()),
                    required_member("aggregate", S::string()),
                    required_member("weight", S::number())});
}

/// A budget as declared: {metric, aggregate, at_most} or {..., at_most_per_joint} (which one
/// is there is checked by tuned_consistency_problem).
S budget_shape() {
  return S::object({required_member("metric", S::string()),
                    required_member("aggregate", S::string()),
                    optional_member("at_most", S::number()),
                    optional_member("at_most_per_joint", S::array_of(S::number()))});
}

/// A sweep's cases as the statement describes them: {sweep, cases, seed, random axes}.
S cases_shape() {
  const S axis =
      S::object({required_member("path", S::string()), required_member("distribution", S::string()),
                 optional_member("apply", S::string()), optional_member("low", S::number()),
                 optional_member("high", S::number()), optional_member("mean", S::number()),
                 optional_member("std", S::number())});
  return S::object({required_member("sweep", S::string()), required_member("cases", S::count()),
                    optional_member("seed", S::count().or_null()),
                    optional_member("random", S::array_of(axis))});
}

/// A budget's value over some cases: {value, worst_excess, cases_over} (null: a case failed).
S budget_result_shape(bool held_out) {
  std::vector<JsonShape::Member> members{required_member("value", S::number().or_null())};
  if (held_out) {
    members.push_back(required_member("worst_excess", S::number().or_null()));
    members.push_back(required_member("cases_over", S::count()));
  }
  return S::object(std::move(members));
}

/// One set of gains on the test cases (tuning/held_out_metrics.hpp).
S held_out_shape() {
  const S metric =
      S::object({required_member("label", S::string()), required_member("unit", S::string()),
                 required_member("mean", S::number().or_null()),
                 optional_member("settled", S::count()), required_member("cases", S::count())});
  return S::object({required_member("objective", S::number().or_null()),
                    optional_member("objective_interval", S::array_of(S::number()).or_null()),
                    required_member("cases", S::count()),
                    required_member("failed_cases", S::count()),
                    required_member("budget", S::array_of(budget_result_shape(true))),
                    required_member("metrics", S::array_of(metric))});
}

/// A tuned budget's certificate (tuning/certified_tuning.hpp): per budget of aggregate max its
/// worst case found, its held-out violations and their bound.
S certificate_shape() {
  const S worst = S::object(
      {required_member("margin", S::number()), required_member("value", S::number().or_null()),
       required_member("inputs", S::map_of(S::any())), required_member("outcome", S::string())});
  const S held_out =
      S::object({required_member("cases", S::count()), required_member("violations", S::count()),
                 required_member("upper_bound", S::number())});
  const S budget = S::object(
      {required_member("budget", S::count()), required_member("requirement", S::string()),
       required_member("violated", S::boolean()), optional_member("worst", worst),
       required_member("held_out", held_out),
       required_member("scenario",
                       S::object({required_member("epsilon_if_convex", S::number().or_null())}))});
  return S::object({required_member("confidence", S::number()),
                    required_member("budgets", S::array_of(budget))});
}

/// A robust tuning's rounds.
S robust_shape() {
  const S round = S::object({required_member("round", S::count()),
                             required_member("cases_added", S::array_of(S::any())),
                             required_member("budgets", S::array_of(S::any()))});
  return S::object(
      {required_member("rounds", S::array_of(round)), required_member("ended", S::string()),
       required_member("held_out_violations",
                       S::object({required_member("first_round", S::array_of(S::count())),
                                  required_member("last_round", S::array_of(S::count()))}))});
}

S controller_shape() {
  const S replicate = S::object({required_member("seed", S::count()),
                                 required_member("training_objective", S::number().or_null()),
                                 required_member("test_objective", S::number().or_null()),
                                 required_member("feasible", S::boolean())});
  const S stage =
      S::object({required_member("stage", S::string()), required_member("algorithm", S::string()),
                 required_member("evaluations", S::count()),
                 required_member("restarts", S::count()), required_member("stopped", S::string())});
  return S::object({
      required_member("type", S::string()),
      required_member("free", S::map_of(S::number())),
      required_member("feasible", S::boolean()),
      required_member("evaluations", S::count()),
      optional_member("at_bound", S::array_of(S::string())),
      optional_member("converged", S::boolean().or_null()),
      optional_member("replicate_spread", S::number().or_null()),
      optional_member("replicates", S::array_of(replicate)),
      optional_member("stages", S::array_of(stage)),
      required_member("convergence", S::array_of(S::number().or_null())),
      optional_member("local_from_evaluation", S::count()),
      required_member(
          "training",
          S::object({required_member("objective", S::number().or_null()),
                     required_member("budget", S::array_of(budget_result_shape(false)))})),
      required_member("test", S::object({required_member("tuned", held_out_shape()),
                                         required_member("untuned", held_out_shape())})),
      required_member(
          "training_runs",
          S::object({required_member("total", S::count()),
                     required_member("stopped_early",
                                     S::object({required_member("budget", S::count()),
                                                required_member("incumbent", S::count())}))})),
      optional_member("certificate", certificate_shape()),
      optional_member("robust", robust_shape()),
  });
}

S section_shape() {
  const S search_range =
      S::object({required_member("name", S::string()), required_member("low", S::number()),
                 required_member("high", S::number()), required_member("scale", S::string())});
  const S optimizer = S::object(
      {required_member("global", S::string()), required_member("global_evaluations", S::count()),
       required_member("local", S::string()), required_member("local_evaluations", S::count()),
       required_member("seed", S::count()), optional_member("replicate_tolerance", S::number())});
  const S front =
      S::object({required_member("id", S::string()), required_member("metric", S::string()),
                 required_member("budget", S::count()), required_member("at_most", S::number())});
  const S ranking = S::object(
      {required_member("replicates", S::count()), required_member("same_ranking", S::boolean())});
  return S::object({
      required_member("id", S::string()),
      optional_member("description", S::string()),
      optional_member("search", S::map_of(S::array_of(search_range))),
      required_member("training", cases_shape()),
      required_member("test", cases_shape()),
      required_member("objective", S::array_of(objective_term_shape())),
      required_member("budget", S::array_of(budget_shape())),
      required_member("optimizer", optimizer),
      optional_member("early_stopping", S::boolean()),
      optional_member("front", front),
      optional_member("variant_of", S::string()),
      optional_member("replicate_ranking", ranking),
      required_member("controllers", S::array_of(controller_shape())),
  });
}

}  // namespace

const JsonShape& tuned_shape() {
  static const JsonShape shape =
      S::object({required_member("suite", S::object({required_member("name", S::string()),
                                                     required_member("sha256", S::string()),
                                                     required_member("run_hash", S::string())})),
                 required_member("sections", S::array_of(section_shape()))});
  return shape;
}

std::optional<ShapeProblem> tuned_consistency_problem(const Json& tuned) {
  const Json& sections = tuned.at("sections");
  // The points of one front share its metric and budget: its table reads them from the first.
  std::map<std::string, const Json*> first_point;
  for (std::size_t s = 0; s < sections.size(); ++s) {
    if (!sections[s].contains("front")) continue;
    const Json& front = sections[s].at("front");
    const auto [first, inserted] = first_point.emplace(front.at("id").get<std::string>(), &front);
    if (!inserted && (front.at("budget") != first->second->at("budget") ||
                      front.at("metric") != first->second->at("metric"))) {
      return ShapeProblem{member_path(element_path("sections", s), "front"),
                          "a point of a front with another budget or metric than its first point"};
    }
  }
  for (std::size_t s = 0; s < sections.size(); ++s) {
    const Json& section = sections[s];
    const std::string section_path = element_path("sections", s);
    // Ids and types become file names (front-ID.svg, convergence-SECTION-TYPE.svg): names only.
    const auto name_at = [](const Json& name,
                            const std::string& at) -> std::optional<ShapeProblem> {
      const std::string problem = name_problem(name.get_ref<const std::string&>());
      if (problem.empty()) return std::nullopt;
      return ShapeProblem{at, "not a name: " + problem};
    };
    if (auto problem = name_at(section.at("id"), member_path(section_path, "id"))) return problem;
    if (section.contains("front")) {
      if (auto problem = name_at(section.at("front").at("id"),
                                 member_path(member_path(section_path, "front"), "id"))) {
        return problem;
      }
    }
    if (section.contains("variant_of")) {
      // The section a variant gives way to, when the file holds it (a tuning of some sections
      // may hold the variant alone): a plain section of the same cases.
      const std::string path = member_path(section_path, "variant_of");
      if (auto problem = name_at(section.at("variant_of"), path)) return problem;
      for (const Json& other : sections) {
        if (other.at("id") != section.at("variant_of")) continue;
        if (&other == &section || other.contains("variant_of") ||
            other.at("training").at("sweep") != section.at("training").at("sweep") ||
            other.at("test").at("sweep") != section.at("test").at("sweep")) {
          return ShapeProblem{path, "names a section that is itself a variant, or of other sweeps"};
        }
      }
    }
    const std::size_t budgets = section.at("budget").size();
    if (section.contains("replicate_ranking") &&
        !section.at("optimizer").contains("replicate_tolerance")) {
      return ShapeProblem{member_path(section_path, "optimizer"),
                          "a tuning with replicates and no replicate_tolerance"};
    }
    // The metrics the tables name and look up.
    for (const char* list : {"objective", "budget"}) {
      const Json& terms = section.at(list);
      for (std::size_t t = 0; t < terms.size(); ++t) {
        const std::string& metric = terms[t].at("metric").get_ref<const std::string&>();
        if (!find_metric_column(metric)) {
          return ShapeProblem{
              member_path(element_path(member_path(section_path, list), t), "metric"),
              fmt::format("unknown metric '{}'", printable_excerpt(metric))};
        }
      }
    }
    for (std::size_t b = 0; b < budgets; ++b) {
      const Json& budget = section.at("budget")[b];
      if (budget.contains("at_most") == budget.contains("at_most_per_joint")) {
        return ShapeProblem{element_path(member_path(section_path, "budget"), b),
                            "expected exactly one of at_most and at_most_per_joint"};
      }
    }
    if (section.contains("front") &&
        section.at("front").at("budget").get<std::size_t>() >= budgets) {
      return ShapeProblem{member_path(member_path(section_path, "front"), "budget"),
                          fmt::format("names budget {} of a section with {}",
                                      section.at("front").at("budget").dump(), budgets)};
    }
    const Json& controllers = section.at("controllers");
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      const Json& controller = controllers[c];
      const std::string path = element_path(member_path(section_path, "controllers"), c);
      if (auto problem = name_at(controller.at("type"), member_path(path, "type"))) return problem;
      const auto budget_count = [&](const Json& list,
                                    const std::string& where) -> std::optional<ShapeProblem> {
        if (list.size() == budgets) return std::nullopt;
        return ShapeProblem{member_path(path, where),
                            fmt::format("{} entries; expected {}, one per budget of the section",
                                        list.size(), budgets)};
      };
      if (auto problem = budget_count(controller.at("training").at("budget"), "training.budget")) {
        return problem;
      }
      for (const char* gains : {"tuned", "untuned"}) {
        const Json& test = controller.at("test").at(gains);
        if (auto problem = budget_count(test.at("budget"), fmt::format("test.{}.budget", gains))) {
          return problem;
        }
        // The held-out metrics are the table's columns: the same labels in the same order.
        const Json& first = controllers.front().at("test").at("tuned").at("metrics");
        const Json& metrics = test.at("metrics");
        bool same = metrics.size() == first.size();
        for (std::size_t m = 0; same && m < metrics.size(); ++m) {
          same = metrics[m].at("label") == first[m].at("label");
        }
        if (!same) {
          return ShapeProblem{member_path(path, fmt::format("test.{}.metrics", gains)),
                              "not the held-out metrics of the section's first controller"};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace ctrlbench
