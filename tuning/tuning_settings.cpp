#include "tuning/tuning_settings.hpp"

#include <map>

#include "core/metrics/metric_declarations.hpp"
#include "core/params/identifier.hpp"
#include "core/params/json_schema.hpp"
#include "core/params/range.hpp"
#include "falsification/falsify_settings.hpp"

namespace ctrlbench::tuning_settings {

namespace {

using Json = nlohmann::json;

const Range kEvaluations = Range::closed(0, static_cast<double>(kMaxEvaluations));

Json described(Json schema, const char* description) {
  schema["description"] = description;
  return schema;
}

/// A metric by the names tables use ("settling_time@0.01", "peak_torque").
Json metric_name_schema() {
  return string_schema("a metric column, as `ctrlbench table --metrics` names it");
}

Json aggregate_schema(const char* description) {
  return described({{"enum", names_of(kCaseAggregateNames)}}, description);
}

/// A budget: {metric, aggregate, at_most (a bound, or the increasing bounds of a front) or
/// at_most_per_joint (one limit per joint)}.
Json budget_schema() {
  const Json positive = number_schema(Range::greater_than(0.0));
  const std::map<std::string, Json> properties = {
      {"metric", metric_name_schema()},
      {"aggregate", aggregate_schema("over the training cases; default max")},
      {"at_most", described({{"oneOf",
                              {positive,
                               {{"type", "array"},
                                {"items", positive},
                                {"minItems", 2},
                                {"maxItems", kMaxFrontPoints}}}}},
                            "the bound, or the increasing bounds of a budget front")},
      {"at_most_per_joint",
       described({{"type", "array"}, {"items", positive}, {"minItems", 1}},
                 "one limit per joint; the budget bounds max_i value_i / limit_i by 1")}};
  // The properties are the reader's keys, each described here.
  Json out = closed_object_schema(kBudgetKeys, properties);
  out["required"] = {"metric"};
  out["oneOf"] = {{{"required", {"at_most"}}}, {{"required", {"at_most_per_joint"}}}};
  return out;
}

/// One object, or a (non-empty, for `non_empty`) array of them.
Json one_or_many(const Json& item, bool non_empty, const char* description) {
  Json many = {{"type", "array"}, {"items", item}};
  if (non_empty) many["minItems"] = 1;
  return {{"oneOf", {item, many}}, {"description", description}};
}

Json section_schema(bool with_id) {
  Json free = object_schema(free_parameter().schema());
  free["required"] = {"name", "low", "high"};
  Json objective = object_schema(objective_term().schema());
  objective["required"] = {"metric"};
  const std::map<std::string, Json> properties = {
      {"id", name_schema(kNamePattern, "names the section in tuned.json; required in an array")},
      {"description", string_schema("free text")},
      {"training", string_schema("the id of the sweep whose runs are the training cases")},
      {"test", string_schema("the id of another sweep, random, whose runs are the held-out "
                             "test cases")},
      {"controllers",
       {{"type", "object"},
        {"minProperties", 1},
        {"additionalProperties", {{"type", "array"}, {"items", free}, {"minItems", 1}}},
        {"description", "per controller type, its free parameters and their search ranges"}}},
      {"objective", one_or_many(objective, true, "minimised: the weighted sum of its terms")},
      {"budget", one_or_many(budget_schema(), false,
                             "what the tuned gains must respect on every training case")},
      {"unsettled_penalty",
       described(number_schema(Range::at_least(0.0)),
                 "a settling-time metric counts a case that never settles as the horizon plus "
                 "this many seconds; default 1")},
      {"optimizer", object_schema(optimizer().schema())},
      {"early_stopping",
       described({{"type", "boolean"}},
                 "stop a training run once it cannot change the verdict; default true")},
      {"front", object_schema(front().schema())},
      {"certify",
       described(closed_object_schema(
                     kCertifyKeys,
                     {{"search", object_schema(falsify_settings::search().schema())},
                      {"confidence", described(number_schema(Range::open(0.0, 1.0)),
                                               "1 - beta of the reported bounds on the violation "
                                               "probability; default 0.95")}}),
                 "after tuning, search the test sweep's box for the worst case of each budget "
                 "of aggregate max (docs/tuning.md, Certify)")},
      {"robust",
       described(closed_object_schema(
                     kRobustKeys,
                     {{"rounds",
                       described(number_schema(
                                     Range::closed(1, static_cast<double>(kMaxRobustRounds)), true),
                                 "the most rounds of tuning again with the worst "
                                 "cases found added to the training cases")}}),
                 "counterexample-guided tuning: tune, certify, add the worst case, tune again "
                 "warm-started, until no violation is found or the rounds are spent")},
      {"variant_of",
       name_schema(kNamePattern,
                   "the id of another section with the same training and test sweeps: this "
                   "one tunes them with other settings, and `ctrlbench run` applies its gains "
                   "only when --section names it")}};
  Json out = closed_object_schema(kSectionKeys, properties);
  if (!with_id) {
    out["required"] = {"training", "test", "controllers", "objective"};
    out["not"] = {{"required", {"variant_of"}}};  // a lone section has no other to vary
    return out;
  }
  // In an array: a section of its own, or a variant of an earlier one, which takes that
  // section's keys where it gives none and never gives its cases.
  out["required"] = {"id"};
  out["oneOf"] = {{{"required", {"training", "test", "controllers", "objective"}},
                   {"not", {{"required", {"variant_of"}}}}},
                  {{"required", {"variant_of"}},
                   {"not", {{"anyOf", {{{"required", {"training"}}}, {{"required", {"test"}}}}}}}}};
  return out;
}

}  // namespace

const ParameterBinding<OptimizerSettings>& optimizer() {
  using O = OptimizerSettings;
  static const auto kBinding =
      ParameterBinding<O>()
          .choice("global", &O::global, kGlobalAlgorithmNames, GlobalAlgorithm::kIsres,
                  "NLopt's global algorithm")
          .integer("global_evaluations", &O::global_evaluations, 200, kEvaluations,
                   "candidates the global stage may evaluate")
          .choice("local", &O::local, kLocalAlgorithmNames, LocalAlgorithm::kCobyla,
                  "NLopt's local algorithm, from the global stage's best")
          .integer("local_evaluations", &O::local_evaluations, 100, kEvaluations,
                   "candidates the local stage may evaluate")
          .integer("population", &O::population, 0, Range::at_least(0),
                   "ISRES population; 0: NLopt's 20 (n + 1)")
          .integer("seed", &O::seed, 1, Range::closed(0, 9007199254740992.0),
                   "seed of NLopt's random numbers, reset per controller")
          .number("wall_time", &O::wall_time, 0.0, Range::at_least(0.0), "s",
                  "stop a controller's tuning after this long; 0: never (a stop by time is "
                  "not reproducible)")
          .integer("replicates", &O::replicates, 1,
                   Range::closed(1, static_cast<double>(kMaxReplicates)),
                   "tune each controller this many times, from seeds seed, seed + 1, ...")
          .number("replicate_tolerance", &O::replicate_tolerance, kDefaultReplicateTolerance,
                  Range::greater_than(0.0), "",
                  "replicates whose held-out objectives differ by more than this fraction "
                  "are not converged");
  return kBinding;
}

const ParameterBinding<FrontSettings>& front() {
  static const auto kBinding =
      ParameterBinding<FrontSettings>()
          .boolean("warm_start", &FrontSettings::warm_start, true,
                   "start each point from its tighter neighbour's optimum")
          .optional_integer("global_evaluations", &FrontSettings::global_evaluations, kEvaluations,
                            "a warm point's global evaluations; default a quarter of the "
                            "optimizer's")
          .optional_integer("local_evaluations", &FrontSettings::local_evaluations, kEvaluations,
                            "a warm point's local evaluations; default the optimizer's");
  return kBinding;
}

const ParameterBinding<FreeParameter>& free_parameter() {
  static const auto kBinding =
      ParameterBinding<FreeParameter>()
          .text("name", &FreeParameter::name, nullptr,
                "a number parameter of the controller, or one joint of a joint vector: kp[1]")
          .required_number("low", &FreeParameter::low, Range::any(), "",
                           "the search range's lower end, within the parameter's range")
          .required_number("high", &FreeParameter::high, Range::any(), "",
                           "the search range's upper end, above low")
          .choice("scale", &FreeParameter::scale, kParameterScaleNames, ParameterScale::kLinear,
                  "linear, or log (low > 0): candidates spread evenly in log(value)");
  return kBinding;
}

const ParameterBinding<ObjectiveTerm>& objective_term() {
  static const auto kBinding =
      ParameterBinding<ObjectiveTerm>()
          .text("metric", &ObjectiveTerm::metric, nullptr,
                "a metric column, as `ctrlbench table --metrics` names it")
          .choice("aggregate", &ObjectiveTerm::aggregate, kCaseAggregateNames, CaseAggregate::kMean,
                  "over the training cases")
          .number("weight", &ObjectiveTerm::weight, 1.0, Range::greater_than(0.0), "",
                  "the term's weight in the sum");
  return kBinding;
}

Json tuning_json_schema() {
  return {{"oneOf",
           {section_schema(false),
            {{"type", "array"}, {"items", section_schema(true)}, {"minItems", 1}}}},
          {"description",
           "free parameters, objective, budget and optimizer of `ctrlbench tune`, over two "
           "sweeps of the suite (docs/tuning.md), or an array of such sections, each with an "
           "id"}};
}

}  // namespace ctrlbench::tuning_settings
