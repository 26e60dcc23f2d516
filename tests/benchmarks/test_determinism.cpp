// The same input gives the same report: the paper suite run twice, compared byte for byte with
// its CSVs (the report holds no time stamp), and readers that refuse a report they cannot trust.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using test::ctrlbench_command;

TEST_CASE("determinism: the paper suite twice gives the same bytes", "[determinism][cli][long]") {
  const std::string suite = test::source_path("benchmarks/suites/paper.json").string();
  std::vector<std::filesystem::path> outputs;
  for (const char* label : {"first", "second"}) {
    const auto dir = test::scratch_directory(std::string("determinism-") + label) / "out";
    REQUIRE(ctrlbench_command({"run", suite, "--out", dir.string(), "-q"}).code == cli::kSuccess);
    outputs.push_back(dir);
  }
  const std::string report = test::file_text(outputs[0] / "report.json");
  REQUIRE(report.size() > 1000);
  CHECK(report == test::file_text(outputs[1] / "report.json"));
  std::size_t csvs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(outputs[0] / "runs")) {
    INFO(entry.path().filename());
    CHECK(test::file_text(entry.path()) ==
          test::file_text(outputs[1] / "runs" / entry.path().filename()));
    ++csvs;
  }
  CHECK(csvs == 6);
}

TEST_CASE("readers refuse a truncated report and one of another schema version", "[errors][cli]") {
  const auto dir = test::scratch_directory("readers");
  const std::string good = test::file_text(test::data_path("small_report.json"));
  std::ofstream(dir / "truncated.json") << good.substr(0, good.size() / 2);
  std::string newer = good;
  const auto at = newer.find("\"schema_version\": 1");
  REQUIRE(at != std::string::npos);
  newer.replace(at, 19, "\"schema_version\": 7");
  std::ofstream(dir / "newer.json") << newer;
  for (const std::string command : {"table", "plot", "report"}) {
    INFO(command);
    const auto truncated = ctrlbench_command({command, (dir / "truncated.json").string()});
    CHECK(truncated.code == cli::kInvalidInput);
    CHECK_THAT(truncated.err,
               Catch::Contains("truncated.json") && Catch::Contains("truncated or malformed"));
    const auto newer_version = ctrlbench_command({command, (dir / "newer.json").string()});
    CHECK(newer_version.code == cli::kInvalidInput);
    CHECK_THAT(newer_version.err,
               Catch::Contains("schema version 7") && Catch::Contains("reads version 1"));
  }
  const auto diff = ctrlbench_command(
      {"diff", (dir / "newer.json").string(), test::data_path("small_report.json").string()});
  CHECK(diff.code == cli::kInvalidInput);
  CHECK_THAT(diff.err, Catch::Contains("newer.json"));
  // Merge reads results files: a report is not one.
  const auto merge = ctrlbench_command(
      {"merge", test::data_path("small_report.json").string(), "--out", (dir / "merged").string()});
  CHECK(merge.code == cli::kInvalidInput);
  CHECK_THAT(merge.err, Catch::Contains("not a ctrlbench results file"));
}
