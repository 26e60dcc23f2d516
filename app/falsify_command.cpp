// `ctrlbench falsify SUITE`: for every falsify section of the suite, a search for the case that
// breaks each requirement of each controller, beside as many random cases; writes
// DIR/falsified.json and, when a requirement broke, DIR/counterexamples.json, a suite of the worst
// cases to replay (docs/falsification.md).
#include <algorithm>
#include <memory>
#include <optional>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "app/stop_signals.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "falsification/falsification_api.hpp"

namespace ctrlbench::cli {

namespace {

using Json = nlohmann::json;

/// One line per job: what the search found, beside the random baseline.
void print_job(const FalsifyPlan& plan, const FalsifyJob& job, const FalsifyJobResult& result,
               std::ostream& out) {
  const auto count_found = [](const std::vector<SearchOutcome>& outcomes) {
    return std::count_if(outcomes.begin(), outcomes.end(),
                         [](const SearchOutcome& o) { return o.violated(); });
  };
  const SearchOutcome* worst = result.worst();
  std::string line = fmt::format("{}: ", plan.job_name(job));
  if (worst == nullptr) {
    line += "no case ran";
  } else if (worst->worst_check().violated) {
    const RequirementCheck& check = worst->worst_check();
    line += fmt::format("VIOLATED (search {}/{}), worst margin {:.4g}{} -> {}",
                        count_found(result.searches), result.searches.size(), check.margin,
                        check.value ? fmt::format(", value {:.6g}", *check.value) : std::string(),
                        plan.counterexample_id(job));
  } else {
    long long runs = 0;
    for (const auto& outcome : result.searches)
      runs += static_cast<long long>(outcome.cases.size());
    line += fmt::format("no violation in {} runs, worst margin {:.4g}", runs,
                        worst->worst_check().margin);
  }
  if (!result.sampled.empty()) {
    line += fmt::format("; random {}/{}", count_found(result.sampled), result.sampled.size());
  }
  fmt::print(out, "{}\n", line);
}

}  // namespace

int falsify_command(const FalsifyOptions& options, std::ostream& out, std::ostream& err) {
  FalsifyPlan plan;
  try {
    SuiteOptions suite_options;
    suite_options.allow_suite_plugins = options.allow_suite_plugins;
    FalsifyChoice choice;
    choice.sections = options.sections;
    choice.controllers = options.controllers;
    choice.gains = options.gains;
    plan = load_falsify_plan(options.suite_file, suite_options, choice);
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kInvalidInput;
  }
  const std::filesystem::path dir =
      options.output_directory.empty()
          ? std::filesystem::path("results") / (plan.suite.name + "-falsify")
          : std::filesystem::path(options.output_directory);
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.outputs = {dir / "falsified.json", dir / "counterexamples.json"};
  layout.batch = "falsification";
  std::optional<BatchFolder> folder;
  if (const int guarded = guard_output_folder(
          folder, layout, options.force ? EarlierOutputs::kReplace : EarlierOutputs::kRefuse, err);
      guarded != kSuccess) {
    return guarded;
  }
  const StopOnSignals stop_on_signals;
  std::vector<FalsifyJobResult> results;
  try {
    for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
      if (StopOnSignals::requested()) {
        fmt::print(err, "error: stopped by a signal\n");
        return kInterrupted;
      }
      if (!options.quiet) fmt::print(err, "{} ...\n", plan.job_name(plan.jobs[k]));
      results.push_back(run_falsify_job(plan, k));
      if (!options.quiet) print_job(plan, plan.jobs[k], results.back(), out);
    }
  } catch (const std::exception& error) {
    fmt::print(err, "error: {}\n", error.what());
    return kRunFailed;
  }
  const Json document = falsified_document(plan, results);
  const Json counterexamples = counterexample_suite(plan, results, dir);
  write_file_atomically(dir / "falsified.json",
                        [&](std::ostream& file) { file << document.dump(1) << '\n'; });
  if (!counterexamples.is_null()) {
    write_file_atomically(dir / "counterexamples.json",
                          [&](std::ostream& file) { file << counterexamples.dump(1) << '\n'; });
  } else {
    std::error_code ignored;
    std::filesystem::remove(dir / "counterexamples.json", ignored);
  }
  if (!options.quiet) {
    fmt::print(out, "\nfalsified: {}\n", (dir / "falsified.json").string());
    if (!counterexamples.is_null()) {
      fmt::print(out, "counterexamples: {} (ctrlbench run {} --only ID)\n",
                 (dir / "counterexamples.json").string(), (dir / "counterexamples.json").string());
    }
  }
  return kSuccess;
}

void register_falsify_command(CommandLine& line) {
  auto options = std::make_shared<FalsifyOptions>();
  CLI::App& falsify = line.add(
      "falsify",
      "search each controller of a suite's \"falsify\" sections for a case that breaks its "
      "requirements, beside as many random cases (DIR/falsified.json, DIR/counterexamples.json)",
      [options, &line] { return falsify_command(*options, line.out, line.err); });
  falsify.add_option("suite", options->suite_file, "suite JSON file with a \"falsify\" section")
      ->required();
  falsify.add_option("--out", options->output_directory,
                     "output directory (default: results/<suite name>-falsify)");
  falsify.add_flag("--force", options->force, "replace an earlier DIR/falsified.json");
  falsify.add_flag("-q,--quiet", options->quiet, "print nothing but errors");
  falsify.add_flag("--allow-suite-plugins", options->allow_suite_plugins,
                   "load the plugins the suite's \"plugins\" list names");
  falsify
      .add_option("--sections", options->sections,
                  "search only these sections of an array \"falsify\" (comma-separated ids)")
      ->delimiter(',');
  falsify
      .add_option("--controllers", options->controllers,
                  "search only these controllers (comma-separated types)")
      ->delimiter(',');
  add_tuned_gains_options(falsify, options->gains);
  line.accept_plugins(falsify);
}

}  // namespace ctrlbench::cli
