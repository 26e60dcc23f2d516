// Reading a suite builds each distinct plant once: runs with the same plant share its models,
// a run's own copies simulate exactly what freshly built models do, and past the cap a run
// builds its own models when it executes.
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/run_reader.hpp"
#include "core/suite/suite.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

Json run_with_mass(const std::string& id, double m2) {
  return {{"id", id},
          {"plant", {{"true", {{"m2", m2}}}}},
          {"controller", {{"type", "pd"}}},
          {"initial_state", {{"q", {0.5, -0.5}}}},
          {"horizon", 1.0},
          {"integrator", {{"dt", 1e-3}}}};
}

}  // namespace

TEST_CASE("runs with the same plant share its built models", "[suite][models]") {
  const Json suite_json = {
      {"runs", {run_with_mass("a", 0.4), run_with_mass("b", 0.4), run_with_mass("c", 0.9)}}};
  const Suite suite = parse_suite(suite_json, "shared.json");
  REQUIRE(suite.runs.size() == 3);
  REQUIRE(suite.runs[0].plant.built);
  CHECK(suite.runs[0].plant.built == suite.runs[1].plant.built);
  CHECK(suite.runs[2].plant.built != suite.runs[0].plant.built);
}

TEST_CASE("a run on copied models equals the run on freshly built ones", "[suite][models]") {
  const Suite suite = parse_suite({{"runs", {run_with_mass("a", 0.7)}}}, "copy.json");
  RunSpec shared = suite.runs[0];
  REQUIRE(shared.plant.built);
  RunSpec fresh = shared;
  fresh.plant.built.reset();  // execute_run builds the models from the parameters
  const RunResult a = execute_run(shared);
  const RunResult b = execute_run(fresh);
  REQUIRE(a.status == RunStatus::kOk);
  CHECK(a.metrics == b.metrics);
  REQUIRE(a.log);
  REQUIRE(b.log);
  CHECK(Matrix(a.log->q()) == Matrix(b.log->q()));
  CHECK(Matrix(a.log->torque()) == Matrix(b.log->torque()));
}

TEST_CASE("past the cap a run keeps no models and builds its own", "[suite][models]") {
  Json runs = Json::array();
  const std::size_t count = RunReader::kMaxKeptPlants + 2;
  for (std::size_t i = 0; i < count; ++i) {
    std::string id = "r";  // appended, not "r" + ...: GCC 12 warns falsely on that (-Wrestrict)
    id += std::to_string(i);
    runs.push_back(run_with_mass(id, 0.4 + 0.001 * static_cast<double>(i)));
  }
  const Suite suite = parse_suite({{"runs", runs}}, "many.json");
  REQUIRE(suite.runs.size() == count);
  CHECK(suite.runs[RunReader::kMaxKeptPlants - 1].plant.built);
  CHECK_FALSE(suite.runs[RunReader::kMaxKeptPlants].plant.built);
  const RunResult last = execute_run(suite.runs.back());
  CHECK(last.status == RunStatus::kOk);
}
