// Sweeps through the command, as a user runs them: the same seed and any job count give the same
// report; a resumed run, a merge of shards and a replay with --only give what one uninterrupted
// process gives; a results file of another suite is refused. Each report is compared byte for
// byte with the report of a plain run, computed in the same test.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>

#include <fmt/format.h>

#include "app/app.hpp"
#include "app/progress_meter.hpp"
#include "core/report/results_log.hpp"
#include "core/analysis/sweep_aggregates.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

using test::CommandResult;
using test::ctrlbench_command;

std::string sweep_suite() { return test::data_path("sweep_small.json").string(); }

/// The report of one plain run of the small sweep, computed once.
const std::filesystem::path& plain_run() {
  static const std::filesystem::path directory = [] {
    auto dir = test::scratch_directory("sweep-plain") / "out";
    const auto r =
        ctrlbench_command({"run", sweep_suite(), "--out", dir.string(), "-q", "-j", "1"});
    INFO(r.err);
    REQUIRE(r.code == cli::kSuccess);
    return dir;
  }();
  return directory;
}

std::string report_of(const std::filesystem::path& directory) {
  return test::file_text(directory / "report.json");
}

/// A suite file like sweep_small.json with `edit` applied.
std::filesystem::path edited_suite(const std::string& label,
                                   const std::function<void(Json&)>& edit) {
  Json suite = Json::parse(test::file_text(sweep_suite()));
  edit(suite);
  auto file = test::scratch_directory(label) / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file;
}

}  // namespace

TEST_CASE("sweep run: a report with every run and the aggregates", "[sweep][cli]") {
  const Json report = Json::parse(report_of(plain_run()));
  REQUIRE(report.at("runs").size() == 41);
  CHECK(report.at("sweeps")[0].at("run_count") == 40);
  // Sweep runs keep no CSV; the plain run does.
  CHECK(report.at("runs")[0].at("timeseries") == "runs/plain.csv");
  CHECK(report.at("runs")[1].at("timeseries").is_null());
  CHECK_FALSE(std::filesystem::exists(plain_run() / "runs/mc.aptbc.s00.csv"));

  // The aggregates against a computation of their own from the runs.
  const Json& grouping = report.at("aggregates")[0];
  CHECK(grouping.at("by") == Json({"controller.type"}));
  REQUIRE(grouping.at("groups").size() == 2);
  const Json& pd = grouping.at("groups")[1];
  CHECK(pd.at("label") == "pd");
  std::vector<double> peaks;
  std::string worst_run;
  double worst = -1.0;
  for (const auto& run : report.at("runs")) {
    if (!run.contains("sweep") || run.at("controller").at("type") != "pd") continue;
    const double peak = run.at("metrics").at("peak_torque").at("max").get<double>();
    peaks.push_back(peak);
    if (peak > worst) worst = peak, worst_run = run.at("id").get<std::string>();
  }
  REQUIRE(peaks.size() == 20);
  double mean = 0.0;
  for (double p : peaks) mean += p / 20.0;
  const Json& peak = pd.at("metrics").at("peak_torque");
  CHECK(peak.at("count") == 20);
  CHECK(peak.at("mean").get<double>() == Approx(mean).epsilon(1e-12));
  CHECK(peak.at("max").get<double>() == worst);
  CHECK(peak.at("worst").at("run") == worst_run);
  // PD never settles to 1e-3 rad under the disturbance: counted apart, no numbers.
  const Json& ts = pd.at("metrics").at("settling_time@0.001");
  CHECK(ts.at("settled") == 0);
  CHECK(ts.at("unsettled") == 20);
  CHECK(ts.at("fraction_settled") == 0.0);
  CHECK(ts.at("mean").is_null());
}

TEST_CASE("sweep run: the same seed and any job count give the same report", "[sweep][cli][long]") {
  const auto again = test::scratch_directory("sweep-jobs") / "out";
  const auto r =
      ctrlbench_command({"run", sweep_suite(), "--out", again.string(), "-q", "-j", "2"});
  REQUIRE(r.code == cli::kSuccess);
  CHECK(report_of(again) == report_of(plain_run()));

  const auto reseeded =
      edited_suite("sweep-seed", [](Json& s) { s["sweeps"][0]["random"]["seed"] = 8; });
  const auto other = test::scratch_directory("sweep-seed-run") / "out";
  REQUIRE(ctrlbench_command({"run", reseeded.string(), "--out", other.string(), "-q"}).code ==
          cli::kSuccess);
  const Json a = Json::parse(report_of(plain_run()));
  const Json b = Json::parse(report_of(other));
  CHECK(a.at("runs")[1].at("initial_state") != b.at("runs")[1].at("initial_state"));
  CHECK(a.at("runs")[0] == b.at("runs")[0]);  // the plain run draws nothing
}

TEST_CASE("sweep run: --resume after an interruption gives the uninterrupted report",
          "[sweep][cli][resume]") {
  const auto dir = test::scratch_directory("sweep-resume") / "out";
  std::filesystem::create_directories(dir);
  // What a process killed after 12 runs, in the middle of writing the 13th, leaves behind.
  const std::string full = test::file_text(plain_run() / "results.jsonl");
  std::size_t cut = 0;
  for (int line = 0; line < 13; ++line) cut = full.find('\n', cut) + 1;
  const std::size_t next_end = full.find('\n', cut);
  std::ofstream(dir / "results.jsonl", std::ios::binary)
      << full.substr(0, cut) << full.substr(cut, (next_end - cut) / 2);
  // The same command without --resume would lose those runs: it is refused.
  const auto again = ctrlbench_command({"run", sweep_suite(), "--out", dir.string()});
  CHECK(again.code == cli::kInvalidInput);
  CHECK_THAT(again.err, Catch::Contains("holds 12 of the 41 runs of an interrupted run") &&
                            Catch::Contains("--resume") && Catch::Contains("--force"));
  const auto r = ctrlbench_command({"run", sweep_suite(), "--out", dir.string(), "--resume"});
  INFO(r.err);
  REQUIRE(r.code == cli::kSuccess);
  CHECK_THAT(r.err, Catch::Contains("resuming: 12 of 41 runs"));
  CHECK(report_of(dir) == report_of(plain_run()));
  // Nothing twice, nothing torn: the header and one line per run.
  const ResultsFile file = read_results_file(dir / "results.jsonl");
  CHECK(file.records.size() == 41);
  CHECK_FALSE(file.torn_tail);
}

TEST_CASE("sweep run: --resume refuses the results of another suite",
          "[sweep][cli][resume][long]") {
  const auto changed = edited_suite(
      "sweep-hash", [](Json& s) { s["sweeps"][0]["random"]["axes"][0]["high"] = 0.9; });
  const auto dir = test::scratch_directory("sweep-hash-run") / "out";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(plain_run() / "results.jsonl", dir / "results.jsonl");
  const auto r = ctrlbench_command({"run", changed.string(), "--out", dir.string(), "--resume"});
  CHECK(r.code == cli::kInvalidInput);
  CHECK_THAT(r.err, Catch::Contains("results.jsonl") && Catch::Contains("another suite") &&
                        Catch::Contains("refusing"));
  CHECK_FALSE(std::filesystem::exists(dir / "report.json"));
  // The refused file is left as it was.
  CHECK(test::file_text(dir / "results.jsonl") == test::file_text(plain_run() / "results.jsonl"));
}

TEST_CASE("sweep run: three shards merged give the single-process report", "[sweep][cli][shard]") {
  const auto dir = test::scratch_directory("sweep-shards") / "out";
  std::vector<std::string> files;
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const auto r =
        ctrlbench_command({"run", sweep_suite(), "--out", dir.string(), "--shard", shard, "-q"});
    INFO(r.err);
    REQUIRE(r.code == cli::kSuccess);
    CHECK_THAT(r.out, Catch::Contains("ctrlbench merge"));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "report.json"));
  for (int k = 1; k <= 3; ++k) {
    const auto file = dir / ("results-" + std::to_string(k) + "-of-3.jsonl");
    CHECK(read_results_file(file).records.size() == (k == 3 ? 13U : 14U));
    files.push_back(file.string());
  }
  const auto missing = ctrlbench_command({"merge", files[0], files[2], "--out", dir.string()});
  CHECK(missing.code == cli::kInvalidInput);
  CHECK_THAT(missing.err,
             Catch::Contains("27 of the 41 runs") && Catch::Contains("shards present: 1, 3 of 3"));
  const auto merged = ctrlbench_command({"merge", files[2], files[0], files[1], "-q"});
  INFO(merged.err);
  REQUIRE(merged.code == cli::kSuccess);
  CHECK(report_of(dir) == report_of(plain_run()));
  CHECK(test::file_text(dir / "runs/plain.csv") == test::file_text(plain_run() / "runs/plain.csv"));

  const auto bad_shard = ctrlbench_command({"run", sweep_suite(), "--shard", "4/3"});
  CHECK(bad_shard.code == cli::kInvalidInput);
  CHECK_THAT(bad_shard.err, Catch::Contains("--shard") && Catch::Contains("1 <= K <= N"));
}

TEST_CASE("sweep run: --only replays one run of a sweep bit for bit, with its CSV",
          "[sweep][cli]") {
  const auto dir = test::scratch_directory("sweep-only") / "out";
  const auto r =
      ctrlbench_command({"run", sweep_suite(), "--out", dir.string(), "--only", "mc.pd.s07", "-q"});
  INFO(r.err);
  REQUIRE(r.code == cli::kSuccess);
  const Json alone = Json::parse(report_of(dir)).at("runs")[0];
  Json in_sweep;
  const Json full = Json::parse(report_of(plain_run()));
  for (const auto& run : full.at("runs")) {
    if (run.at("id") == "mc.pd.s07") in_sweep = run;
  }
  REQUIRE(alone.at("id") == "mc.pd.s07");
  CHECK(alone.at("metrics") == in_sweep.at("metrics"));
  CHECK(alone.at("initial_state") == in_sweep.at("initial_state"));
  CHECK(alone.at("timeseries") == "runs/mc.pd.s07.csv");
  CHECK(std::filesystem::file_size(dir / "runs/mc.pd.s07.csv") > 1000);
}

TEST_CASE("sweep run: --sweep runs one sweep's runs, with the numbers of the whole suite's run",
          "[sweep][cli]") {
  // Two sweeps, "train" (2 runs) and "test" (3 runs).
  const std::string suite = test::data_path("tuning_known_optimum.json").string();
  const auto dir = test::scratch_directory("sweep-one");
  REQUIRE(ctrlbench_command({"run", suite, "--out", (dir / "all").string(), "-q"}).code ==
          cli::kSuccess);
  const auto r =
      ctrlbench_command({"run", suite, "--out", (dir / "test").string(), "--sweep", "test", "-q"});
  INFO(r.err);
  REQUIRE(r.code == cli::kSuccess);
  const Json all = Json::parse(report_of(dir / "all"));
  const Json one = Json::parse(report_of(dir / "test"));
  std::map<std::string, Json> metrics_of_all;
  for (const auto& run : all.at("runs")) metrics_of_all[run.at("id")] = run.at("metrics");
  std::vector<std::string> ids;
  for (const auto& run : one.at("runs")) {
    ids.push_back(run.at("id"));
    CHECK(run.at("metrics") == metrics_of_all.at(run.at("id")));
  }
  CHECK(ids == std::vector<std::string>{"test.s0", "test.s1", "test.s2"});
  // The results file's header records the choice (so --resume and merge compare it).
  const std::string results = test::file_text(dir / "test" / "results.jsonl");
  const Json header = Json::parse(results.substr(0, results.find('\n')));
  CHECK(header.at("selection").at("sweeps") == Json({"test"}));
  // The aggregates are of the runs that ran: the one sweep's.
  REQUIRE_FALSE(one.at("aggregates").empty());
  for (const auto& grouping : one.at("aggregates")) CHECK(grouping.at("sweep") == "test");
  // With --only, the runs either names.
  const auto both = ctrlbench_command({"run", suite, "--out", (dir / "both").string(), "--sweep",
                                       "test", "--only", "train.s1", "-q"});
  REQUIRE(both.code == cli::kSuccess);
  CHECK(Json::parse(report_of(dir / "both")).at("runs").size() == 4);
  // An unknown sweep is refused with the suite's sweeps, nothing run or written.
  const auto unknown = ctrlbench_command(
      {"run", suite, "--out", (dir / "unknown").string(), "--sweep", "tset", "-q"});
  CHECK(unknown.code == cli::kInvalidInput);
  CHECK_THAT(unknown.err, Catch::Contains("--sweep: no sweep with id 'tset'") &&
                              Catch::Contains("did you mean 'test'") &&
                              Catch::Contains("allowed: train, test"));
  CHECK_FALSE(std::filesystem::exists(dir / "unknown"));
}

TEST_CASE("sweep run: --dry-run prints the expansion and runs nothing", "[sweep][cli]") {
  const auto dir = test::scratch_directory("sweep-dry") / "out";
  const auto r = ctrlbench_command({"run", sweep_suite(), "--out", dir.string(), "--dry-run"});
  REQUIRE(r.code == cli::kSuccess);
  CHECK_THAT(r.out, Catch::Contains("41 runs") &&
                        Catch::Contains("sweep mc: 2 grid points x 20 samples = 40") &&
                        Catch::Contains("mc.aptbc.s08") && Catch::Contains("and 31 more"));
  CHECK_FALSE(std::filesystem::exists(dir));
}

TEST_CASE("sample statistics: mean, deviation, median, p95 and worst by hand", "[sweep][stats]") {
  // numpy: mean 4, std(ddof=1) sqrt(12.5), median 3, percentile(95) 8.8.
  const SampleStatistics s = sample_statistics({3.0, 10.0, 1.0, 4.0, 2.0});
  CHECK(s.count == 5);
  CHECK(s.mean == Approx(4.0));
  CHECK(s.deviation == Approx(std::sqrt(12.5)));
  CHECK(s.min == 1.0);
  CHECK(s.median == 3.0);
  CHECK(s.p95 == Approx(8.8));
  CHECK(s.max == 10.0);
  CHECK(s.worst == 1);
  const SampleStatistics one = sample_statistics({2.5});
  CHECK(one.median == 2.5);
  CHECK(one.p95 == 2.5);
  CHECK(std::isnan(one.deviation));
  CHECK(quantile_of_sorted({0.0, 10.0}, 0.25) == Approx(2.5));
}

TEST_CASE("aggregates: diverged runs and unsettled ones are counted apart", "[sweep][stats]") {
  const auto run = [](const std::string& id, const std::string& status, Json ts, double peak) {
    Json metrics = nullptr;
    if (status == "ok") {
      metrics = {{"settling_time", {{{"band", 0.01}, {"max", ts}}}},
                 {"peak_torque", {{"max", peak}}}};
    }
    return Json{{"id", id},
                {"status", status},
                {"controller", {{"type", "pd"}}},
                {"sweep", {{"id", "s"}, {"point", Json::object()}}},
                {"metrics", metrics}};
  };
  const Json report = {{"sweeps", {{{"id", "s"}, {"group_by", Json::array()}}}},
                       {"runs",
                        {run("a", "ok", 1.0, 10.0), run("b", "ok", nullptr, 30.0),
                         run("c", "diverged", nullptr, 0.0), run("d", "ok", 3.0, 20.0)}}};
  const Json aggregates = sweep_aggregates(report);
  REQUIRE(aggregates.size() == 2);  // all runs, and by controller
  const Json& group = aggregates[0].at("groups")[0];
  CHECK(group.at("label") == "all");
  CHECK(group.at("runs") == 4);
  CHECK(group.at("finished") == 3);
  CHECK(group.at("diverged") == 1);
  const Json& ts = group.at("metrics").at("settling_time@0.01");
  CHECK(ts.at("settled") == 2);
  CHECK(ts.at("unsettled") == 1);
  CHECK(ts.at("fraction_settled").get<double>() == Approx(2.0 / 3.0));
  CHECK(ts.at("mean") == 2.0);
  CHECK(ts.at("worst").at("run") == "d");
  const Json& peak = group.at("metrics").at("peak_torque");
  CHECK(peak.at("count") == 3);
  CHECK(peak.at("mean") == 20.0);
  CHECK(peak.at("worst").at("run") == "b");
}

TEST_CASE("progress line: done, rate from this process's runs, ETA, diverged", "[sweep][cli]") {
  cli::ProgressCounts counts;
  counts.total = 1600;
  counts.done = 421;
  counts.resumed = 20;  // found in the results file: no part of the rate
  counts.diverged = 3;
  counts.elapsed_seconds = 10.0;
  // 401 runs in 10 s: 40.1 runs/s; 1179 left: 29.4 s.
  CHECK(cli::progress_line(counts, 10) ==
        "[##--------] 421/1600 runs  26.3 %  40.1 runs/s  ETA 0:29  diverged 3");
  counts.done = 1600;
  counts.errors = 1;
  CHECK(cli::progress_line(counts, 0) ==
        "1600/1600 runs 100.0 %  158 runs/s  diverged 3  errors 1");
  CHECK(cli::format_duration(3725.4) == "1:02:05");
  CHECK(cli::format_duration(59.6) == "1:00");
}

TEST_CASE("table of a sweep report: one row per group, the aggregates' numbers",
          "[sweep][cli][long]") {
  const auto report_file = (plain_run() / "report.json").string();
  const auto r = ctrlbench_command(
      {"table", report_file, "--format", "csv", "--metrics", "settling_time@0.01,peak_torque"});
  INFO(r.err);
  REQUIRE(r.code == cli::kSuccess);
  std::istringstream lines(r.out);
  std::string header, aptbc, pd;
  std::getline(lines, header);
  std::getline(lines, aptbc);
  std::getline(lines, pd);
  CHECK_THAT(header, Catch::StartsWith("sweep,grouping,group,runs,finished,Ts@0.01 mean [s]") &&
                         Catch::Contains("Ts@0.01 p95 [s]") && Catch::Contains("Ts@0.01 settled") &&
                         Catch::Contains("peak |u| max [N m]"));
  CHECK_THAT(aptbc, Catch::StartsWith("mc,controller.type,aptbc,20,1,"));  // finished: 20/20
  // The p95 of PD's peak torque, as the report's aggregates give it, at full precision.
  const Json report = Json::parse(report_of(plain_run()));
  const double p95 =
      report.at("aggregates")[0].at("groups")[1].at("metrics").at("peak_torque").at("p95");
  CHECK_THAT(pd, Catch::Contains(fmt::format("{:.17g}", p95)));
  // A report without sweeps: rows by the runs' group; small_report.json's runs have none, so
  // each row is a controller's runs.
  const auto plain = ctrlbench_command(
      {"table", test::data_path("small_report.json").string(), "--rows", "groups"});
  CHECK(plain.code == cli::kSuccess);
  CHECK_THAT(plain.out, Catch::StartsWith("| group | runs | finished |") &&
                            Catch::Contains("| pd | 2 |") && Catch::Contains("| smc | 2 |"));
}

TEST_CASE("sweep tables: a group with an unsettled run has no worst settling time",
          "[sweep][cli]") {
  // Counted from the runs: PD's group settles to 0.01 rad in some runs only, APTBC's in all.
  const Json report = Json::parse(report_of(plain_run()));
  std::map<std::string, std::pair<int, int>> settled_of;  // controller -> (settled, runs)
  for (const auto& run : report.at("runs")) {
    if (!run.contains("sweep")) continue;
    auto& [settled, runs] = settled_of[run.at("controller").at("type").get<std::string>()];
    ++runs;
    settled += run.at("metrics").at("settling_time")[0].at("max").is_number() ? 1 : 0;
  }
  REQUIRE(settled_of.at("aptbc").first == 20);
  REQUIRE(settled_of.at("pd").first > 0);
  REQUIRE(settled_of.at("pd").first < 20);
  const CommandResult table =
      ctrlbench_command({"table", (plain_run() / "report.json").string(), "--rows", "groups",
                         "--metrics", "settling_time@0.01", "--format", "csv"});
  REQUIRE(table.code == cli::kSuccess);
  INFO(table.out);
  // CSV: ..., mean, std, median, p95, max, settled (the fraction, full precision)
  CHECK(table.out.find(",pd,20,1,") != std::string::npos);
  const std::string pd_line = table.out.substr(table.out.find(",pd,20,1,"));
  CHECK(pd_line.find(",unsettled,") != std::string::npos);
  const std::string aptbc_line = table.out.substr(table.out.find(",aptbc,20,1,"));
  CHECK(aptbc_line.substr(0, aptbc_line.find('\n')).find("unsettled") == std::string::npos);
  // The Markdown form: the max cell, then the settled count.
  const std::string pd_settled = std::to_string(settled_of.at("pd").first) + "/20";
  const CommandResult markdown =
      ctrlbench_command({"table", (plain_run() / "report.json").string(), "--rows", "groups",
                         "--metrics", "settling_time@0.01"});
  CHECK(markdown.out.find("| unsettled | " + pd_settled + " |") != std::string::npos);
}
