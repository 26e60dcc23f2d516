// A suite of several tuning sections (tests/data/tuning_sections.json: PD and computed torque
// under a per-joint peak-torque budget, and under an actuator limit): the jobs in shards joined
// by --merge give the bytes of one unsharded tuning; a shard resumes; each section's gains go
// to its own sweeps; a per-joint budget holds joint by joint on the runs' own per-joint peaks;
// bad sections and bad merges are refused.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/batch/shard_files.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"
#include "tuning/tuned_document.hpp"

using namespace ctrlbench;

namespace {

const std::string kSuite = test::data_path("tuning_sections.json").string();
const std::vector<std::string> kWrittenFiles = {"tuned.json", "history.jsonl", "comparison.md",
                                                "index.html"};

/// One unsharded tuning of the suite, made once for the tests below.
const std::filesystem::path& whole_tuning() {
  static const std::filesystem::path dir = [] {
    const auto out = test::scratch_directory("sections-whole") / "out";
    const auto result = test::ctrlbench_command({"tune", kSuite, "--out", out.string(), "-q"});
    REQUIRE(result.code == cli::kSuccess);
    return out;
  }();
  return dir;
}

nlohmann::json tuned_of(const std::filesystem::path& dir) {
  return nlohmann::json::parse(test::file_text(dir / "tuned.json"));
}

/// The suite with `edit` applied to its JSON, written to a scratch file.
std::filesystem::path edited_sections_suite(const std::string& label,
                                            const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json suite = nlohmann::json::parse(test::file_text(kSuite));
  edit(suite);
  const auto file = test::scratch_directory("sections-" + label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file;
}

}  // namespace

TEST_CASE("tune --shard K/N then --merge: the bytes of one unsharded tuning", "[tuning][cli]") {
  const auto& whole = whole_tuning();
  const nlohmann::json tuned = tuned_of(whole);
  REQUIRE(tuned.at("sections").size() == 2);
  CHECK(tuned.at("sections").at(0).at("id") == "budget");
  CHECK(tuned.at("sections").at(1).at("id") == "limit");
  // Four jobs over three shards: shard 1 has jobs 1 and 4, shards 2 and 3 one each.
  const auto sharded = test::scratch_directory("sections-sharded") / "out";
  for (const char* shard : {"2/3", "1/3", "3/3"}) {
    INFO(shard);
    const auto result = test::ctrlbench_command(
        {"tune", kSuite, "--out", sharded.string(), "--shard", shard, "-q", "-j", "1"});
    REQUIRE(result.code == cli::kSuccess);
  }
  const auto shard_one = nlohmann::json::parse(test::file_text(sharded / "tuned-1-of-3.json"));
  CHECK(shard_one.at("sections").at(0).at("controllers").size() == 1);
  CHECK(shard_one.at("sections").at(1).at("controllers").size() == 1);
  CHECK_FALSE(std::filesystem::exists(sharded / "tuned.json"));
  const auto merged =
      test::ctrlbench_command({"tune", kSuite, "--out", sharded.string(), "--merge", "-q"});
  REQUIRE(merged.code == cli::kSuccess);
  for (const auto& file : kWrittenFiles) {
    INFO(file);
    CHECK(test::file_text(sharded / file) == test::file_text(whole / file));
  }
  // A second merge would replace the result: refused without --force.
  const auto again =
      test::ctrlbench_command({"tune", kSuite, "--out", sharded.string(), "--merge", "-q"});
  CHECK(again.code == cli::kInvalidInput);
  CHECK_THAT(again.err, Catch::Contains("--force"));
}

TEST_CASE("tune --merge refuses a missing shard, and --merge with --resume", "[tuning][cli]") {
  const auto dir = test::scratch_directory("sections-missing-shard") / "out";
  REQUIRE(test::ctrlbench_command(
              {"tune", kSuite, "--out", dir.string(), "--shard", "1/2", "-q", "-j", "1"})
              .code == cli::kSuccess);
  const auto missing =
      test::ctrlbench_command({"tune", kSuite, "--out", dir.string(), "--merge", "-q"});
  CHECK(missing.code == cli::kInvalidInput);
  CHECK_THAT(missing.err, Catch::Contains("shards 2/2 have not finished"));
  CHECK_FALSE(std::filesystem::exists(dir / "tuned.json"));
  const auto together =
      test::ctrlbench_command({"tune", kSuite, "--out", dir.string(), "--merge", "--resume", "-q"});
  CHECK(together.code == cli::kInvalidInput);
  CHECK_THAT(together.err, Catch::Contains("--merge: not together with --resume"));
}

TEST_CASE("tune --merge refuses a shard edited after it was written, or of another tuning",
          "[tuning][cli][errors]") {
  const auto dir = test::scratch_directory("sections-edited-shard") / "out";
  for (const char* shard : {"1/2", "2/2"}) {
    REQUIRE(test::ctrlbench_command(
                {"tune", kSuite, "--out", dir.string(), "--shard", shard, "-q", "-j", "1"})
                .code == cli::kSuccess);
  }
  const auto shard_file = dir / "tuned-1-of-2.json";
  const std::string written = test::file_text(shard_file);
  const auto merge_refused = [&](const nlohmann::json& shard, const std::string& expected) {
    std::ofstream(shard_file) << shard.dump(1) << '\n';
    const auto merged =
        test::ctrlbench_command({"tune", kSuite, "--out", dir.string(), "--merge", "-q"});
    CHECK(merged.code == cli::kInvalidInput);
    CHECK_THAT(merged.err, Catch::Contains("tuned-1-of-2.json") && Catch::Contains(expected));
    CHECK_FALSE(std::filesystem::exists(dir / "tuned.json"));
  };
  // A forged objective and feasibility, with everything else as written.
  nlohmann::json forged = nlohmann::json::parse(written);
  nlohmann::json& entry = forged.at("sections").at(0).at("controllers").at(0);
  entry["training"]["objective"] = 1e-9;
  entry["feasible"] = true;
  merge_refused(forged, "sha256: the shard does not match its checksum");
  // Without its checksum.
  nlohmann::json bare = nlohmann::json::parse(written);
  bare.erase("sha256");
  merge_refused(bare, "sha256: the shard does not match its checksum");
  // An edit that breaks the shape is refused by the shape check, even under a recomputed
  // checksum.
  nlohmann::json reshaped = nlohmann::json::parse(written);
  reshaped.at("sections").at(0).at("controllers").at(0)["convergence"] = "none";
  reshaped["sha256"] = shard_document_checksum(reshaped);
  merge_refused(reshaped, "convergence: expected array of number or null, got string");
  // The shard as written merges.
  std::ofstream(shard_file) << written;
  CHECK(test::ctrlbench_command({"tune", kSuite, "--out", dir.string(), "--merge", "-q"}).code ==
        cli::kSuccess);
}

TEST_CASE("tune --shard --resume: an interrupted shard gives the uninterrupted shard's files",
          "[tuning][cli]") {
  const auto whole = test::scratch_directory("sections-shard-whole") / "out";
  REQUIRE(test::ctrlbench_command(
              {"tune", kSuite, "--out", whole.string(), "--shard", "1/2", "-q", "-j", "1"})
              .code == cli::kSuccess);
  const std::string history = test::file_text(whole / "history-1-of-2.jsonl");
  // Killed after 25 lines (the header and 24 evaluations: into the shard's second job), in the
  // middle of a line.
  std::size_t cut = 0;
  for (int line = 0; line < 25; ++line) cut = history.find('\n', cut) + 1;
  const auto resumed = test::scratch_directory("sections-shard-cut") / "out";
  std::filesystem::create_directories(resumed);
  std::ofstream(resumed / "history-1-of-2.jsonl") << history.substr(0, cut) << "{\"ind";
  const auto result = test::ctrlbench_command(
      {"tune", kSuite, "--out", resumed.string(), "--shard", "1/2", "--resume", "-q"});
  REQUIRE(result.code == cli::kSuccess);
  CHECK(test::file_text(resumed / "tuned-1-of-2.json") ==
        test::file_text(whole / "tuned-1-of-2.json"));
  CHECK(test::file_text(resumed / "history-1-of-2.jsonl") == history);
  // Shard 2's history is not shard 1's.
  const auto other = test::scratch_directory("sections-shard-other") / "out";
  std::filesystem::create_directories(other);
  std::ofstream(other / "history-2-of-2.jsonl") << history.substr(0, cut);
  const auto refused = test::ctrlbench_command(
      {"tune", kSuite, "--out", other.string(), "--shard", "2/2", "--resume", "-q"});
  CHECK(refused.code == cli::kInvalidInput);
  CHECK_THAT(refused.err, Catch::Contains("not the history of this tuning"));
}

TEST_CASE(
    "tuned sections: each section's gains go to its own sweeps, and a per-joint budget holds "
    "joint by joint",
    "[tuning][cli]") {
  const auto& whole = whole_tuning();
  const nlohmann::json tuned = tuned_of(whole);
  const auto out = test::scratch_directory("sections-params") / "out";
  REQUIRE(test::ctrlbench_command({"run", kSuite, "--params", (whole / "tuned.json").string(),
                                   "--out", out.string(), "-q"})
              .code == cli::kSuccess);
  const auto report = nlohmann::json::parse(test::file_text(out / "report.json"));
  const std::vector<double> limits = {40.0, 15.0};
  std::map<std::string, std::vector<double>> worst_ratio;  // per controller, per training case
  for (const auto& run : report.at("runs")) {
    const std::string sweep = run.at("sweep").at("id").get<std::string>();
    const std::string type = run.at("controller").at("type").get<std::string>();
    const std::size_t s = sweep.find("limited") == std::string::npos ? 0 : 1;
    const auto& entries = tuned.at("sections").at(s).at("controllers");
    const auto entry = std::find_if(entries.begin(), entries.end(),
                                    [&](const auto& e) { return e.at("type") == type; });
    REQUIRE(entry != entries.end());
    INFO(run.at("id"));
    // The gains of its own section, on every joint.
    for (const char* gain : {"kp", "kd"}) {
      CHECK(run.at("controller").at("params").at(gain).at(1).get<double>() ==
            entry->at("free").at(gain).get<double>());
    }
    if (sweep != "train") continue;
    // The budget from the run's per-joint peaks: max_i peak_i / limit_i.
    const auto& peaks = run.at("metrics").at("peak_torque").at("per_joint");
    double ratio = 0.0;
    for (std::size_t i = 0; i < limits.size(); ++i) {
      const double peak = peaks.at(i).get<double>();
      if (entry->at("feasible").get<bool>()) CHECK(peak <= limits[i]);
      ratio = std::max(ratio, peak / limits[i]);
    }
    worst_ratio[type].push_back(ratio);
  }
  // tune's training budget value is the largest of those ratios over the training cases.
  for (const auto& entry : tuned.at("sections").at(0).at("controllers")) {
    const auto& ratios = worst_ratio.at(entry.at("type").get<std::string>());
    REQUIRE(ratios.size() == 2);
    const auto& budget = entry.at("training").at("budget").at(0);
    CHECK(budget.at("at_most_per_joint") == nlohmann::json(limits));
    CHECK(budget.at("value").get<double>() ==
          Approx(*std::max_element(ratios.begin(), ratios.end())).epsilon(1e-12));
  }
  // The table has a table per section; CSV, which holds one, needs --section.
  const auto md = test::ctrlbench_command({"table", (whole / "tuned.json").string()});
  REQUIRE(md.code == cli::kSuccess);
  CHECK(md.out == test::file_text(whole / "comparison.md"));
  CHECK_THAT(md.out, Catch::Contains("#### Section `budget`") &&
                         Catch::Contains("#### Section `limit`") &&
                         Catch::Contains("peak_torque/limit held on test cases"));
  const auto csv =
      test::ctrlbench_command({"table", (whole / "tuned.json").string(), "--format", "csv"});
  CHECK(csv.code == cli::kInvalidInput);
  CHECK_THAT(csv.err, Catch::Contains("allowed: --section with one of budget, limit"));
  const auto one = test::ctrlbench_command(
      {"table", (whole / "tuned.json").string(), "--format", "csv", "--section", "limit"});
  REQUIRE(one.code == cli::kSuccess);
  CHECK_THAT(one.out, !Catch::Contains("peak_torque/limit"));
}

TEST_CASE("tune: bad sections and per-joint budgets are refused before anything runs",
          "[tuning][cli]") {
  struct Case {
    const char* label;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"no-id", [](nlohmann::json& s) { s["tuning"][1].erase("id"); },
       "tuning[1]: a section of an array has no \"id\""},
      {"same-id", [](nlohmann::json& s) { s["tuning"][1]["id"] = "budget"; },
       "tuning[1].id: the id 'budget' names an earlier section (or front point) too"},
      {"bad-id", [](nlohmann::json& s) { s["tuning"][0]["id"] = "../up"; }, "tuning[0].id"},
      {"joint-count",
       [](nlohmann::json& s) { s["tuning"][0]["budget"][0]["at_most_per_joint"] = {40}; },
       "tuning[0].budget[0].at_most_per_joint: 1 limits for an arm of 2 joints"},
      {"test-sweep-other-arm",
       [](nlohmann::json& s) {
         s["tuning"][0]["budget"][0]["at_most_per_joint"] = {40, 40};
         // The two-link arm for every sweep but the test sweep of the first section.
         const nlohmann::json two_link = s["defaults"]["plant"];
         s["defaults"].erase("plant");
         for (const int k : {0, 2, 3}) s["sweeps"][k]["run"]["plant"] = two_link;
         const std::string model = test::source_path("plants/models/planar_three_link.urdf");
         s["sweeps"][1]["run"] =
             nlohmann::json::parse(R"({"plant": {"type": "urdf-arm", "true": {"file": ")" + model +
                                   R"("}, "nominal": {"file": ")" + model +
                                   R"("}}, "initial_state": {"q": [1, 1, 1], "dq": [0, 0, 0]}})");
       },
       "tuning[0].budget[0].at_most_per_joint: 2 limits for an arm of 3 joints (run "
       "'test.computed-torque.s0' of sweep 'test')"},
      {"joint-zero",
       [](nlohmann::json& s) {
         s["tuning"][0]["budget"][0]["at_most_per_joint"] = {40, 0};
       },
       "tuning[0].budget[0].at_most_per_joint[1]"},
      {"both-limits", [](nlohmann::json& s) { s["tuning"][0]["budget"][0]["at_most"] = 40; },
       "a budget gives at_most or at_most_per_joint, not both"},
      {"no-joints", [](nlohmann::json& s) { s["tuning"][0]["budget"][0]["metric"] = "itae"; },
       "'itae' has no value per joint to bound joint by joint; allowed with at_most_per_joint: "},
      {"empty", [](nlohmann::json& s) { s["tuning"] = nlohmann::json::array(); },
       "tuning: expected a tuning section or a non-empty array of them"},
  };
  for (const auto& c : cases) {
    INFO(c.label);
    const auto file = edited_sections_suite(c.label, c.edit);
    const auto out = file.parent_path() / "out";
    const auto result = test::ctrlbench_command({"tune", file.string(), "--out", out.string()});
    CHECK(result.code == cli::kInvalidInput);
    CHECK_THAT(result.err, Catch::Contains(c.message) && Catch::Contains("suite.json:"));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  const auto out = test::scratch_directory("sections-unknown") / "out";
  const auto unknown =
      test::ctrlbench_command({"tune", kSuite, "--sections", "budget,nope", "--out", out.string()});
  CHECK(unknown.code == cli::kInvalidInput);
  CHECK_THAT(unknown.err, Catch::Contains("'nope' is not a tuning section or front of this "
                                          "suite; allowed: budget, limit"));
  CHECK_FALSE(std::filesystem::exists(out));
}
