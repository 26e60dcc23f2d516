// The bounds on what a suite may ask for, against values worked out by hand: names (length,
// characters), JSON nesting, counts whose product would overflow, the work and memory of a run,
// and the escaping of what a message prints. tests/bad_inputs/expected_limits.json drives the
// same bounds through the command line.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_reader.hpp"
#include "core/params/identifier.hpp"
#include "core/params/value_reader.hpp"
#include "core/suite/run_limits.hpp"
#include "core/suite/suite.hpp"
#include "core/support/printable_text.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

std::string nested_arrays(int levels) {
  return std::string(static_cast<std::size_t>(levels), '[') +
         std::string(static_cast<std::size_t>(levels), ']');
}

Json pd_run(Json overrides = Json::object()) {
  Json run = {{"id", "a"},
              {"controller", {{"type", "pd"}}},
              {"initial_state", {{"q", {1.0, 1.0}}}},
              {"horizon", 1.0},
              {"log_period", 0.01},
              {"integrator", {{"dt", 0.001}}}};
  run.merge_patch(overrides);
  return run;
}

}  // namespace

TEST_CASE("printable text: controls escaped, UTF-8 kept, excerpts cut on a character",
          "[io][errors]") {
  using namespace std::string_literals;
  CHECK(printable("plain ascii 123") == "plain ascii 123");
  CHECK(printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
  CHECK(printable("a\0b"s) == "a\\x00b");
  CHECK(printable("\x1b[31m") == "\\x1b[31m");
  CHECK(printable("\x7f") == "\\x7f");
  CHECK(printable("\xc3\xa9t\xc3\xa9") == "\xc3\xa9t\xc3\xa9");  // "été", valid UTF-8
  CHECK(printable("\xc2\x9b"
                  "2J") == "\\u009b2J");                  // CSI, a C1 control
  CHECK(printable("\xff\xc3") == "\\xff\\xc3");           // not UTF-8
  CHECK(printable("\xe0\x80\x80") == "\\xe0\\x80\\x80");  // an overlong form
  CHECK(printable_excerpt("abcdef", 3) == "abc... (3 more bytes)");
  CHECK(printable_excerpt("abc", 3) == "abc");
  // Never cut inside the two bytes of 'é'.
  CHECK(printable_excerpt("a\xc3\xa9z", 2) == "a... (3 more bytes)");
}

TEST_CASE("names: a loop over the characters, a length limit, no parent or hidden folder",
          "[io][errors]") {
  CHECK(name_problem("ic-1.0").empty());
  CHECK(name_problem(std::string(kMaxNameLength, 'x')).empty());
  CHECK(name_problem(std::string(kMaxNameLength + 1, 'x')) ==
        "it is 129 bytes long, more than the limit of 128");
  CHECK(name_problem("") == "it is empty");
  CHECK(name_problem("..") == "it starts with '.'");
  CHECK(name_problem(".hidden") == "it starts with '.'");
  CHECK(name_problem("-rf") == "it starts with '-'");
  CHECK(name_problem("../../x") == "byte 3 is '/'");
  CHECK(name_problem("/etc") == "byte 1 is '/'");
  CHECK(name_problem("a b") == "byte 2 is ' '");
  CHECK(name_problem(std::string("a\0b", 3)) == "byte 2 is '\\x00'");
  // A label is a part of an id: "-0.5" and ".5" label values, never whole names.
  CHECK(name_problem("-0.5", NameKind::kLabel).empty());
  CHECK_FALSE(name_problem("a/b", NameKind::kLabel).empty());
  // Ten million characters: refused in time linear in the length, in constant stack (a
  // backtracking regex overflowed the stack at 100 000).
  CHECK_FALSE(name_problem(std::string(10'000'000, 'x')).empty());
  CHECK(name_safe("a b/c.d") == "a_b_c.d");
}

TEST_CASE("JSON nesting: 64 levels are read, the 65th is refused at its line", "[io][errors]") {
  CHECK_NOTHROW(parse_json_text(nested_arrays(kMaxJsonDepth), "deep.json"));
  const std::string too_deep = "{\n\"a\":\n" + nested_arrays(kMaxJsonDepth + 1) + "\n}";
  // The document is one level, so the arrays reach level 65 at line 3.
  try {
    parse_json_text(too_deep, "deep.json");
    FAIL("65 levels were accepted");
  } catch (const InputError& error) {
    CHECK(error.line() == 3);
    CHECK_THAT(error.what(), Catch::Contains("deep.json:3: malformed JSON: arrays and objects "
                                             "nested deeper than 64 levels"));
  }
  // A million levels: refused while parsing, before any recursive walk of a document.
  CHECK_THROWS_AS(parse_json_text(nested_arrays(1'000'000), "deeper.json"), InputError);
}

TEST_CASE("malformed JSON names its line: a syntax error and a number beyond a double",
          "[io][errors]") {
  try {
    parse_json_text("{\n \"a\": 1,\n \"b\": tru\n}", "syntax.json");
    FAIL("accepted");
  } catch (const InputError& error) {
    CHECK(error.line() == 3);
  }
  try {
    parse_json_text("{\n \"a\": 1,\n \"b\": \"1e400\",\n \"c\": [1,\n 2e400]\n}", "big.json");
    FAIL("accepted");
  } catch (const InputError& error) {
    CHECK(error.line() == 5);  // the string "1e400" on line 3 is not a number
    CHECK_THAT(error.what(), Catch::Contains("number overflow"));
  }
}

TEST_CASE("line map: linear in a document 200 000 levels deep", "[io][errors]") {
  // Each level on its own line: the innermost value is on line levels + 1. A path per value
  // took memory quadratic in the depth: 2.6 GB at 30 000 levels.
  constexpr int kLevels = 200'000;
  std::string text;
  std::string deepest;
  for (int k = 0; k < kLevels; ++k) {
    text += "{\"k\":\n";
    deepest += k == 0 ? "k" : ".k";
  }
  text += "1";
  text += std::string(kLevels, '}');
  const JsonLineMap map(text);
  CHECK(map.line_of(deepest) == kLevels);  // a member's line is its key's
  CHECK(map.line_of(deepest + ".missing") == kLevels);
  CHECK(map.line_of("k.k") == 2);
}

TEST_CASE("whole numbers beyond 2^63 are refused, not wrapped", "[io][errors]") {
  const Range any = Range::any();
  CHECK(read_integer(Json(9223372036854775807LL), "n", any, "n") == 9223372036854775807LL);
  CHECK_THROWS_WITH(read_integer(Json(9223372036854775808ULL), "n", any, "n"),
                    Catch::Contains("is too large"));
  CHECK_THROWS_WITH(read_integer(Json(1e20), "n", any, "n"), Catch::Contains("is too large"));
  CHECK_THROWS_WITH(read_integer(Json(-1e19), "n", any, "n"), Catch::Contains("is too large"));
}

TEST_CASE("sweep counts: products that overflow saturate and the true size is kept",
          "[sweep][errors]") {
  SweepDefinition sweep;
  sweep.grid.resize(16);
  for (auto& axis : sweep.grid) axis.values.assign(16, Json(1.0));
  CHECK(sweep.point_count() == std::numeric_limits<std::size_t>::max());
  CHECK(sweep.run_count() == std::numeric_limits<std::size_t>::max());
  CHECK(sweep.run_count_estimate() == Approx(18446744073709551616.0));  // 16^16
  sweep.grid.resize(2);
  sweep.sample_count = 200;
  CHECK(sweep.run_count() == 16 * 16 * 200);
  CHECK(sweep.run_count_estimate() == 51200.0);
}

TEST_CASE("run cost: steps and log size from the settings, in closed form", "[sim][errors]") {
  SimulationSettings s;
  s.horizon = 10.0;
  s.dt = 1e-4;
  s.log_period = 0.01;
  // 2 joints, 3 controller states, 4 signals: 1 + 7 x 2 + 3 + 4 = 22 columns of 1001 samples.
  RunCostEstimate cost = estimate_run_cost(s, 2, 3, 4, 0.0);
  CHECK(cost.steps == Approx(1e5));
  CHECK(cost.log_samples == 1001.0);
  CHECK(cost.log_bytes == Approx(1001.0 * 22.0 * 32.0));
  s.mode = SimulationMode::kSampledData;
  s.control_period = 1e-3;
  CHECK(estimate_run_cost(s, 2, 3, 4, 0.0).steps == Approx(1e5 + 1e4));
  s.integrator = IntegratorType::kEngine;
  CHECK(estimate_run_cost(s, 2, 3, 4, 2e-4).steps == Approx(5e4 + 1e4));
  s.integrator = IntegratorType::kDopri5;
  CHECK(estimate_run_cost(s, 2, 3, 4, 0.0).steps == Approx(1001.0 + 1e4));
}

TEST_CASE("run limits: the suite raises them, the command line overrides the suite",
          "[io][errors]") {
  // 2e4 s logged at 1 ms: 2e7 samples x 15 columns (PD has no state or signal) x 32 bytes,
  // about 9155 MiB, over the default 1024.
  const Json long_run = pd_run({{"horizon", 20000.0}, {"log_period", 0.001}});
  CHECK_THROWS_WITH(parse_suite({{"runs", {long_run}}}, "long.json"),
                    Catch::Contains("(9155 MiB), more than the limit of 1024 MiB"));
  const Json raised = {{"limits", {{"max_log_megabytes_per_run", 10000}}}, {"runs", {long_run}}};
  const Suite suite = parse_suite(raised, "long.json");
  CHECK(suite.runs.at(0).cost.log_bytes / (1024.0 * 1024.0) == Approx(2e7 * 15 * 32 / 1048576.0));
  SuiteOptions lower;
  lower.max_log_megabytes = 100;
  CHECK_THROWS_WITH(parse_suite(raised, "long.json", lower),
                    Catch::Contains("more than the limit of 100 MiB"));
  lower.max_log_megabytes = 0;
  lower.max_steps = 1000;  // the run takes 2e4 / 1e-3 = 2e7 steps
  CHECK_THROWS_WITH(parse_suite(raised, "long.json", lower),
                    Catch::Contains("about 2e+07 integrator steps"));
}

TEST_CASE("suite names: refused when hostile, made safe when taken from the file name",
          "[io][errors]") {
  for (const char* name : {"../../x", "/tmp/x", "..", ".", "", "a/b", ".hidden", "-rf"}) {
    INFO(name);
    CHECK_THROWS_WITH(parse_suite({{"name", name}, {"runs", {pd_run()}}}, "s.json"),
                      Catch::Contains("is not a valid suite name"));
  }
  CHECK(parse_suite({{"runs", {pd_run()}}}, "dir/my suite.json").name == "my_suite");
  CHECK(parse_suite({{"runs", {pd_run()}}}, "dir/..json").name == "suite");
  CHECK(parse_suite({{"runs", {pd_run()}}}, "dir/.hidden.json").name == "suite");
}

TEST_CASE("line map: keys written with \\u escapes find their lines", "[io][errors]") {
  const JsonLineMap map("{\n\"\\u00e9t\\u00e9\": 1,\n\"\\ud83d\\ude00\": 2,\n\"\\u001b\": 3}");
  CHECK(map.line_of("\xc3\xa9t\xc3\xa9") == 2);  // "été"
  CHECK(map.line_of("\xf0\x9f\x98\x80") == 3);   // U+1F600, a surrogate pair
  CHECK(map.line_of("\x1b") == 4);
}

TEST_CASE("a Dormand-Prince run stops at the step budget of the suite's limits", "[sim][errors]") {
  // dopri5 at tolerances of 1e-10 over 2 s takes far more than 50 steps (the paper's 100 Hz
  // disturbance alone needs a few per period); with a budget of 50 the run stops as diverged,
  // with the reason, before its horizon.
  // Logged every 0.5 s: the 5 log instants are the estimate checked before the run.
  const Json run = pd_run(
      {{"horizon", 2.0},
       {"log_period", 0.5},
       {"disturbance", {{"type", "paper"}}},
       {"integrator", {{"type", "dopri5"}, {"dt", 1e-3}, {"abs_tol", 1e-10}, {"rel_tol", 1e-10}}}});
  const Json budgeted = {{"limits", {{"max_steps_per_run", 50}}}, {"runs", {run}}};
  const RunResult stopped = execute_run(parse_suite(budgeted, "budget.json").runs.front());
  CHECK(stopped.status == RunStatus::kDiverged);
  CHECK_THAT(stopped.outcome.reason, Catch::Contains("step budget exhausted: 50 adaptive steps"));
  CHECK(stopped.outcome.end_time < 2.0);
  const RunResult free = execute_run(parse_suite({{"runs", {run}}}, "free.json").runs.front());
  CHECK(free.status == RunStatus::kOk);
  CHECK(free.outcome.integrator_steps > 50);
}
