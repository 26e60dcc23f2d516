// The shipped trade-off curves (benchmarks/suites/pareto.json: every built-in controller on the
// paper's arm at six peak-torque bounds, and a settling-time against torque-energy front) and
// their committed result in benchmarks/tuned/pareto/. The committed files are checked to be of
// the suite's bytes and of one another; APTBC's whole peak-torque front is tuned again and must
// give its committed entries; and a reduced variant of the suite (fewer cases, evaluations and
// bounds) is tuned in full, its fronts checked for what the method guarantees.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "core/files/file_digest.hpp"
#include "support/cli_command.hpp"
#include "support/json_near.hpp"
#include "support/portable_kernels.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

using Json = nlohmann::json;

namespace {

const std::filesystem::path kParetoSuite = test::source_path("benchmarks/suites/pareto.json");
const std::filesystem::path kParetoTuned = test::source_path("benchmarks/tuned/pareto");

Json committed_pareto() { return Json::parse(test::file_text(kParetoTuned / "tuned.json")); }

}  // namespace

TEST_CASE("pareto: the committed fronts are of this suite, with their tables and figures",
          "[tuning][front][shipped]") {
  const Json tuned = committed_pareto();
  CHECK(tuned.at("suite").at("sha256") == sha256_hex(test::file_text(kParetoSuite)));
  // Six peak-torque bounds and four energy bounds, every built-in controller at each.
  REQUIRE(tuned.at("sections").size() == 10);
  for (const auto& section : tuned.at("sections")) {
    INFO(section.at("id").get<std::string>());
    CHECK(section.at("controllers").size() == 10);
  }
  // comparison.md is `ctrlbench table` of tuned.json, and the figures are `ctrlbench plot`'s.
  const auto table = test::ctrlbench_command({"table", (kParetoTuned / "tuned.json").string()});
  REQUIRE(table.code == cli::kSuccess);
  CHECK(table.out == test::file_text(kParetoTuned / "comparison.md"));
  const auto figures = test::scratch_directory("pareto-plot") / "figures";
  REQUIRE(test::ctrlbench_command(
              {"plot", (kParetoTuned / "tuned.json").string(), "--out", figures.string()})
              .code == cli::kSuccess);
  for (const char* front : {"front-peak-torque.svg", "front-settling-energy.svg"}) {
    INFO(front);
    CHECK(test::file_text(figures / front) == test::file_text(kParetoTuned / front));
  }
}

TEST_CASE("pareto: tuning APTBC's peak-torque front again gives its committed entries",
          "[tuning][front][shipped][long]") {
  // Made with the portable kernels (docs/reproducibility.md), and made again with them.
  const test::PortableKernels portable;
  const auto out = test::scratch_directory("pareto-retune") / "out";
  REQUIRE(test::ctrlbench_command({"tune", kParetoSuite.string(), "--sections", "peak-torque",
                                   "--controllers", "aptbc", "--out", out.string(), "-q"})
              .code == cli::kSuccess);
  const Json again = Json::parse(test::file_text(out / "tuned.json"));
  const Json committed = committed_pareto();
  REQUIRE(again.at("sections").size() == 6);
  for (std::size_t k = 0; k < 6; ++k) {
    const Json& section = committed.at("sections")[k];
    const auto entry =
        std::find_if(section.at("controllers").begin(), section.at("controllers").end(),
                     [](const Json& c) { return c.at("type") == "aptbc"; });
    REQUIRE(entry != section.at("controllers").end());
    // Up to the last bits of libm's roundings on another machine (support/json_near.hpp).
    const auto differences =
        test::json_differences(again.at("sections")[k].at("controllers")[0], *entry, 1e-8);
    for (const auto& difference : differences) UNSCOPED_INFO(difference);
    CHECK(differences.empty());
  }
}

TEST_CASE("pareto reduced: each point meets its bound, and the front only falls",
          "[tuning][front][shipped][long]") {
  Json suite = Json::parse(test::file_text(kParetoSuite));
  suite["sweeps"][0]["random"]["count"] = 3;
  suite["sweeps"][1]["random"]["count"] = 4;
  suite["sweeps"][0]["grid"][0]["values"] = {"pd", "fixed-time"};
  suite["sweeps"][1]["grid"][0]["values"] = {"pd", "fixed-time"};
  for (auto& section : suite["tuning"]) {
    Json kept = Json::object();
    for (const char* type : {"pd", "fixed-time"}) kept[type] = section["controllers"][type];
    section["controllers"] = kept;
    section["optimizer"]["global_evaluations"] = 12;
    section["optimizer"]["local_evaluations"] = 12;
    section["front"]["global_evaluations"] = 4;
    section["front"]["local_evaluations"] = 8;
  }
  suite["tuning"][0]["budget"][0]["at_most"] = {35, 75, 150};
  suite["tuning"][1]["budget"][0]["at_most"] = {500, 2000};
  const auto scratch = test::scratch_directory("pareto-reduced");
  std::ofstream(scratch / "suite.json") << suite.dump(1);
  const auto out = scratch / "out";
  REQUIRE(test::ctrlbench_command(
              {"tune", (scratch / "suite.json").string(), "--out", out.string(), "-q"})
              .code == cli::kSuccess);
  const Json tuned = Json::parse(test::file_text(out / "tuned.json"));
  REQUIRE(tuned.at("sections").size() == 5);
  // (front, type) -> the tighter neighbour's objective, when it was feasible: its optimum is then
  // the warm start, feasible under the looser bound, so the objective cannot rise.
  std::map<std::pair<std::string, std::string>, double> previous;
  for (const auto& section : tuned.at("sections")) {
    const Json& front = section.at("front");
    const double bound = front.at("at_most").get<double>();
    for (const auto& entry : section.at("controllers")) {
      const std::string type = entry.at("type").get<std::string>();
      INFO(section.at("id").get<std::string>() << " " << type);
      const double objective = entry.at("training").at("objective").get<double>();
      const auto key = std::make_pair(front.at("id").get<std::string>(), type);
      if (previous.count(key) != 0) CHECK(objective <= previous[key]);
      previous.erase(key);
      if (entry.at("feasible").get<bool>()) {
        CHECK(entry.at("training").at("budget")[0].at("value").get<double>() <= bound);
        previous[key] = objective;
      }
    }
  }
  CHECK(std::filesystem::exists(out / "front-peak-torque.svg"));
  CHECK(std::filesystem::exists(out / "front-settling-energy.svg"));
}
