// Replicates (docs/tuning.md, Replicates): every job tuned K times from seeds seed, seed + 1,
// ...; the result is the best feasible replicate by training objective, every replicate's
// numbers are recorded, a spread of their held-out objectives above the tolerance marks the job
// not converged, and each section says whether its ranking held under every replicate. The
// replicates of a job are part of it, so they shard, merge and resume with it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

using Json = nlohmann::json;

namespace {

/// The paper arm's problem of the battery at one bound (75 N m), whose optimum
/// tests/data/tuning_battery_optima.json gives, with `optimizer` as the section's.
std::string paper_arm_at_75(const std::string& label, const Json& optimizer) {
  Json suite = Json::parse(test::file_text(test::data_path("tuning_battery.json")));
  Json kept = Json::array();
  for (auto& section : suite.at("tuning")) {
    if (section.at("id") != "paper-arm") continue;
    section["id"] = "paper-arm-75";
    section["budget"][0]["at_most"] = 75;
    if (!optimizer.is_null()) section["optimizer"] = optimizer;
    kept.push_back(section);
  }
  suite["tuning"] = kept;
  const auto file = test::scratch_directory(label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

double known_optimum_at_75() {
  const Json optima = Json::parse(test::file_text(test::data_path("tuning_battery_optima.json")));
  for (const auto& problem : optima.at("problems")) {
    if (problem.at("id") != "paper-arm") continue;
    for (const auto& point : problem.at("points")) {
      if (point.at("at_most") == 75) return point.at("objective").get<double>();
    }
  }
  FAIL("no optimum at 75 N m");
  return 0.0;
}

}  // namespace

TEST_CASE("replicates: three seeds of a well-posed tuning agree, and the best is kept",
          "[tuning][cli]") {
  const auto out = test::scratch_directory("replicates-converged");
  const auto result = test::ctrlbench_command(
      {"tune", paper_arm_at_75("replicates", Json()), "--replicates", "3", "--out", out.string()});
  REQUIRE(result.code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(out / "tuned.json"));
  const Json& section = tuned.at("sections").at(0);
  CHECK(section.at("optimizer").at("replicates") == 3);
  const Json& entry = section.at("controllers").at(0);
  const Json& replicates = entry.at("replicates");
  REQUIRE(replicates.size() == 3);
  const double optimum = known_optimum_at_75();
  std::size_t best = 0;
  double low = std::numeric_limits<double>::infinity(), high = 0.0;
  for (std::size_t r = 0; r < replicates.size(); ++r) {
    const Json& replicate = replicates[r];
    CHECK(replicate.at("seed") == 1 + r);
    REQUIRE(replicate.at("feasible").get<bool>());
    // Every seed finds the optimum: the battery's target holds replicate by replicate.
    CHECK(replicate.at("training_objective").get<double>() <= optimum * 1.005);
    if (replicate.at("training_objective").get<double>() <
        replicates[best].at("training_objective").get<double>()) {
      best = r;
    }
    low = std::min(low, replicate.at("test_objective").get<double>());
    high = std::max(high, replicate.at("test_objective").get<double>());
  }
  CHECK(entry.at("chosen_replicate") == best);
  CHECK(entry.at("free") == replicates[best].at("free"));
  CHECK(entry.at("test").at("tuned").at("objective") == replicates[best].at("test_objective"));
  CHECK(entry.at("replicate_spread").get<double>() == Approx((high - low) / low).epsilon(1e-12));
  CHECK(entry.at("converged").get<bool>());
  CHECK(section.at("replicate_ranking").at("same_ranking").get<bool>());
  CHECK(result.out.find("ranking by held-out objective the same under all 3 replicates") !=
        std::string::npos);
  CHECK(test::file_text(out / "comparison.md")
            .find("Replicates: each controller tuned 3 times "
                  "(seeds 1 to 3)") != std::string::npos);
}

TEST_CASE("replicates: a budget too small to converge is marked not converged everywhere",
          "[tuning][cli]") {
  // Six global evaluations, no local stage: each seed ends somewhere else.
  const auto out = test::scratch_directory("replicates-short");
  const auto result =
      test::ctrlbench_command({"tune",
                               paper_arm_at_75("short", {{"global_evaluations", 6},
                                                         {"local_evaluations", 0},
                                                         {"replicates", 3},
                                                         {"replicate_tolerance", 0.01}}),
                               "--out", out.string()});
  REQUIRE(result.code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(out / "tuned.json"));
  const Json& entry = tuned.at("sections").at(0).at("controllers").at(0);
  REQUIRE(entry.at("replicate_spread").is_number());
  CHECK(entry.at("replicate_spread").get<double>() > 0.01);
  CHECK_FALSE(entry.at("converged").get<bool>());
  CHECK(result.out.find("warning: computed-torque: not converged: its 3 replicates' held-out "
                        "objectives differ") != std::string::npos);
  CHECK(test::file_text(out / "comparison.md")
            .find("not converged: 3 replicates' test "
                  "objectives") != std::string::npos);
  CHECK(test::file_text(out / "index.html").find("Not converged: the replicates") !=
        std::string::npos);
}

TEST_CASE("replicates: the ranking per replicate, shards and merge, resume", "[tuning][cli]") {
  // tests/data/tuning_sections.json: PD and computed torque in two sections, four jobs.
  const std::string suite = test::data_path("tuning_sections.json").string();
  const auto whole = test::scratch_directory("replicates-whole");
  REQUIRE(
      test::ctrlbench_command({"tune", suite, "--replicates", "2", "--out", whole.string(), "-q"})
          .code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(whole / "tuned.json"));
  for (const auto& section : tuned.at("sections")) {
    // The ranking, recomputed from the replicates' held-out objectives.
    const Json& controllers = section.at("controllers");
    Json expected = Json::array();
    for (std::size_t r = 0; r < 2; ++r) {
      std::vector<std::pair<double, std::string>> order;
      for (const auto& c : controllers) {
        order.emplace_back(c.at("replicates").at(r).at("test_objective").get<double>(),
                           c.at("type").get<std::string>());
      }
      std::sort(order.begin(), order.end());
      Json ranking = Json::array();
      for (const auto& item : order) ranking.push_back(item.second);
      expected.push_back(ranking);
    }
    const Json& ranking = section.at("replicate_ranking");
    CHECK(ranking.at("rankings") == expected);
    CHECK(ranking.at("same_ranking") == (expected[0] == expected[1]));
  }
  // Two shards, merged: the unsharded bytes.
  const auto sharded = test::scratch_directory("replicates-shards");
  for (const char* shard : {"2/2", "1/2"}) {
    REQUIRE(test::ctrlbench_command({"tune", suite, "--replicates", "2", "--shard", shard, "--out",
                                     sharded.string(), "-q"})
                .code == cli::kSuccess);
  }
  REQUIRE(test::ctrlbench_command(
              {"tune", suite, "--replicates", "2", "--merge", "--out", sharded.string(), "-q"})
              .code == cli::kSuccess);
  CHECK(test::file_text(sharded / "tuned.json") == test::file_text(whole / "tuned.json"));
  CHECK(test::file_text(sharded / "history.jsonl") == test::file_text(whole / "history.jsonl"));
  // A history cut inside the first job's second replicate, mid-line, resumes to the same bytes.
  const std::string history = test::file_text(whole / "history.jsonl");
  const std::size_t second = history.find("\"replicate\":1");
  REQUIRE(second != std::string::npos);
  std::size_t cut = history.find('\n', second) + 1;
  cut = history.find('\n', cut) + 1;
  const auto resumed = test::scratch_directory("replicates-resumed");
  std::ofstream(resumed / "history.jsonl") << history.substr(0, cut) << "{\"ind";
  REQUIRE(test::ctrlbench_command(
              {"tune", suite, "--replicates", "2", "--resume", "--out", resumed.string(), "-q"})
              .code == cli::kSuccess);
  CHECK(test::file_text(resumed / "tuned.json") == test::file_text(whole / "tuned.json"));
  CHECK(test::file_text(resumed / "history.jsonl") == history);
}
