// The report and the CSV time series, as a user receives them from `ctrlbench run`.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "app/app.hpp"
#include "controllers/aptbc.hpp"
#include "support/coreutils_sha256.hpp"
#include "support/suite_runs.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using ctrlbench::test::scratch_directory;
using ctrlbench::test::source_path;

namespace {

std::filesystem::path run_ic10(const std::string& label, std::string* stdout_text = nullptr) {
  auto dir = scratch_directory(label) / "out";
  std::ostringstream out, err;
  const int code = cli::run_cli({"run", source_path("benchmarks/suites/paper.json").string(),
                                 "--only", "ic-1.0", "--out", dir.string(), "--quiet"},
                                out, err);
  INFO(err.str());
  REQUIRE(code == cli::kSuccess);
  if (stdout_text) *stdout_text = out.str();
  return dir;
}

}  // namespace

TEST_CASE("report: schema, provenance, resolved parameters, gains and bound", "[report]") {
  std::string table;
  const auto dir = run_ic10("report", &table);
  const nlohmann::json report = nlohmann::json::parse(test::file_text(dir / "report.json"));
  CHECK(report.at("schema") == "ctrlbench.report");
  CHECK(report.at("schema_version") == 1);
  const auto& prov = report.at("provenance");
  for (const char* key : {"ctrlbench_version", "git_commit", "compiler", "build_type"}) {
    CHECK_FALSE(prov.at(key).get<std::string>().empty());
  }
  CHECK(prov.at("suite_sha256") ==
        test::coreutils_sha256(source_path("benchmarks/suites/paper.json")));

  REQUIRE(report.at("runs").size() == 1);
  const auto& run = report.at("runs")[0];
  CHECK(run.at("id") == "ic-1.0");
  CHECK(run.at("status") == "ok");
  const auto& params = run.at("controller").at("params");
  // Defaults the suite file does not mention are filled in.
  CHECK(params.at("fuzzy_width").get<double>() == 1.0);
  CHECK(params.at("theta_hat0").get<double>() == 0.0);
  CHECK(params.at("kappa").get<double>() == 0.4);
  CHECK(run.at("controller").at("derived_gains").at("k1").get<double>() ==
        Approx(3.4998).margin(5e-5));
  CHECK(run.at("controller").at("declared_bound").at("seconds").get<double>() == 5.0);
  CHECK(run.at("plant").at("true").at("m1").get<double>() == 1.2);
  CHECK(run.at("plant").at("nominal").at("m1").get<double>() == 1.5);
  CHECK(run.at("timeseries") == "runs/ic-1.0.csv");
  CHECK_THAT(table, Catch::Contains("ic-1.0") && Catch::Contains("report: "));
}

TEST_CASE("report: the same input gives the same bytes", "[report]") {
  const auto a = run_ic10("determinism-a");
  const auto b = run_ic10("determinism-b");
  CHECK(test::file_text(a / "report.json") == test::file_text(b / "report.json"));
  CHECK(test::file_text(a / "runs/ic-1.0.csv") == test::file_text(b / "runs/ic-1.0.csv"));
}

TEST_CASE("report: the CSV round-trips the log exactly and e = q - qd", "[report]") {
  const auto dir = run_ic10("csv");
  const auto& log = *ctrlbench::test::shipped_suite("paper").result("ic-1.0").log;
  std::ifstream in(dir / "runs/ic-1.0.csv");
  std::string header;
  std::getline(in, header);
  CHECK(header ==
        "t,q1,q2,dq1,dq2,qd1,qd2,dqd1,dqd2,e1,e2,u1,u2,u_cmd1,u_cmd2,theta_hat,dl_hat,z1,z2,alpha1,"
        "alpha2");
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    REQUIRE(v.size() == 21);
    const auto r = static_cast<Eigen::Index>(k);
    REQUIRE(v[0] == log.time()[k]);
    REQUIRE(v[1] == log.q()(r, 0));
    REQUIRE(v[4] == log.dq()(r, 1));
    REQUIRE(v[9] == v[1] - v[5]);
    REQUIRE(v[12] == log.torque()(r, 1));
    REQUIRE(v[14] == log.commanded_torque()(r, 1));
    REQUIRE(v[16] == log.controller_state()(r, 1));
    REQUIRE(v[20] == log.signals()(r, 3));
    ++k;
  }
  CHECK(k == log.size());
  CHECK(k == 10001);
}

TEST_CASE("report: no temporary files are left next to the outputs", "[report]") {
  const auto dir = run_ic10("tmpfiles");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    INFO(entry.path());
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
  }
}

TEST_CASE("report: the bound check counts undecided runs apart and warns", "[report][bounds]") {
  // tests/data/bound_verdicts.json: one run built for each verdict (its description says how).
  const auto dir = scratch_directory("bound-verdicts") / "out";
  std::ostringstream out, err;
  const int code = cli::run_cli(
      {"run", source_path("tests/data/bound_verdicts.json").string(), "--out", dir.string()}, out,
      err);
  INFO(err.str());
  REQUIRE(code == cli::kSuccess);
  const nlohmann::json report = nlohmann::json::parse(test::file_text(dir / "report.json"));
  std::map<std::string, std::string> verdicts;
  for (const auto& run : report.at("runs")) {
    verdicts[run.at("id")] = run.at("metrics").at("bound_check").at("verdict");
  }
  CHECK(verdicts.at("short-horizon") == "undecided");
  CHECK(verdicts.at("long-horizon") == "respected");
  CHECK(verdicts.at("never") == "unsettled");
  CHECK(verdicts.at("late") == "violated");
  const auto& summary = report.at("bound_summary").at("aptbc");
  CHECK(summary.at("runs") == 4);
  CHECK(summary.at("respected") == 1);
  CHECK(summary.at("violations") == 2);  // the late run and the unsettled one
  CHECK(summary.at("unsettled") == 1);
  CHECK(summary.at("undecided") == 1);
  CHECK(out.str().find("warning: 1 run of aptbc had not settled when its horizon ended, before "
                       "the declared bound") != std::string::npos);
  // The page: the bound table's own column, and the chart's series of undecided runs.
  std::ostringstream page_out, page_err;
  REQUIRE(cli::run_cli({"html", (dir / "report.json").string()}, page_out, page_err) ==
          cli::kSuccess);
  const std::string page = test::file_text(dir / "index.html");
  CHECK(page.find("<th") != std::string::npos);
  CHECK(page.find(">undecided<") != std::string::npos);
  CHECK(page.find("undecided (horizon before its bound)") != std::string::npos);
}
