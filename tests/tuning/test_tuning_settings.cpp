// The declared keys of a suite's "tuning" (tuning/tuning_settings.hpp): their defaults are the
// documented ones (docs/tuning.md), their errors name the key and what it allows, and the JSON
// Schema of the section lists exactly the keys the reader reads.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "core/error.hpp"
#include "tuning/tuning_settings.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

std::string resolve_error(const ParameterSchema& schema, const Json& given) {
  try {
    schema.resolve(given, "tuning.optimizer", 0);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

std::set<std::string> keys_of(const Json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

}  // namespace

TEST_CASE("an empty optimizer object gets the documented defaults") {
  const auto& declared = tuning_settings::optimizer();
  const OptimizerSettings o = declared.values(declared.schema().resolve(Json(), "optimizer", 0));
  CHECK(o.global == GlobalAlgorithm::kIsres);
  CHECK(o.local == LocalAlgorithm::kCobyla);
  CHECK(o.global_evaluations == 200);
  CHECK(o.local_evaluations == 100);
  CHECK(o.population == 0);
  CHECK(o.seed == 1);
  CHECK(o.wall_time == 0.0);
  CHECK(o.replicates == 1);
  CHECK(o.replicate_tolerance == 0.01);

  const auto& front = tuning_settings::front();
  const auto settings = front.values(front.schema().resolve(Json(), "front", 0));
  CHECK(settings.warm_start);
  CHECK_FALSE(settings.global_evaluations.has_value());
  CHECK_FALSE(settings.local_evaluations.has_value());
}

TEST_CASE("a declared key's error names it and what it allows") {
  const ParameterSchema& schema = tuning_settings::optimizer().schema();
  CHECK_THAT(
      resolve_error(schema, {{"global_evaluations", 100001}}),
      Catch::StartsWith("tuning.optimizer.global_evaluations:") && Catch::Contains("100000"));
  CHECK_THAT(resolve_error(schema, {{"local", "nelder-mead"}}),
             Catch::StartsWith("tuning.optimizer.local:") && Catch::Contains("cobyla"));
  CHECK_THAT(resolve_error(schema, {{"globl", "isres"}}),
             Catch::StartsWith("tuning.optimizer") && Catch::Contains("global_evaluations"));
  CHECK_THAT(resolve_error(schema, {{"replicates", 0}}),
             Catch::StartsWith("tuning.optimizer.replicates:"));
  // A free parameter's bounds have no default: the entry must give them.
  CHECK_THAT(resolve_error(tuning_settings::free_parameter().schema(), {{"name", "kp"}}),
             Catch::Contains("missing required key 'low'"));
}

TEST_CASE("the section's JSON Schema lists the reader's keys, each declared object whole") {
  const Json schema = tuning_settings::tuning_json_schema();
  const Json& section = schema.at("oneOf")[0];
  const std::set<std::string> reader(tuning_settings::kSectionKeys.begin(),
                                     tuning_settings::kSectionKeys.end());
  CHECK(keys_of(section.at("properties")) == reader);
  CHECK(section.at("additionalProperties") == false);
  const auto names = tuning_settings::optimizer().schema().names();
  CHECK(keys_of(section.at("properties").at("optimizer").at("properties")) ==
        std::set<std::string>(names.begin(), names.end()));
  // In an array every section needs its id.
  const Json& in_array = schema.at("oneOf")[1].at("items");
  CHECK(std::find(in_array.at("required").begin(), in_array.at("required").end(), "id") !=
        in_array.at("required").end());
}
