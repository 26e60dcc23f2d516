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
