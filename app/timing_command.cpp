// `ctrlbench timing SUITE`: the cost of each controller's update, measured by replaying a
// recorded run of the suite through compute() (core/timing/update_timing.hpp), printed as a
// table and, with --report DIR, stored in DIR/report.json under "timing".
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "core/support/printable_text.hpp"
#include "reports/report_file.hpp"

namespace ctrlbench::cli {
namespace {

using Json = nlohmann::json;

/// The runs to replay: those --only names, else the first run of each controller in the suite.
std::vector<const RunSpec*> timed_runs(const Suite& suite, const std::vector<std::string>& only) {
  std::vector<const RunSpec*> runs;
  if (!only.empty()) {
    for (const auto& id : only) {
      const RunSpec* spec = suite.find(id);
      if (spec == nullptr) {
        throw InputError(suite.file, "runs", fmt::format("no run with id '{}'", id));
      }
      runs.push_back(spec);
    }
    return runs;
  }
  std::set<std::string> seen;
  for (const RunSpec& spec : suite.runs) {
    if (seen.insert(spec.controller.type).second) runs.push_back(&spec);
  }
  return runs;
}

std::string instructions_cell(const UpdateTiming& t) {
  return t.instructions ? fmt::format("{:.0f}", *t.instructions) : "not available";
}

void print_table(const std::vector<UpdateTiming>& timings, std::ostream& out) {
  if (!timings.empty()) fmt::print(out, "machine: {}\n\n", timings.front().machine.text());
  fmt::print(out,
             "| controller | run | median | p90 | p99 | p99.9 | max | CV | instructions | "
             "allocations | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& t : timings) {
    fmt::print(out,
               "| {}{} | {} | {:.0f} ns | {:.0f} ns | {:.0f} ns | {:.0f} ns | {:.0f} ns | "
               "{:.1f} % | {} | {} | {} |\n",
               t.controller, t.origin == "built-in" ? "" : " (plugin)", t.run_id, t.median_ns,
               t.p90_ns, t.p99_ns, t.p999_ns, t.max_ns, 100.0 * t.cv, instructions_cell(t),
               t.allocations, t.verdict());
  }
}

void print_warnings(const std::vector<UpdateTiming>& timings, std::ostream& err) {
  for (const auto& t : timings) {
    if (!t.optimized) {
      fmt::print(err,
                 "warning: {}: its plugin {} was compiled without optimisation: an update costs "
                 "many times what it costs optimised; rebuild it with "
                 "-DCMAKE_BUILD_TYPE=Release (or no build type)\n",
                 t.controller, t.origin);
    }
    if (t.allocations > 0) {
      fmt::print(err,
                 "warning: {}: {} heap allocations in compute(); an update must not allocate\n",
                 t.controller, t.allocations);
    }
    if (t.noisy()) {
      // Pinning is the advice only where the process is not pinned already.
      fmt::print(err,
                 "warning: {}: the passes vary by {:.0f} % (CV above {:.0f} %): the machine was "
                 "busy; {}\n",
                 t.controller, 100.0 * t.cv, 100.0 * kTimingCvWarning,
                 t.machine.pinned() ? "the process is pinned to one CPU already: stop other "
                                      "work on that CPU and measure again"
                                    : "pin the process to one core (taskset -c 1) and measure "
                                      "again");
    }
  }
  if (!timings.empty() && !timings.front().instructions) {
    fmt::print(err, "note: instructions per update not available: {}\n",
               timings.front().instructions_unavailable);
  }
}

/// DIR/report.json, checked to be a report of this same suite, before anything is timed.
Json report_of_suite(const std::filesystem::path& directory, const Suite& suite) {
  const std::filesystem::path file = directory / "report.json";
  if (!std::filesystem::exists(file)) {
    throw InputError(file.string(), "",
                     fmt::format("no report to add the timings to; run the suite first: "
                                 "ctrlbench run {} --out {}",
                                 suite.file, directory.string()));
  }
  Json report = load_report(file);
  const Json* sha = report.contains("provenance") ? &report["provenance"]["suite_sha256"] : nullptr;
  if (sha == nullptr || !sha->is_string() || sha->get<std::string>() != suite.sha256) {
    throw InputError(file.string(), "provenance.suite_sha256",
                     fmt::format("the report is of another suite file than {}; allowed: a "
                                 "report that ctrlbench run wrote from this suite",
                                 suite.file));
  }
  // The timings replay the runs with the gains applied here: the report's must be the same.
  const auto tuned_sha = [](const Json& provenance) {
    return provenance.is_object() ? provenance.value("sha256", Json()) : Json();
  };
  const Json report_tuned = tuned_sha(report["provenance"].value("tuned", Json()));
  const Json replayed_tuned = tuned_sha(suite.tuned_provenance);
  if (report_tuned != replayed_tuned) {
    const auto gains = [](const Json& digest) {
      return digest.is_string() ? fmt::format("the tuned file of SHA-256 {}...",
                                              printable(digest.get<std::string>().substr(0, 12)))
                                : std::string("the suite's own gains");
    };
    throw InputError(file.string(), "provenance.tuned",
                     fmt::format("the report's runs ran with {}, and these timings replay them "
                                 "with {}; allowed: the gains of the run that wrote the report "
                                 "(the same --params, or --default-gains)",
                                 gains(report_tuned), gains(replayed_tuned)));
  }
  return report;
}

/// Adds the timings to the report and writes it back atomically.
void store_in_report(const std::filesystem::path& directory, Json report,
                     const std::vector<UpdateTiming>& timings) {
  Json timing = Json::object();
  for (const auto& t : timings) timing[t.controller] = t.to_json();
  report["timing"] = timing;
  std::string text = report.dump(2);
  text += '\n';
  write_file_atomically(directory / "report.json", text);
}

/// `--controller NAME` without a suite: the paper's scenario (two-link arm, reference and
/// disturbance of Section 4, q(0) = [1, 1], dq(0) = [0.1, 0.1], 2 s), the controller with its
/// defaults.
Suite paper_scenario_suite(const std::string& controller) {
  Json document = Json::parse(R"({
    "name": "timing",
    "runs": [{"id": "paper-scenario", "disturbance": {"type": "paper"},
              "initial_state": {"q": [1.0, 1.0], "dq": [0.1, 0.1]}, "horizon": 2}]})");
  document["runs"][0]["controller"] = {{"type", controller}};
  return parse_suite(document, "--controller " + controller);
}

}  // namespace

int timing_command(const TimingCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.suite_file.empty() == options.controller.empty()) {
    fmt::print(err, "error: timing: give a suite file or --controller NAME (one of them)\n");
    return kInvalidInput;
  }
  Suite suite;
  std::vector<const RunSpec*> runs;
  // The report folder stays locked from the check of its report to the write.
  std::optional<OutputFolderLock> lock;
  Json report;
  try {
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    suite = options.controller.empty() ? load_suite(options.suite_file, suite_options)
                                       : paper_scenario_suite(options.controller);
    if (options.controller.empty()) {
      apply_tuned_gains(suite, options.gains);
    } else if (!options.gains.params_file.empty() || options.gains.default_gains ||
               !options.gains.choice.section.empty() || options.gains.choice.from_other_suite) {
      throw InputError("", "--params",
                       "tuned gains belong to a suite's runs; allowed: ctrlbench timing SUITE "
                       "--params FILE, not --controller");
    }
    runs = timed_runs(suite, options.only);
    if (!options.report_directory.empty()) {
      if (!options.controller.empty()) {
        throw InputError("", "--report",
                         "a report belongs to a suite: time the suite's runs (ctrlbench timing "
                         "SUITE --report DIR), not --controller");
      }
      require_output_folder(options.report_directory);
      lock.emplace(options.report_directory);
      report = report_of_suite(options.report_directory, suite);
    }
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  TimingOptions timing_options;
  timing_options.passes = options.passes;
  timing_options.rate_hz = options.rate_hz;
  std::vector<UpdateTiming> timings;
  for (const RunSpec* spec : runs) {
    const RunResult recorded = execute_run(*spec);
    try {
      timings.push_back(time_controller_updates(*spec, recorded, timing_options));
    } catch (const InputError& error) {
      // The options against this run's samples: --passes too many for it.
      fmt::print(err, "error: {}\n",
                 error.json_path() == "passes" ? InputError("", "--passes", error.detail()).what()
                                               : error.what());
      return kInvalidInput;
    } catch (const std::exception& error) {
      fmt::print(err, "error: {}: {}\n", spec->id, error.what());
      return kRunFailed;
    }
  }
  if (options.as_json) {
    Json all = Json::object();
    for (const auto& t : timings) all[t.controller] = t.to_json();
    fmt::print(out, "{}\n", all.dump(2));
  } else {
    print_table(timings, out);
  }
  print_warnings(timings, err);
  if (!options.report_directory.empty()) {
    try {
      store_in_report(options.report_directory, std::move(report), timings);
    } catch (const std::exception& error) {
      fmt::print(err, "error: cannot write the timings into {}: {}\n", options.report_directory,
                 error.what());
      return kRunFailed;
    }
  }
  return kSuccess;
}

/// --rate: a finite positive rate up to 1 GHz (NaN passes CLI::Range's comparisons, and an
/// infinite value made it print DBL_MAX in full).
const CLI::Validator kControlRate(
    [](const std::string& text) {
      char* end = nullptr;
      const double rate = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(rate) || rate <= 0.0 ||
          rate > 1e9) {
        return fmt::format("'{}' is not a control rate; allowed: a number of Hz, 0 < RATE <= 1e9",
                           printable_excerpt(text));
      }
      return std::string();
    },
    "0 < RATE <= 1e9");

void register_timing_command(CommandLine& line) {
  auto options = std::make_shared<TimingCommandOptions>();
  CLI::App& timing = line.add(
      "timing",
      "time each controller's update: replay a recorded run of the suite through compute() and "
      "print the latency percentiles, CV, instructions, allocations and a real-time verdict "
      "(docs/timing.md)",
      [options, &line] { return timing_command(*options, line.out, line.err); });
  timing.add_option("suite", options->suite_file, "suite JSON file");
  timing.add_option("--controller", options->controller,
                    "without a suite: this controller, with its defaults, on the paper's "
                    "scenario (two-link arm, Section 4's reference and disturbance, 2 s)");
  timing.add_option("--only", options->only,
                    "replay this run (repeatable; default: the first run of each controller)");
  timing.add_option("--passes", options->passes, "timed passes over the recorded states")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  timing
      .add_option("--rate", options->rate_hz,
                  "control rate in Hz to judge against (default: the run's control period in "
                  "sampled-data mode, else 1000)")
      ->check(kControlRate);
  timing.add_flag("--json", options->as_json, "machine-readable output");
  timing.add_option("--report", options->report_directory,
                    "add the timings to DIR/report.json (written by ctrlbench run from the "
                    "same suite) under \"timing\"");
  timing.add_flag("--allow-suite-plugins", options->allow_suite_plugins,
                  "load the plugins the suite's \"plugins\" list names");
  add_tuned_gains_options(timing, options->gains);
  line.accept_plugins(timing);
}

}  // namespace ctrlbench::cli
