// docs/suite.schema.json is the schema ctrlbench builds from its own key lists and parameter
// schemas: the published file stays in step with the parser. (tests/docs/schema_check.py validates
// the shipped suites and the bad-input corpus against it with python3-jsonschema.)
#include <catch2/catch.hpp>

#include "core/params/json_schema.hpp"
#include "core/suite/suite_schema.hpp"
#include "falsification/falsify_settings.hpp"
#include "support/test_paths.hpp"
#include "tuning/tuning_settings.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

TEST_CASE("suite schema: docs/suite.schema.json is what ctrlbench schema prints", "[schema]") {
  const Json published = Json::parse(test::file_text(test::source_path("docs/suite.schema.json")));
  INFO("regenerate it with: ./build/ctrlbench schema > docs/suite.schema.json");
  CHECK(published == suite_json_schema(tuning_settings::tuning_json_schema(),
                                       falsify_settings::falsify_json_schema()));
}

TEST_CASE("suite schema: ranges become JSON Schema bounds", "[schema]") {
  CHECK(number_schema(Range::open(0.0, 1.0)) ==
        Json{{"type", "number"}, {"exclusiveMinimum", 0.0}, {"exclusiveMaximum", 1.0}});
  CHECK(number_schema(Range::at_least(2.0), true) == Json{{"type", "integer"}, {"minimum", 2.0}});
  CHECK(number_schema(Range::any()) == Json{{"type", "number"}});
  const Json schema = suite_json_schema();
  const Json& aptbc_cases = schema.at("$defs").at("controller").at("allOf");
  Json gamma;
  for (const auto& c : aptbc_cases) {
    if (c.at("if").at("properties").at("type").at("const") == "aptbc") {
      gamma = c.at("then").at("properties").at("params").at("properties").at("gamma");
    }
  }
  REQUIRE(gamma.is_object());
  CHECK(gamma.at("exclusiveMinimum") == 0.0);
  CHECK(gamma.at("exclusiveMaximum") == 1.0);
  CHECK(schema.at("$defs").at("run").at("additionalProperties") == false);
}
