#include "core/report/report_writer.hpp"

#include <ostream>

#include "core/diagnostics/allocation_counter.hpp"
#include "core/files/text_file.hpp"
#include "core/math/math_kernels.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/report/build_info.hpp"
#include "core/report/results_log.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

Json provenance(const Suite& suite) {
  // Every loaded plugin, by content: the report then names the exact controller code it ran.
  // Files are named without their directory, and the suite by its name alone, so the same suite
  // and plugins give the same bytes however their paths were typed; the SHA-256 says which
  // file it was.
  Json plugins = Json::array();
  for (const LoadedPlugin& plugin : loaded_plugins()) {
    plugins.push_back({{"file", plugin.file.filename().string()},
                       {"sha256", plugin.sha256},
                       {"controllers", plugin.controllers},
                       {"build_type", plugin.build_type},
                       {"build_flags", plugin.build_flags},
                       {"optimized", plugin.optimized}});
  }
  return {{"ctrlbench_version", build_info::version()},
          {"git_commit", build_info::git_commit()},
          {"compiler", build_info::compiler()},
          {"build_type", build_info::build_type()},
          {"build_flags", build_info::cxx_flags()},
          {"eigen_version", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                std::to_string(EIGEN_MINOR_VERSION)},
          // The kernels round differently: the bytes of the numbers depend on them
          // (docs/reproducibility.md), so the report says which ran.
          {"math_kernels", math_kernels::description()},
          {"suite_file", std::filesystem::path(suite.file).filename().string()},
          {"suite_sha256", suite.sha256},
          {"plugins", plugins},
          {"tuned", suite.tuned_provenance}};
}

namespace {

/// One line per declared metric (core/metrics/metric_declarations.hpp).
Json metric_definitions() {
  Json definitions = Json::object();
  for (const MetricDeclaration& metric : metric_declarations()) {
    definitions[metric.name] = metric.definition;
  }
  return definitions;
}

Json outcome_json(const RunResult& result) {
  if (result.status != RunStatus::kDiverged && result.status != RunStatus::kTimeout) {
    return nullptr;
  }
  return {{"time", result.outcome.end_time},
          {"reason", result.outcome.reason},
          {"last_finite_state", result.outcome.last_finite_state}};
}

Json bound_entry(const Json& run) {
  const Json bound = run.at("controller").value("declared_bound", Json());
  return {{"runs", 0},
          {"bound_kind", bound.is_object() ? bound.value("kind", "none") : "none"},
          {"declared_bound", bound.is_object() ? bound.value("seconds", Json()) : Json()},
          {"finished", 0},
          {"respected", 0},
          {"violations", 0},
          {"unsettled", 0},
          {"undecided", 0},
          {"worst_ratio", nullptr},
          {"worst_run", nullptr}};
}

/// Per controller: how its runs compare with its declared bound (band of the first settling
/// entry). Unsettled runs are counted apart (and as violations), undecided ones (not settled
/// when a horizon shorter than the bound ended) apart from both; a ratio is measured / declared.
Json bound_summary(const std::vector<Json>& entries) {
  Json summary = Json::object();
  const auto increment = [](Json& counter) { counter = counter.get<long long>() + 1; };
  for (const Json& run : entries) {
    // Entries read back from a results file have the shape core/report/report_shape.hpp checks, in
    // which the controller type and the bound check may be absent.
    const std::string type = run.at("controller").value("type", "?");
    if (!summary.contains(type)) summary[type] = bound_entry(run);
    Json& entry = summary[type];
    increment(entry["runs"]);
    if (run.at("status") != "ok") continue;
    increment(entry["finished"]);
    if (!run.at("metrics").is_object() || !run.at("metrics").contains("bound_check")) continue;
    const Json& check = run.at("metrics").at("bound_check");
    // Not settled by a horizon that ends before the bound: neither a violation nor unsettled.
    if (check.value("verdict", Json()) == "undecided") {
      increment(entry["undecided"]);
      continue;
    }
    if (check.at("settling_time").is_null()) increment(entry["unsettled"]);
    if (check.at("respected").is_null()) continue;
    increment(entry[check.at("respected").get<bool>() ? "respected" : "violations"]);
    const Json& ratio = check.at("ratio");
    if (!ratio.is_null() && (entry["worst_ratio"].is_null() ||
                             ratio.get<double>() > entry["worst_ratio"].get<double>())) {
      entry["worst_ratio"] = ratio;
      entry["worst_run"] = run.at("id");
    }
  }
  return summary;
}

}  // namespace

Json run_entry(const RunSpec& spec, const RunResult& r, bool with_timeseries) {
  Json run = spec.resolved_json();
  run["status"] = status_name(r.status);
  run["diverged"] = r.status == RunStatus::kDiverged ? outcome_json(r) : Json();
  run["timeout"] = r.status == RunStatus::kTimeout ? outcome_json(r) : Json();
  run["error"] = r.status == RunStatus::kError ? Json(r.error) : Json();
  run["controller"]["derived_gains"] = r.derived_gains;
  run["controller"]["declared_bound"] = r.declared_bound;
  run["controller"]["state_names"] = r.state_names;
  run["controller"]["signal_names"] = r.signal_names;
  run["metrics"] = r.metrics;
  run["statistics"] = {{"rhs_evaluations", r.outcome.rhs_evaluations},
                       {"integrator_steps", r.outcome.integrator_steps},
                       {"control_updates", r.outcome.control_updates},
                       {"log_samples", r.log ? r.log->size() : 0},
                       {"controller_allocations",
                        allocations_counted() ? Json(r.outcome.controller_allocations) : Json()}};
  run["timeseries"] = with_timeseries && r.log ? Json(timeseries_path(r.id).string()) : Json();
  return run;
}

Json results_header(const Suite& suite, const Json& selection, std::size_t selected_count) {
  Json sweeps = Json::array();
  for (const auto& sweep : suite.sweeps) sweeps.push_back(sweep.summary_json());
  return {{"schema", kResultsSchema},
          {"schema_version", kResultsSchemaVersion},
          {"run_hash", suite.run_hash},
          {"provenance", provenance(suite)},
          {"suite",
           {{"name", suite.name},
            {"description", suite.description},
            {"run_count", suite.runs.size()}}},
          {"sweeps", sweeps},
          {"selection", selection},
          {"selected_count", selected_count}};
}

Json build_report(const Json& header, const std::vector<Json>& entries) {
  Json report = {{"schema", kReportSchema},
                 {"schema_version", kReportSchemaVersion},
                 {"provenance", header.at("provenance")},
                 {"suite", header.at("suite")},
                 {"metric_definitions", metric_definitions()},
                 {"bound_summary", bound_summary(entries)},
                 {"runs", entries}};
  report["suite"]["run_hash"] = header.at("run_hash");
  if (!header.at("sweeps").empty()) report["sweeps"] = header.at("sweeps");
  return report;
}

std::filesystem::path timeseries_path(const std::string& run_id) {
  return std::filesystem::path("runs") / (run_id + ".csv");
}

void write_timeseries(const std::filesystem::path& directory, const std::string& run_id,
                      std::string_view csv) {
  std::filesystem::create_directories(directory / "runs");
  write_file_atomically(directory / timeseries_path(run_id), csv);
}

void write_report(const std::filesystem::path& directory, const Json& report) {
  std::filesystem::create_directories(directory);
  std::string text = report.dump(2);
  text += '\n';
  write_file_atomically(directory / "report.json", text);
}

}  // namespace ctrlbench
