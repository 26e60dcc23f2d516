// Running shipped suites in-process, with the results kept for the tests of one binary.
#pragma once

#include <string>
#include <vector>

#include "core/execute/run_executor.hpp"
#include "core/suite/suite.hpp"

namespace ctrlbench::test {

struct SuiteRuns {
  Suite suite;
  std::vector<RunResult> results;

  const RunResult& result(const std::string& id) const;
  const nlohmann::json& metrics(const std::string& id) const { return result(id).metrics; }
};

/// Runs every run of benchmarks/suites/<name>.json once per test binary and caches the results.
const SuiteRuns& shipped_suite(const std::string& name);

/// The settling-time entry of `metrics` for `band`.
const nlohmann::json& settling_entry(const nlohmann::json& metrics, double band);

}  // namespace ctrlbench::test
