#include <algorithm>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/cli/app.hpp"
#include "core/cli/commands.hpp"
#include "core/error.hpp"
#include "core/io/nearest_name.hpp"
#include "core/io/report_writer.hpp"
#include "core/io/suite.hpp"
#include "core/sim/parallel_runs.hpp"
#include "core/sim/run_executor.hpp"
#include "reports/summary_table.hpp"

namespace ctrlbench::cli {

namespace {

std::vector<const RunSpec*> select_runs(const Suite& suite, const std::vector<std::string>& only) {
  std::vector<const RunSpec*> selected;
  if (only.empty()) {
    for (const auto& run : suite.runs) selected.push_back(&run);
    return selected;
  }
  for (const auto& id : only) {
    const RunSpec* run = suite.find(id);
    if (run == nullptr) {
      throw InputError(suite.file, "",
                       fmt::format("--only: no run with id '{}'{}; ids: {}", id,
                                   did_you_mean(id, suite.ids()), join_names(suite.ids())));
    }
    selected.push_back(run);
  }
  return selected;
}

}  // namespace

int run_suite_command(const RunOptions& options, std::ostream& out, std::ostream& err) {
  Suite suite;
  std::vector<const RunSpec*> selected;
  try {
    suite = load_suite(options.suite_file);
    selected = select_runs(suite, options.only);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  const std::filesystem::path directory = options.output_directory.empty()
                                              ? std::filesystem::path("results") / suite.name
                                              : std::filesystem::path(options.output_directory);

  std::size_t finished = 0;
  const auto progress = [&](std::size_t, const RunResult& r) {
    ++finished;
    if (options.quiet) return;
    std::string detail;
    if (r.status == RunStatus::kDiverged) {
      detail = fmt::format(" at t = {:.4g} s: {}", r.outcome.end_time, r.outcome.reason);
    } else if (r.status == RunStatus::kError) {
      detail = ": " + r.error;
    }
    fmt::print(err, "[{}/{}] {} {}{} ({:.2f} s)\n", finished, selected.size(), r.id,
               status_name(r.status), detail, r.wall_seconds);
  };
  const unsigned jobs = options.jobs == 0 ? hardware_jobs() : options.jobs;
  const std::vector<RunResult> results = execute_runs(selected, jobs, progress);
  const bool any_error = std::any_of(results.begin(), results.end(), [](const RunResult& r) {
    return r.status == RunStatus::kError;
  });

  const nlohmann::json report = build_report(suite, selected, results);
  try {
    write_outputs(directory, report, results);
  } catch (const std::exception& error) {
    fmt::print(err, "error: cannot write the outputs to {}: {}\n", directory.string(),
               error.what());
    return kRunFailed;
  }
  print_summary_table(report, out);
  print_bound_summary(report, out);
  fmt::print(out, "\nreport: {}\n", (directory / "report.json").string());
  fmt::print(out, "time series: {}\n", (directory / "runs").string());
  return any_error ? kRunFailed : kSuccess;
}

}  // namespace ctrlbench::cli
