// Reading back what ctrlbench wrote, after a hand edit: control characters in ids and labels are
// shown escaped in every table format and in the comparison; a comparison prints changes of any
// size in bounded length and treats a metric that disappeared as worse; the results file of
// --resume and merge refuses an edited record, the record of another run and shards of two
// different splits, each with its line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/app.hpp"
#include "core/report/results_log.hpp"
#include "core/support/printable_text.hpp"
#include "reports/comparison_table.hpp"
#include "reports/report_diff.hpp"
#include "reports/report_file.hpp"
#include "reports/table_formats.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

using test::CommandResult;
using test::ctrlbench_command;

/// The bytes of `text` below 0x20 (other than the newlines that end lines) and DEL.
std::size_t raw_controls(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return (byte < 0x20 && ch != '\n') || byte == 0x7f;
  }));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// A report whose run ids and controller names carry a newline, ESC, NUL, DEL, a tab and a C1
/// control, as JSON escapes (what a hand edit of report.json can put there).
const char* kHostileReport = R"({
  "schema": "ctrlbench.report", "schema_version": 1,
  "runs": [
    {"id": "two\nlines", "status": "ok", "controller": {"type": "p\td"},
     "metrics": {"peak_torque": {"max": 1.0}, "settling_time": [{"band": 0.01, "max": 1.0}]}},
    {"id": "\u001b[31mred\u001b[0m", "status": "ok", "controller": {"type": "nul\u0000x"},
     "metrics": {"peak_torque": {"max": 2.0}, "settling_time": [{"band": 0.01, "max": null}]}},
    {"id": "del\u007f c1\u009b", "status": "diverged", "controller": {"type": "pd"},
     "metrics": null}
  ]
})";

/// The figures suite (three short runs) run once into a scratch folder.
const std::filesystem::path& figures_run() {
  static const std::filesystem::path directory = [] {
    auto dir = test::scratch_directory("reading-figures") / "out";
    const auto r = ctrlbench_command(
        {"run", test::data_path("figures_suite.json").string(), "--out", dir.string(), "-q"});
    INFO(r.err);
    REQUIRE(r.code == cli::kSuccess);
    return dir;
  }();
  return directory;
}

}  // namespace

TEST_CASE("printable: controls and invalid UTF-8 escaped, text and UTF-8 kept", "[report]") {
  CHECK(printable("plain text, \\ and |") == "plain text, \\ and |");
  CHECK(printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
  CHECK(printable(std::string("a\0b", 3)) == "a\\x00b");
  CHECK(printable("\x1b[31m") == "\\x1b[31m");
  CHECK(printable("\x7f") == "\\x7f");
  CHECK(printable("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80") ==
        "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
  CHECK(printable("\xc2\x9b") == "\\u009b");              // C1 CSI, which 8-bit terminals obey
  CHECK(printable("\xff") == "\\xff");                    // never valid in UTF-8
  CHECK(printable("\xe2\x82") == "\\xe2\\x82");           // a sequence cut short
  CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");           // an overlong '/'
  CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
}

TEST_CASE("table: control characters from a report are escaped in every format",
          "[table][report]") {
  const Json report = parse_report_text(kHostileReport, "hostile.json");
  const auto metrics = parse_metric_columns(default_metric_list(), "--metrics");
  for (const TableRows rows : {TableRows::kRuns, TableRows::kControllers}) {
    const ComparisonTable table = build_comparison_table(report, metrics, rows);
    for (const TableFormat format : {TableFormat::kMarkdown, TableFormat::kCsv, TableFormat::kLatex,
                                     TableFormat::kJson, TableFormat::kHtml}) {
      const std::string text = render_table(table, format);
      INFO(text);
      CHECK(raw_controls(text) == 0);
      CHECK(text.find("\xc2\x9b") == std::string::npos);
    }
  }
  const std::string markdown = render_table(
      build_comparison_table(report, metrics, TableRows::kRuns), TableFormat::kMarkdown);
  // Header, rule and one line per run: the newline in an id forges no row.
  CHECK(lines_of(markdown).size() == 2 + 3);
  CHECK_THAT(markdown, Catch::Contains("| two\\nlines |") &&
                           Catch::Contains("| \\x1b[31mred\\x1b[0m |") &&
                           Catch::Contains("| del\\x7f c1\\u009b |"));
  const std::string csv = render_table(
      build_comparison_table(report, metrics, TableRows::kControllers), TableFormat::kCsv);
  CHECK(lines_of(csv).size() == 1 + 3);
  CHECK_THAT(csv, Catch::Contains("nul\\x00x,") && Catch::Contains("p\\td,"));
  const std::string latex =
      render_table(build_comparison_table(report, metrics, TableRows::kRuns), TableFormat::kLatex);
  // The backslash of an escape is LaTeX text, not a command.
  CHECK_THAT(latex, Catch::Contains("two\\textbackslash{}nlines"));
}

TEST_CASE("diff: ids with control characters are escaped", "[table][diff][report]") {
  const Json old_report = parse_report_text(kHostileReport, "hostile.json");
  Json new_report = old_report;
  new_report["runs"][1]["metrics"]["peak_torque"]["max"] = 3.0;
  new_report["runs"].erase(0);
  const auto metrics = parse_metric_columns("peak_torque", "--metrics");
  const std::string text = render_diff(diff_reports(old_report, new_report, metrics, 0.05), 0.05);
  INFO(text);
  CHECK(raw_controls(text) == 0);
  CHECK_THAT(text, Catch::Contains("| \\x1b[31mred\\x1b[0m | peak_torque | 2.000 | 3.000 |") &&
                       Catch::Contains("run two\\nlines is missing from NEW"));
}

TEST_CASE("diff: huge changes print in bounded length, a vanished metric is worse",
          "[table][diff]") {
  const Json old_report = load_report(test::data_path("small_report.json"));
  const auto metrics = parse_metric_columns("peak_torque,torque_energy", "--metrics");
  Json huge = old_report;
  huge["runs"][0]["metrics"]["peak_torque"]["max"] = 1e300;  // from 10
  ReportDiff d = diff_reports(old_report, huge, metrics, 0.05);
  REQUIRE(d.changes.size() == 1);
  std::string text = render_diff(d, 0.05);
  INFO(text);
  // (1e300 - 10) / 10 = 1e299, that is +1e301 %.
  CHECK_THAT(text,
             Catch::Contains("| a-1 | peak_torque | 10.00 | 1.000e+300 | +1.000e+301 % | WORSE |"));
  // 1e308 from 10 is +1e309 %, beyond the largest double: shown as such, not in 300 digits.
  huge["runs"][0]["metrics"]["peak_torque"]["max"] = 1e308;
  text = render_diff(diff_reports(old_report, huge, metrics, 0.05), 0.05);
  for (const auto& line : lines_of(text)) CHECK(line.size() < 100);
  CHECK_THAT(text, Catch::Contains("| 10.00 | 1.000e+308 | +inf % | WORSE |"));

  Json vanished = old_report;
  vanished["runs"][0]["metrics"].erase("torque_energy");
  d = diff_reports(old_report, vanished, metrics, 0.05);
  REQUIRE(d.changes.size() == 1);
  CHECK(d.changes[0].verdict == "WORSE");
  CHECK(d.regressions == 1);
  // And back: a metric that appears is no regression.
  d = diff_reports(vanished, old_report, metrics, 0.05);
  REQUIRE(d.changes.size() == 1);
  CHECK(d.changes[0].verdict == "new");
  CHECK(d.regressions == 0);
}

TEST_CASE("diff: a metric that became a string is refused, not within tolerance", "[table][diff]") {
  const auto dir = test::scratch_directory("diff-string");
  std::string text = test::file_text(test::data_path("small_report.json"));
  const std::string number = "\"peak_torque\": {\"max\": 10.0}";
  REQUIRE(text.find(number) != std::string::npos);
  text.replace(text.find(number), number.size(), "\"peak_torque\": {\"max\": \"10.0\"}");
  write_text(dir / "edited.json", text);
  const auto r = ctrlbench_command(
      {"diff", test::data_path("small_report.json").string(), (dir / "edited.json").string()});
  CHECK(r.code == cli::kInvalidInput);
  CHECK_THAT(r.err, Catch::StartsWith("error: ") &&
                        Catch::Contains("edited.json:8: runs[0].metrics.peak_torque.max: expected "
                                        "number or null, got string"));
  CHECK(r.out.find("within tolerance") == std::string::npos);
}

TEST_CASE("report reading: what ctrlbench writes passes its reader", "[report][results]") {
  const auto& dir = figures_run();
  const Json report = load_report(dir / "report.json");
  CHECK(report.at("runs").size() == 3);
  const ResultsFile results = read_results_file(dir / "results.jsonl");
  REQUIRE(results.records.size() == 3);
  for (const auto& record : results.records) {
    CHECK(record.at("run_hash").get<std::string>().size() == 64);
    CHECK(record.at("sha256").get<std::string>().size() == 64);
  }
  CHECK(results.record_lines == std::vector<std::size_t>{2, 3, 4});
  // Provenance names the suite file without the folder it was given from.
  CHECK(report.at("provenance").at("suite_file") == "figures_suite.json");
}

TEST_CASE("resume: an edited record or the record of another run is refused with its line",
          "[results][resume][cli]") {
  const std::string suite = test::data_path("figures_suite.json").string();
  const std::string full = test::file_text(figures_run() / "results.jsonl");
  std::vector<std::string> lines = lines_of(full);
  REQUIRE(lines.size() == 4);
  // What a process killed after two runs leaves: the header and two records.
  const auto interrupted = [&](const std::vector<std::string>& records) {
    const auto dir = test::scratch_directory("resume-edited") / "out";
    std::filesystem::create_directories(dir);
    write_text(dir / "results.jsonl", lines[0] + "\n" + records[0] + "\n" + records[1] + "\n");
    return dir;
  };

  SECTION("a record edited by hand") {
    std::string edited = lines[2];
    const auto at = edited.find("\"peak_torque\":{\"max\":");
    REQUIRE(at != std::string::npos);
    edited.insert(at + 21, "-12345");  // a number still, but not what was computed
    const auto dir = interrupted({lines[1], edited});
    const auto r = ctrlbench_command({"run", suite, "--out", dir.string(), "--resume", "-q"});
    CHECK(r.code == cli::kInvalidInput);
    CHECK_THAT(r.err, Catch::Contains("results.jsonl:3: sha256: the record does not match its "
                                      "checksum"));
    CHECK_FALSE(std::filesystem::exists(dir / "report.json"));
  }
  SECTION("a record of another run under this index, with a valid checksum") {
    Json record = Json::parse(lines[1]);
    record["run_hash"] = std::string(64, 'a');
    record["sha256"] = results_record_checksum(Json::parse(lines[0]).at("run_hash"), record);
    const auto dir = interrupted({record.dump(), lines[2]});
    const auto r = ctrlbench_command({"run", suite, "--out", dir.string(), "--resume", "-q"});
    CHECK(r.code == cli::kInvalidInput);
    CHECK_THAT(r.err, Catch::Contains("results.jsonl:2: run_hash: the record of run") &&
                          Catch::Contains("is the result of another run"));
    CHECK_FALSE(std::filesystem::exists(dir / "report.json"));
  }
  SECTION("the untouched records resume to the uninterrupted report") {
    const auto dir = interrupted({lines[1], lines[2]});
    const auto r = ctrlbench_command({"run", suite, "--out", dir.string(), "--resume", "-q"});
    INFO(r.err);
    CHECK(r.code == cli::kSuccess);
    CHECK(test::file_text(dir / "report.json") == test::file_text(figures_run() / "report.json"));
  }
}

TEST_CASE("merge: shards of different splits are refused, naming the files",
          "[results][merge][cli]") {
  const std::string suite = test::data_path("figures_suite.json").string();
  const auto dir = test::scratch_directory("merge-splits") / "out";
  for (const char* shard : {"1/2", "2/3", "3/3"}) {
    const auto r = ctrlbench_command({"run", suite, "--out", dir.string(), "--shard", shard, "-q"});
    INFO(r.err);
    REQUIRE(r.code == cli::kSuccess);
  }
  const auto r = ctrlbench_command({"merge", (dir / "results-1-of-2.jsonl").string(),
                                    (dir / "results-2-of-3.jsonl").string(),
                                    (dir / "results-3-of-3.jsonl").string(), "-q"});
  CHECK(r.code == cli::kInvalidInput);
  CHECK_THAT(r.err, Catch::Contains("results-2-of-3.jsonl:1: selection.shard: shard 2 of 3, but") &&
                        Catch::Contains("results-1-of-2.jsonl is a shard of 2") &&
                        Catch::Contains("different splits"));
  CHECK(r.err.find("shards present") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "report.json"));
}
