// A tuned file from a stranger: every free-parameter name in it is checked before it is used
// ("kd[abc]", "kd[", "kd[]", an index of 23 digits), through --params and through a suite's
// "tuned" path, under --dry-run too: exit 2, FILE:LINE: JSON.PATH: problem; allowed: ..., and
// nothing run or written (tuning/free_parameter_name.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

TEST_CASE("tuned file: a malformed free-parameter name is refused with its file, line and path",
          "[tuning][cli][bad-input]") {
  const std::string suite = test::data_path("tuning_sections.json").string();
  const auto dir = test::scratch_directory("tuned-names");
  REQUIRE(test::ctrlbench_command({"tune", suite, "--out", (dir / "tuned").string(), "-q"}).code ==
          cli::kSuccess);
  const nlohmann::json tuned = nlohmann::json::parse(test::file_text(dir / "tuned" / "tuned.json"));
  int variant = 0;
  for (const std::string name : {"kd[abc]", "kd[", "kd[]", "kd[99999999999999999999999]", "]kd"}) {
    INFO(name);
    nlohmann::json edited = tuned;
    nlohmann::json& free = edited.at("sections").at(0).at("controllers").at(0).at("free");
    const double value = free.at("kd").get<double>();
    free.erase("kd");
    free[name] = value;
    const auto file = dir / ("edited-" + std::to_string(variant) + ".json");
    std::ofstream(file) << edited.dump(1) << '\n';
    // The line of the name in the file, counted here from its text.
    const std::string text = test::file_text(file);
    const std::size_t at = text.find("\"" + name + "\"");
    REQUIRE(at != std::string::npos);
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    const std::string expected = file.string() + ":" + std::to_string(line) +
                                 ": sections[0].controllers[0].free." + name + ": '" + name +
                                 "' is not a parameter name; allowed: NAME, or NAME[JOINT]";
    for (const bool dry_run : {true, false}) {
      const auto out = dir / ("out-" + std::to_string(variant) + (dry_run ? "-dry" : ""));
      std::vector<std::string> args = {"run",         suite,   "--params",
                                       file.string(), "--out", out.string()};
      if (dry_run) args.push_back("--dry-run");
      const auto result = test::ctrlbench_command(args);
      CHECK(result.code == cli::kInvalidInput);
      CHECK_THAT(result.err, Catch::Contains(expected));
      CHECK_FALSE(std::filesystem::exists(out));
    }
    // The same file named by a suite's "tuned".
    nlohmann::json with_tuned = nlohmann::json::parse(test::file_text(suite));
    with_tuned["tuned"] = file.string();
    const auto suite_file = dir / ("suite-" + std::to_string(variant) + ".json");
    std::ofstream(suite_file) << with_tuned.dump(1) << '\n';
    const auto result = test::ctrlbench_command(
        {"run", suite_file.string(), "--out", (dir / "suite-out").string(), "--dry-run"});
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(expected));
    ++variant;
  }
}

TEST_CASE("tune --merge: a file named like a shard with a 23-digit count is not a shard",
          "[tuning][cli][bad-input]") {
  const std::string suite = test::data_path("tuning_sections.json").string();
  const auto dir = test::scratch_directory("merge-overflow") / "out";
  REQUIRE(test::ctrlbench_command({"tune", suite, "--shard", "1/2", "--out", dir.string(), "-q"})
              .code == cli::kSuccess);
  std::ofstream(dir / "tuned-1-of-99999999999999999999999.json") << "{}\n";
  const auto merged = test::ctrlbench_command({"tune", suite, "--merge", "--out", dir.string()});
  CHECK(merged.code == cli::kInvalidInput);
  CHECK_THAT(merged.err, Catch::Contains("shards 2/2 have not finished"));
  CHECK_FALSE(std::filesystem::exists(dir / "tuned.json"));
}
