// `ctrlbench falsify` through the command: a bound computed torque cannot meet is broken, the
// files are written, the counterexample replays with `run --only` to the value falsified.json
// gives, the same suite gives the same bytes, an earlier result is kept without --force, and a
// bad section leaves no folder behind.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

std::string command_suite(const std::filesystem::path& dir, double at_most) {
  const Json suite = {
      {"name", "falsify-command"},
      {"sweeps",
       {{{"id", "cases"},
         {"run",
          {{"controller", {{"type", "computed-torque"}, {"params", {{"kp", 100}, {"kd", 20}}}}},
           {"reference",
            {{"type", "sinusoid"},
             {"params", {{"offset", {0.5, 0.5}}, {"amplitude", 0.0}, {"frequency", 0.0}}}}},
           {"disturbance", {{"type", "none"}}},
           {"initial_state", {{"q", {0.5, 0.5}}, {"dq", {0, 0}}}},
           {"horizon", 1.5},
           {"log_period", 0.001},
           {"integrator", {{"dt", 0.001}}}}},
         {"grid", {{{"path", "controller.type"}, {"values", {"computed-torque"}}}}}}}},
      {"falsify",
       {{"sweep", "cases"},
        {"requirements",
         {{{"metric", "settling_time@0.01"}, {"at_most", at_most}},
          {{"metric", "peak_torque"}, {"at_most", 1000}}}},
        {"axes", {{{"path", "initial_state.q"}, {"low", -1}, {"high", 1}, {"apply", "add"}}}},
        {"search", {{"global_evaluations", 60}, {"local_evaluations", 20}}}}}};
  const auto file = dir / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

}  // namespace

TEST_CASE("falsify command: a broken bound gives a counterexample that replays",
          "[falsification][cli]") {
  const auto dir = test::scratch_directory("falsify-command");
  const std::string suite = command_suite(dir, 0.5);
  const auto out = dir / "out";
  const auto first = test::ctrlbench_command({"falsify", suite, "--out", out.string()});
  INFO(first.err);
  REQUIRE(first.code == cli::kSuccess);
  CHECK_THAT(first.out, Catch::Contains("falsify/cases.computed-torque: settling_time@0.01 <= 0.5: "
                                        "VIOLATED (search 1/1)") &&
                            Catch::Contains("falsify/cases.computed-torque: peak_torque <= 1000: "
                                            "no violation in 80 runs"));
  const Json falsified = Json::parse(test::file_text(out / "falsified.json"));
  CHECK(falsified.at("schema") == "ctrlbench.falsified");
  const Json& jobs = falsified.at("sections")[0].at("jobs");
  REQUIRE(jobs.size() == 2);
  const Json& broken = jobs[0];
  CHECK(broken.at("violated") == true);
  const Json& worst = broken.at("worst");
  CHECK(worst.at("counterexample") == "falsify.cases.computed-torque.r1");
  CHECK(worst.at("margin").get<double>() < 0.0);
  CHECK(jobs[1].at("violated") == false);
  CHECK(jobs[1].at("worst").at("counterexample").is_null());
  // The counterexample replays alone: its settling time is the one falsified.json gives.
  const auto replay = dir / "replay";
  const auto replayed =
      test::ctrlbench_command({"run", (out / "counterexamples.json").string(), "--only",
                               "falsify.cases.computed-torque.r1", "--out", replay.string(), "-q"});
  REQUIRE(replayed.code == cli::kSuccess);
  const Json report = Json::parse(test::file_text(replay / "report.json"));
  REQUIRE(report.at("runs").size() == 1);
  const double settling =
      report.at("runs")[0].at("metrics").at("settling_time")[0].at("max").get<double>();
  CHECK(settling > 0.5);
  CHECK(settling == Approx(worst.at("value").get<double>()).margin(1e-12));
  // The same suite gives the same bytes; an earlier result is kept unless --force.
  const auto again = test::ctrlbench_command({"falsify", suite, "--out", out.string(), "-q"});
  CHECK(again.code == cli::kInvalidInput);
  CHECK_THAT(again.err, Catch::Contains("holds the outputs of an earlier falsification"));
  const auto second = dir / "second";
  REQUIRE(test::ctrlbench_command({"falsify", suite, "--out", second.string(), "-q"}).code ==
          cli::kSuccess);
  CHECK(test::file_text(second / "falsified.json") == test::file_text(out / "falsified.json"));
  CHECK(test::file_text(second / "counterexamples.json") ==
        test::file_text(out / "counterexamples.json"));
  CHECK(test::ctrlbench_command({"falsify", suite, "--out", out.string(), "-q", "--force"}).code ==
        cli::kSuccess);
}

TEST_CASE("falsify command: bad input exits 2 and writes nothing", "[falsification][cli]") {
  const auto dir = test::scratch_directory("falsify-command-bad");
  const Json suite = {
      {"name", "bad"},
      {"runs",
       {{{"id", "r"}, {"controller", {{"type", "pd"}}}, {"initial_state", {{"q", {1, 1}}}}}}}};
  std::ofstream(dir / "no_section.json") << suite.dump();
  const auto out = dir / "out";
  const auto refused = test::ctrlbench_command(
      {"falsify", (dir / "no_section.json").string(), "--out", out.string()});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err, Catch::Contains("falsify: the suite has no \"falsify\" section"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("falsify command: --params searches the tuned gains", "[falsification][cli][tuning]") {
  const auto dir = test::scratch_directory("falsify-tuned");
  // The known-optimum tuning, its optimizer cut short (the runs, and so the tuned file's suite,
  // stay the same), with a falsify section over its test sweep's box.
  Json suite = Json::parse(test::file_text(test::data_path("tuning_known_optimum.json")));
  suite["tuning"]["optimizer"] = {{"global_evaluations", 4}, {"local_evaluations", 4}, {"seed", 3}};
  suite["falsify"] = {
      {"sweep", "test"},
      {"requirements", {{"metric", "itae"}, {"at_most", 100}}},
      {"search",
       {{"global_evaluations", 3}, {"local_evaluations", 0}, {"random_baseline", false}}}};
  const auto file = dir / "suite.json";
  std::ofstream(file) << suite.dump(1);
  REQUIRE(test::ctrlbench_command({"tune", file.string(), "--out", (dir / "tuning").string(), "-q"})
              .code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(dir / "tuning" / "tuned.json"));
  const double kd = tuned.at("sections")[0].at("controllers")[0].at("free").at("kd").get<double>();
  REQUIRE(kd != 2.0);
  const auto searched = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"falsify", file.string(), "--out",
                                     (dir / ("out" + std::to_string(extra.size()))).string(), "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto result = test::ctrlbench_command(args);
    INFO(result.err);
    REQUIRE(result.code == cli::kSuccess);
    return Json::parse(
        test::file_text(dir / ("out" + std::to_string(extra.size())) / "falsified.json"));
  };
  // The suite's gains (kd = 2), then the tuned ones, recorded with the file that set them.
  const Json plain = searched({});
  // kd is resolved to a value per joint.
  CHECK(plain.at("sections")[0].at("jobs")[0].at("params").at("kd") == Json({2.0, 2.0}));
  CHECK(plain.at("tuned").is_null());
  const Json with_tuned = searched({"--params", (dir / "tuning" / "tuned.json").string()});
  CHECK(with_tuned.at("sections")[0].at("jobs")[0].at("params").at("kd") == Json({kd, kd}));
  CHECK(with_tuned.at("tuned").at("file") == "tuned.json");
}
