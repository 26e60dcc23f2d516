// Reading a run's CSV back from a report's folder: the columns as written, and the refusals, each
// naming the file and line: a path out of the folder (by "..", absolute, or a symbolic link), a
// row of the wrong length, a cell that is not a number.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.hpp"
#include "reports/run_time_series.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

void write(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string refusal(const std::filesystem::path& dir, const std::string& relative) {
  try {
    read_run_time_series(dir, relative);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("a run's CSV reads back column by column", "[reports]") {
  const auto dir = test::scratch_directory("time-series");
  write(dir / "runs/a.csv", "t,e1,e2,u1\n0,0.5,-1.25,3\n0.001,0.25,nan,-inf\n");
  const RunTimeSeries series = read_run_time_series(dir, "runs/a.csv");
  CHECK(series.names == std::vector<std::string>{"t", "e1", "e2", "u1"});
  CHECK(*series.column("t") == std::vector<double>{0.0, 0.001});
  CHECK(*series.column("e1") == std::vector<double>{0.5, 0.25});
  CHECK(std::isnan(series.column("e2")->at(1)));
  CHECK(series.column("u1")->at(1) == -INFINITY);
  CHECK(series.column("q1") == nullptr);
  CHECK(series.joint_count("e") == 2);
  CHECK(series.joint_count("u") == 1);
  CHECK(series.joint_count("z") == 0);
}

TEST_CASE("a run's CSV outside the report's folder or malformed is refused with its line",
          "[reports]") {
  const auto dir = test::scratch_directory("time-series-bad");
  write(dir / "outside.csv", "t\n0\n");
  write(dir / "report/runs/short.csv", "t,e1\n0,1\n0.1\n");
  write(dir / "report/runs/word.csv", "t,e1\n0,1\n0.1,x1\n");
  write(dir / "report/runs/no_t.csv", "e1\n1\n");
  const auto report = dir / "report";
  std::filesystem::create_symlink(dir / "outside.csv", report / "runs/link.csv");

  CHECK_THAT(refusal(report, "../outside.csv"),
             Catch::Contains("leaves the folder through \"..\"") &&
                 Catch::Contains("allowed: a path inside the report's folder"));
  CHECK_THAT(refusal(report, (dir / "outside.csv").string()),
             Catch::Contains("not a relative path"));
  CHECK_THAT(refusal(report, "runs/link.csv"), Catch::Contains("symbolic link leads out"));
  CHECK_THAT(refusal(report, "runs/short.csv"),
             Catch::Contains("short.csv:3:") && Catch::Contains("1 cells in a row; allowed: 2"));
  CHECK_THAT(
      refusal(report, "runs/word.csv"),
      Catch::Contains("word.csv:3:") && Catch::Contains("column e1: \"x1\" is not a number"));
  CHECK_THAT(refusal(report, "runs/no_t.csv"), Catch::Contains("no column t"));
  CHECK_THAT(refusal(report, "runs/missing.csv"), Catch::Contains("missing.csv"));
}
