// What `run --params` (or a suite's "tuned") applies: only a tuning of this suite's runs unless
// --params-from-other-suite says otherwise, only values within the section's search range, and
// of a budget front only the point --section names.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// The tuned.json of `suite`, tuned once per test run into a scratch folder of its own.
std::filesystem::path tuned_file(const std::string& suite, const std::string& label) {
  const auto out = test::scratch_directory("tuned-choice-" + label) / "tuned";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", out.string(), "-q"}).code ==
          cli::kSuccess);
  return out / "tuned.json";
}

Json report_of(const std::filesystem::path& folder) {
  return Json::parse(test::file_text(folder / "report.json"));
}

}  // namespace

TEST_CASE("run --params: a tuning of other runs is refused unless the command line accepts it",
          "[tuning][cli][errors]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto tuned = tuned_file(suite, "other-suite");
  const auto dir = tuned.parent_path().parent_path();
  // The same suite with a longer horizon: other runs.
  Json edited = Json::parse(test::file_text(suite));
  edited["defaults"]["horizon"] = 6;
  const auto other = dir / "other.json";
  std::ofstream(other) << edited.dump(1) << '\n';
  const auto refused = test::ctrlbench_command(
      {"run", other.string(), "--params", tuned.string(), "--out", (dir / "refused").string()});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err,
             Catch::Contains("tuned.json:") &&
                 Catch::Contains(": suite.run_hash: a tuning of other runs (suite "
                                 "'tuning-known-optimum'") &&
                 Catch::Contains("allowed: the tuned.json of this suite's runs (tune again after a "
                                 "change), or --params-from-other-suite"));
  CHECK_FALSE(std::filesystem::exists(dir / "refused"));
  // Said explicitly, it applies, and the report names the file.
  const auto accepted = dir / "accepted";
  REQUIRE(test::ctrlbench_command({"run", other.string(), "--params", tuned.string(),
                                   "--params-from-other-suite", "--out", accepted.string(), "-q"})
              .code == cli::kSuccess);
  const Json tuned_json = Json::parse(test::file_text(tuned));
  const double kd = tuned_json.at("sections")[0].at("controllers")[0].at("free").at("kd");
  // The report is kept in a local: a range-for over a member of a temporary reads freed memory.
  const Json accepted_report = report_of(accepted);
  for (const auto& run : accepted_report.at("runs")) {
    CHECK(run.at("controller").at("params").at("kd").at(0).get<double>() == kd);
  }
  // A choice without a tuned file is an error, not ignored.
  const auto alone = test::ctrlbench_command(
      {"run", suite, "--section", "tuning", "--out", (dir / "alone").string()});
  CHECK(alone.code == cli::kInvalidInput);
  CHECK_THAT(alone.err, Catch::Contains("there is none; allowed: with --params FILE"));
}

TEST_CASE("run --params: a tuned value outside its section's search range is refused",
          "[tuning][cli][errors]") {
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto tuned = tuned_file(suite, "outside");
  Json edited = Json::parse(test::file_text(tuned));
  // The section searched kd in [1, 40].
  edited["sections"][0]["controllers"][0]["free"]["kd"] = 400;
  const auto file = tuned.parent_path() / "edited.json";
  std::ofstream(file) << edited.dump(1) << '\n';
  const auto out = tuned.parent_path() / "run";
  const auto result =
      test::ctrlbench_command({"run", suite, "--params", file.string(), "--out", out.string()});
  CHECK(result.code == cli::kInvalidInput);
  CHECK_THAT(result.err, Catch::Contains("edited.json:") &&
                             Catch::Contains("sections[0].controllers[0].free.kd: 400 is outside "
                                             "the range the section searched; allowed: 1 to 40"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("run --params: a budget front applies the point --section names, and no other",
          "[tuning][cli][errors]") {
  const std::string suite = test::data_path("tuning_known_front.json").string();
  const auto tuned = tuned_file(suite, "front");
  const auto dir = tuned.parent_path().parent_path();
  const auto refused = test::ctrlbench_command(
      {"run", suite, "--params", tuned.string(), "--out", (dir / "refused").string()});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err, Catch::Contains("the sections peak-4, peak-8, peak-16 tune the same runs "
                                          "(the points of the budget front 'peak')") &&
                              Catch::Contains("allowed: --section ID"));
  CHECK_FALSE(std::filesystem::exists(dir / "refused"));
  const Json document = Json::parse(test::file_text(tuned));
  for (const auto& section : document.at("sections")) {
    const std::string id = section.at("id");
    INFO(id);
    const auto out = dir / ("point-" + id);
    REQUIRE(test::ctrlbench_command({"run", suite, "--params", tuned.string(), "--section", id,
                                     "--out", out.string(), "-q"})
                .code == cli::kSuccess);
    const Json report = report_of(out);
    // Every run of a tuned controller has that point's gains, and provenance names the point.
    std::size_t checked = 0;
    for (const auto& controller : section.at("controllers")) {
      for (const auto& run : report.at("runs")) {
        if (run.at("controller").at("type") != controller.at("type")) continue;
        for (const auto& [name, value] : controller.at("free").items()) {
          CHECK(run.at("controller").at("params").at(name).at(0) == value);
        }
        ++checked;
      }
    }
    CHECK(checked > 0);
    REQUIRE(report.at("provenance").at("tuned").at("sections").size() == 1);
    CHECK(report.at("provenance").at("tuned").at("sections")[0].at("id") == id);
  }
}

TEST_CASE("run --params: a variant's gains apply only when --section names it",
          "[tuning][cli][errors]") {
  // The known-optimum suite as a section "plain" and a variant of it that searches kd below the
  // optimum (kd = 2 zeta sqrt(kp), about 7 for kp = 25): its tuned kd ends at the top of its
  // range, plain's near 7, so a run's kd says which section applied.
  Json suite = Json::parse(test::file_text(test::data_path("tuning_known_optimum.json")));
  Json plain = suite.at("tuning");
  plain["id"] = "plain";
  const Json variant = {
      {"id", "low-kd"},
      {"variant_of", "plain"},
      {"controllers", {{"computed-torque", {{{"name", "kd"}, {"low", 1}, {"high", 3}}}}}}};
  suite["tuning"] = Json::array({plain, variant});
  const auto dir = test::scratch_directory("tuned-choice-variant");
  const auto suite_file = dir / "variant.json";
  std::ofstream(suite_file) << suite.dump(1) << '\n';
  const auto tuned = dir / "tuned";
  REQUIRE(
      test::ctrlbench_command({"tune", suite_file.string(), "--out", tuned.string(), "-q"}).code ==
      cli::kSuccess);
  const Json document = Json::parse(test::file_text(tuned / "tuned.json"));
  REQUIRE(document.at("sections").size() == 2);
  const Json& tuned_plain = document.at("sections")[0];
  const Json& tuned_variant = document.at("sections")[1];
  CHECK_FALSE(tuned_plain.contains("variant_of"));
  CHECK(tuned_variant.at("variant_of") == "plain");
  // What the variant does not give it takes from plain: the cases, objective, budget, optimizer.
  for (const char* key : {"training", "test", "objective", "budget", "optimizer"}) {
    CHECK(tuned_variant.at(key) == tuned_plain.at(key));
  }
  const double plain_kd = tuned_plain.at("controllers")[0].at("free").at("kd");
  const double variant_kd = tuned_variant.at("controllers")[0].at("free").at("kd");
  CHECK(plain_kd > 5.0);
  CHECK(variant_kd <= 3.0);
  CHECK_THAT(test::file_text(tuned / "comparison.md"),
             Catch::Contains("A variant of section plain: its cases, tuned with other settings; "
                             "ctrlbench run applies these gains only with --section low-kd."));
  const auto kd_of_runs = [&](const std::vector<std::string>& extra) {
    const auto out = dir / ("run" + std::to_string(extra.size()));
    std::vector<std::string> args = {
        "run",   suite_file.string(), "--params", (tuned / "tuned.json").string(),
        "--out", out.string(),        "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    REQUIRE(test::ctrlbench_command(args).code == cli::kSuccess);
    std::vector<double> kd;
    const Json report = report_of(out);
    for (const auto& run : report.at("runs")) {
      kd.push_back(run.at("controller").at("params").at("kd").at(0).get<double>());
    }
    return kd;
  };
  for (const double kd : kd_of_runs({})) CHECK(kd == plain_kd);
  for (const double kd : kd_of_runs({"--section", "low-kd"})) CHECK(kd == variant_kd);
  // A tuning of the variant alone holds no section for it to give way to: its gains apply.
  const auto alone = dir / "alone";
  REQUIRE(test::ctrlbench_command(
              {"tune", suite_file.string(), "--sections", "low-kd", "--out", alone.string(), "-q"})
              .code == cli::kSuccess);
  const auto run_alone = dir / "run-alone";
  REQUIRE(
      test::ctrlbench_command({"run", suite_file.string(), "--params",
                               (alone / "tuned.json").string(), "--out", run_alone.string(), "-q"})
          .code == cli::kSuccess);
  const Json alone_report = report_of(run_alone);
  for (const auto& run : alone_report.at("runs")) {
    CHECK(run.at("controller").at("params").at("kd").at(0).get<double>() == variant_kd);
  }

  // Bad variants are refused before anything runs, at the variant's path.
  const auto refused = [&](const Json& tuning, const std::string& message) {
    Json bad = suite;
    bad["tuning"] = tuning;
    const auto file = dir / "bad.json";
    std::ofstream(file) << bad.dump(1) << '\n';
    const auto out = dir / "refused";
    const auto result = test::ctrlbench_command({"tune", file.string(), "--out", out.string()});
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(message));
    CHECK_FALSE(std::filesystem::exists(out));
  };
  Json unknown = variant;
  unknown["variant_of"] = "nothing";
  refused(Json::array({plain, unknown}),
          "tuning[1].variant_of: no earlier section 'nothing' to be a variant of; allowed: an "
          "earlier section of the array, not a variant nor a budget front: plain");
  refused(Json::array({variant, plain}), "tuning[0].variant_of: no earlier section 'plain'");
  Json of_variant = variant;
  of_variant["id"] = "again";
  of_variant["variant_of"] = "low-kd";
  refused(Json::array({plain, variant, of_variant}),
          "tuning[2].variant_of: no earlier section 'low-kd' to be a variant of");
  Json with_cases = variant;
  with_cases["test"] = "train";
  refused(Json::array({plain, with_cases}),
          "tuning[1].test: a variant tunes the cases of the section it varies ('plain')");
  Json front = variant;
  front["budget"] = {{{"metric", "peak_torque"}, {"aggregate", "max"}, {"at_most", {500, 1000}}}};
  refused(Json::array({plain, front}), "tuning[1].variant_of: a budget front cannot be a variant");
  Json lone = plain;
  lone.erase("id");
  lone["variant_of"] = "plain";
  refused(lone, "tuning.variant_of: a lone section has no other to be a variant of");
}
