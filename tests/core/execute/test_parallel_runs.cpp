// Runs on several threads give the results of one thread, in the order of the specs, and the
// per-time cache of the closed loop returns what a fresh evaluation would.
#include <catch2/catch.hpp>

#include <set>

#include "app/app.hpp"
#include "core/execute/parallel_runs.hpp"
#include "core/sim/time_cache.hpp"
#include "core/suite/suite.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

TEST_CASE("time cache: fills on a new time only and keeps the last two", "[sim]") {
  TimeCache<double> cache(0.0);
  int fills = 0;
  const auto square = [&](double t, double& out) {
    ++fills;
    out = t * t;
  };
  CHECK(cache.get(1.0, square) == 1.0);
  CHECK(cache.get(1.5, square) == 2.25);
  CHECK(cache.get(1.5, square) == 2.25);  // RK4's second and third stages
  CHECK(cache.get(1.0, square) == 1.0);
  CHECK(fills == 2);
  CHECK(cache.get(2.0, square) == 4.0);  // replaces the slot filled first: 1.0
  CHECK(fills == 3);
  CHECK(cache.get(1.5, square) == 2.25);  // still held
  CHECK(fills == 3);
  CHECK(cache.get(1.0, square) == 1.0);  // a miss again
  CHECK(fills == 4);
}

TEST_CASE("execute_runs: two jobs give the results of one, in spec order", "[sim][parallel]") {
  const Suite suite = load_suite(test::source_path("benchmarks/suites/paper.json"));
  std::vector<const RunSpec*> specs;
  for (const auto& run : suite.runs) specs.push_back(&run);
  std::set<std::size_t> finished;
  const auto sequential = execute_runs(specs, 1);
  const auto parallel =
      execute_runs(specs, 2, [&](std::size_t i, const RunResult&) { finished.insert(i); });
  REQUIRE(parallel.size() == specs.size());
  CHECK(finished.size() == specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    INFO(specs[i]->id);
    CHECK(parallel[i].id == specs[i]->id);
    CHECK(parallel[i].metrics == sequential[i].metrics);
    CHECK(parallel[i].log->q() == sequential[i].log->q());
  }
}

TEST_CASE("ctrlbench run --jobs 2 writes the report of --jobs 1, byte for byte",
          "[cli][parallel][long]") {
  const auto run = [](const std::string& label, const std::string& jobs) {
    auto dir = test::scratch_directory(label) / "out";
    std::ostringstream out, err;
    const int code =
        cli::run_cli({"run", test::source_path("benchmarks/suites/paper.json").string(), "--out",
                      dir.string(), "--jobs", jobs, "--quiet"},
                     out, err);
    INFO(err.str());
    REQUIRE(code == cli::kSuccess);
    return dir;
  };
  const auto one = run("jobs-1", "1");
  const auto two = run("jobs-2", "2");
  CHECK(test::file_text(one / "report.json") == test::file_text(two / "report.json"));
  CHECK(test::file_text(one / "runs/kappa-0.9.csv") == test::file_text(two / "runs/kappa-0.9.csv"));
}
