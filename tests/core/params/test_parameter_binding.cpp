// ParameterBinding: what assign() puts in the members is what the schema resolved, to_json()
// gives back exactly that resolved object, and optional entries, capped lists and enum names
// behave as declared.
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/params/parameter_binding.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

enum class Shape { kRound, kSquare };
constexpr NameTable<Shape, 2> kShapeNames{{{Shape::kRound, "round"}, {Shape::kSquare, "square"}}};

struct Settings {
  double gain = 2.5;
  long long count = 3;
  bool enabled = true;
  Shape shape = Shape::kSquare;
  Vector per_joint;
  std::vector<double> bands;
  std::vector<double> limit;
  std::optional<double> start;
};

const ParameterBinding<Settings>& binding() {
  static const auto kBinding =
      ParameterBinding<Settings>()
          .number("gain", &Settings::gain, Range::greater_than(0.0), "1/s", "a gain")
          .integer("count", &Settings::count, Range::at_least(1), "a count")
          .boolean("enabled", &Settings::enabled, false, "a switch")
          .choice("shape", &Settings::shape, kShapeNames, "a shape")
          .joint_vector("per_joint", &Settings::per_joint, 0.5, Range::any(), "rad", "per joint")
          .number_list("bands", &Settings::bands, {0.1, 0.01}, Range::greater_than(0.0), 0, "",
                       "bands")
          .at_most(3)
          .optional_joint_vector("limit", &Settings::limit, Range::greater_than(0.0), "N m",
                                 "a limit")
          .optional_number("start", &Settings::start, Range::at_least(0.0), "s", "a start");
  return kBinding;
}

}  // namespace

TEST_CASE("a binding's defaults come from where they are declared", "[binding]") {
  const Json resolved = binding().schema().resolve(nullptr, "x", 2);
  // Defaults without a value in the declaration are the members' initializers.
  CHECK(resolved.at("gain") == 2.5);
  CHECK(resolved.at("count") == 3);
  CHECK(resolved.at("shape") == "square");
  // Declared ones win over the initializer (enabled is true in Settings, false here).
  CHECK(resolved.at("enabled") == false);
  CHECK(resolved.at("per_joint") == Json::array({0.5, 0.5}));
  CHECK(resolved.at("bands") == Json::array({0.1, 0.01}));
  CHECK(resolved.at("limit").is_null());
  CHECK(resolved.at("start").is_null());

  const Settings s = binding().values(resolved);
  CHECK(s.gain == 2.5);
  CHECK(s.count == 3);
  CHECK_FALSE(s.enabled);
  CHECK(s.shape == Shape::kSquare);
  REQUIRE(s.per_joint.size() == 2);
  CHECK(s.per_joint[1] == 0.5);
  CHECK(s.limit.empty());
  CHECK_FALSE(s.start.has_value());
}

TEST_CASE("assign then to_json gives back the resolved object", "[binding]") {
  const Json given = {{"gain", 7.0},       {"count", 9},          {"enabled", true},
                      {"shape", "round"},  {"per_joint", {1, 2}}, {"bands", {0.2}},
                      {"limit", {10, 20}}, {"start", 4.0}};
  const Json resolved = binding().schema().resolve(given, "x", 2);
  const Settings s = binding().values(resolved);
  CHECK(s.shape == Shape::kRound);
  CHECK(s.limit == std::vector<double>{10.0, 20.0});
  CHECK(s.start == 4.0);
  CHECK(binding().to_json(s) == resolved);
}

TEST_CASE("a binding refuses what its declaration does not allow", "[binding]") {
  const auto message = [](const Json& given) {
    try {
      binding().schema().resolve(given, "x", 2);
    } catch (const InputError& error) {
      return error.json_path() + ": " + error.detail();
    }
    return std::string("accepted");
  };
  CHECK_THAT(message({{"bands", {1, 2, 3, 4}}}),
             Catch::Contains("x.bands: 4 values; allowed: at most 3"));
  CHECK_THAT(message({{"shape", "oval"}}), Catch::Contains("x.shape"));
  CHECK_THAT(message({{"limit", -1}}), Catch::Contains("x.limit"));
  CHECK_THAT(message({{"start", -1}}), Catch::Contains("x.start"));
  // null is "none" for an optional entry, and an error for any other.
  CHECK(message({{"limit", nullptr}, {"start", nullptr}}) == "accepted");
  CHECK(message({{"gain", nullptr}}) != "accepted");
}
