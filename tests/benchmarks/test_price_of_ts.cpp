// The shipped price-of-ts suite (benchmarks/suites/price-of-ts.json): aptbc, pt-smc and
// fixed-time at six declared settling bounds each, on the bound-check cases. The declared bound
// of every run is checked against its closed form, computed here from the run's gains: Ts for
// aptbc, Tc1 + Tc2 for pt-smc, and for fixed-time T_max = pi / (g sqrt(a b)) with
// a = 2^(1 - g/2) min(k1, h1) and b = 2 n^(-g/2) min(k2, h2) for n = 2 joints (Aldana-Lopez et
// al. 2019), which scaling the four gains by c divides by c. A reduced variant (the largest
// and a middle initial error at every bound) is run in full: each law settles within the bound
// it declares, as its theorem says for the nominal plant, and `ctrlbench plot` draws the
// price-of-bound figure for it.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "app/app.hpp"
#include "core/run/run_api.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

const std::filesystem::path kPriceSuite = test::source_path("benchmarks/suites/price-of-ts.json");

double fixed_time_bound(const nlohmann::json& p) {
  const double g = p.at("gamma").get<double>();
  const double a =
      std::pow(2.0, 1.0 - g / 2.0) * std::min(p.at("k1").get<double>(), p.at("h1").get<double>());
  const double b =
      2.0 * std::pow(2.0, -g / 2.0) * std::min(p.at("k2").get<double>(), p.at("h2").get<double>());
  return std::numbers::pi / (g * std::sqrt(a * b));
}

}  // namespace

TEST_CASE("price-of-ts suite: six declared bounds per law, each its closed form",
          "[bounds][shipped]") {
  const Suite suite = load_suite(kPriceSuite, {}, [](const Suite&) {});
  std::map<std::string, std::set<double>> bounds;
  std::map<std::string, int> runs;
  for (RunSpec run : suite.runs) {
    run.settings.horizon = 0.01;  // the bound is the controller's, from its gains
    const RunResult result = execute_run(run);
    REQUIRE(result.status == RunStatus::kOk);
    const double declared = result.declared_bound.at("seconds").get<double>();
    const nlohmann::json& p = run.controller.params;
    const std::string& type = run.controller.type;
    const double expected = type == "aptbc" ? p.at("Ts").get<double>()
                            : type == "pt-smc"
                                ? p.at("Tc1").get<double>() + p.at("Tc2").get<double>()
                                : fixed_time_bound(p);
    CHECK(declared == Approx(expected).epsilon(1e-12));
    bounds[type].insert(std::round(declared * 1e6) / 1e6);
    ++runs[type];
  }
  for (const char* type : {"aptbc", "pt-smc", "fixed-time"}) {
    INFO(type);
    CHECK(runs[type] == 6 * 27);
    REQUIRE(bounds[type].size() == 6);
    // From about half a second to about eight.
    CHECK(*bounds[type].begin() == Approx(0.5).epsilon(0.01));
    CHECK(*bounds[type].rbegin() == Approx(8.0).epsilon(0.01));
  }
}

TEST_CASE("price-of-ts suite reduced: every bound holds, and the figure is drawn",
          "[bounds][shipped][cli][long]") {
  const Suite suite = load_suite(kPriceSuite, {}, [](const Suite&) {});
  std::vector<std::string> args = {"run", kPriceSuite.string()};
  for (const RunSpec& run : suite.runs) {
    const std::string& id = run.id;
    if (id.ends_with(".e100.d12") || id.ends_with(".e1.d12")) {
      args.push_back("--only");
      args.push_back(id);
    }
  }
  REQUIRE(args.size() == 2 + 2 * 36);
  const auto dir = test::scratch_directory("price-of-ts") / "out";
  args.insert(args.end(), {"--out", dir.string(), "-q"});
  REQUIRE(test::ctrlbench_command(args).code == cli::kSuccess);
  const auto report = nlohmann::json::parse(test::file_text(dir / "report.json"));
  REQUIRE(report.at("runs").size() == 36);
  for (const auto& run : report.at("runs")) {
    INFO(run.at("id").get<std::string>());
    REQUIRE(run.at("status") == "ok");
    const auto& settling = run.at("metrics").at("settling_time")[0];
    REQUIRE(settling.at("max").is_number());
    CHECK(settling.at("max").get<double>() <=
          run.at("controller").at("declared_bound").at("seconds").get<double>());
  }
  const auto figures = dir / "figures";
  const auto plotted =
      test::ctrlbench_command({"plot", (dir / "report.json").string(), "--out", figures.string()});
  REQUIRE(plotted.code == cli::kSuccess);
  CHECK(std::filesystem::file_size(figures / "price-of-bound.svg") > 1000);
  CHECK(std::filesystem::exists(figures / "price-of-bound.png"));
  // The laws run at several bounds: the bound check draws each run over its own bound.
  CHECK_THAT(test::file_text(figures / "bound-check.svg"),
             Catch::Contains("settling time / declared bound"));
}
