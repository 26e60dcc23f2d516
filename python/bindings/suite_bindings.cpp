// Suites and runs from Python: a suite read from a file or from a dict (as JSON text), its runs
// executed in memory on threads with the GIL released, and the report that `ctrlbench run` would
// write for them, built by the same calls (results_header, run_entry, report_with_aggregates).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "core/analysis/sweep_aggregates.hpp"
#include "core/json/json_reader.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "python/bindings/bindings.hpp"
#include "python/bindings/interruptible.hpp"
#include "python/bindings/run_handle.hpp"
#include "tuning/tuning_api.hpp"

namespace py = pybind11;

namespace ctrlbench::python {

namespace {

SuiteOptions suite_options(std::size_t max_runs, bool allow_suite_plugins) {
  SuiteOptions options;
  options.max_runs = max_runs;
  options.allow_suite_plugins = allow_suite_plugins;
  return options;
}

/// As `ctrlbench run` does: a suite that names a tuned file runs with its gains, unless the
/// defaults are asked for.
std::shared_ptr<Suite> with_tuned_gains(Suite&& suite, bool default_gains) {
  auto shared = std::make_shared<Suite>(std::move(suite));
  TunedGainsSource gains;
  gains.default_gains = default_gains;
  apply_tuned_gains(*shared, gains);
  return shared;
}

/// Each run of `specs` executed, in spec order, on `jobs` threads (0: one per hardware thread);
/// runs that Ctrl-C stops come back "interrupted" and the KeyboardInterrupt is raised.
std::vector<RunResult> execute_interruptibly(const std::vector<const RunSpec*>& specs,
                                             unsigned jobs) {
  std::vector<RunResult> results(specs.size());
  call_interruptibly([&](const std::atomic<bool>& stop) {
    for_each_parallel<RunResult>(
        specs.size(), jobs == 0 ? hardware_jobs() : jobs,
        [&](std::size_t k) { return execute_run(*specs[k], &stop); },
        [&](std::size_t k, RunResult&& result) { results[k] = std::move(result); }, &stop);
  });
  return results;
}

py::tuple run_suite(const std::shared_ptr<Suite>& suite, unsigned jobs,
                    const std::vector<std::string>& only, const std::vector<std::string>& sweeps) {
  const RunSelection selection = select_runs(*suite, RunChoice{only, sweeps, "only", "sweep"}, "");
  std::vector<const RunSpec*> specs;
  specs.reserve(selection.indices.size());
  for (const std::size_t index : selection.indices) specs.push_back(&suite->runs[index]);
  std::vector<RunResult> results = execute_interruptibly(specs, jobs);

  const nlohmann::json header =
      results_header(*suite, selection.description, selection.indices.size());
  std::vector<nlohmann::json> entries;
  py::list handles;
  entries.reserve(specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) {
    auto handle = make_run_handle(*specs[k], std::move(results[k]));
    entries.push_back(handle->entry);
    handles.append(std::move(handle));
  }
  const std::string report = report_with_aggregates(header, entries).dump();
  return py::make_tuple(report, handles);
}

std::shared_ptr<RunHandle> simulate_run(const std::string& run_text, const std::string& source) {
  // The checked reader: a number past a double's range (horizon=10**400) is a SuiteError.
  const RunSpec spec = parse_run(parse_json_text(run_text, source), source);
  std::vector<RunResult> results = execute_interruptibly({&spec}, 1);
  return make_run_handle(spec, std::move(results.front()));
}

/// `folder` created and locked for a save() (held while the result lives); an earlier `file`
/// in it (the record of a `what`) is replaced only when `force`.
std::unique_ptr<OutputFolderLock> lock_for_save(const std::filesystem::path& folder,
                                                const std::string& file, const std::string& what,
                                                bool force) {
  std::filesystem::create_directories(folder);
  auto lock = std::make_unique<OutputFolderLock>(folder);
  if (!force && std::filesystem::exists(folder / file)) {
    throw InputError((folder / file).string(), "",
                     fmt::format("holds an earlier {}; allowed: save(dir, force=True) to replace "
                                 "it, or another folder",
                                 what));
  }
  return lock;
}

/// Report.save: DIR/runs/<id>.csv of each run whose CSV `ctrlbench run` writes (a sweep's only
/// when the sweep asks), then DIR/report.json, as `ctrlbench run --out DIR` writes them. The
/// folder is locked while it is written; an earlier report in it is replaced only when `force`.
void save_report(const std::string& document_text,
                 const std::vector<std::shared_ptr<RunHandle>>& handles,
                 const std::string& directory, bool force) {
  const std::filesystem::path folder(directory);
  require_output_folder(folder);
  nlohmann::json report = parse_json_text(document_text, "<report>");
  nlohmann::json& runs = report.at("runs");
  if (runs.size() != handles.size()) {
    throw InputError("", "runs",
                     fmt::format("{} entries for {} runs; allowed: the report as run() returned "
                                 "it",
                                 runs.size(), handles.size()));
  }
  const py::gil_scoped_release release;
  const auto lock = lock_for_save(folder, "report.json", "report", force);
  std::string csv;
  for (std::size_t k = 0; k < handles.size(); ++k) {
    const RunHandle& handle = *handles[k];
    if (!handle.spec.write_timeseries || !handle.result.log) continue;
    csv.clear();
    handle.result.log->append_csv(csv);
    write_timeseries(folder, handle.result.id, csv);
    runs[k]["timeseries"] = timeseries_path(handle.result.id).string();
  }
  write_report(folder, report);
}

/// The tuning `ctrlbench tune` makes of the suite's "tuning" sections, in memory: every unit
/// one after another (each candidate's training cases on `jobs` threads), through the same
/// library calls, so the same suite and seeds give the same tuned.json. Returns its text and
/// the wall times (tuning-timing.json). Ctrl-C stops the units in flight and raises
/// KeyboardInterrupt.
py::tuple tune_suite(const std::shared_ptr<Suite>& suite, unsigned jobs,
                     const std::vector<std::string>& sections,
                     const std::vector<std::string>& controllers, int replicates) {
  TuningChoice choice;
  choice.sections = sections;
  choice.controllers = controllers;
  choice.replicates = replicates;
  choice.sections_option = "sections";
  choice.controllers_option = "controllers";
  // The plan owns a copy: its cases point into its suite, which must not change meanwhile.
  const TuningPlan plan = tuning_plan_of(*suite, choice);
  TuningResults results;
  call_interruptibly([&](const std::atomic<bool>& stop) {
    TuningUnitOptions options;
    options.jobs = jobs == 0 ? hardware_jobs() : jobs;
    options.stop_requested = &stop;
    for (std::size_t u = 0; u < plan.units.size() && !stop.load(); ++u) {
      if (!results.add(plan, u, tune_unit(plan, u, options))) break;
    }
  });
  if (!results.errors.empty()) throw std::runtime_error(results.errors.front());
  return py::make_tuple(whole_tuned_document(plan, results.entries).dump(),
                        tuning_timing(plan, results.seconds).dump());
}

/// Tuning.save: the files `ctrlbench tune --out DIR` writes for a whole tuning, the folder
/// locked meanwhile; an earlier tuned.json is replaced only when `force`.
void save_tuning(const std::string& tuned_text, const std::string& timing_text,
                 const std::string& directory, bool force) {
  const std::filesystem::path folder(directory);
  require_output_folder(folder);
  const nlohmann::json tuned = tuned_document_from_text(tuned_text, "<tuning>");
  const nlohmann::json timing = parse_json_text(timing_text, "<timing>");
  const py::gil_scoped_release release;
  const auto lock = lock_for_save(folder, "tuned.json", "tuning", force);
  write_tuning_outputs(folder, tuned, timing);
}

}  // namespace

void bind_suites(py::module_& module) {
  py::class_<Suite, std::shared_ptr<Suite>>(module, "Suite")
      .def_readonly("name", &Suite::name)
      .def_readonly("description", &Suite::description)
      .def_readonly("file", &Suite::file)
      .def_readonly("sha256", &Suite::sha256)
      .def_readonly("run_hash", &Suite::run_hash)
      .def_readonly("tuned_file", &Suite::tuned_file)
      .def("ids", &Suite::ids)
      .def("__len__", [](const Suite& suite) { return suite.runs.size(); })
      .def("resolved", [](const Suite& suite, std::size_t k) {
        if (k >= suite.runs.size()) throw py::index_error("run index out of range");
        return suite.runs[k].resolved_json().dump();
      });

  module.def(
      "load_suite",
      [](const std::string& file, std::size_t max_runs, bool allow_suite_plugins,
         bool default_gains) {
        const py::gil_scoped_release release;
        return with_tuned_gains(load_suite(file, suite_options(max_runs, allow_suite_plugins)),
                                default_gains);
      },
      py::arg("file"), py::arg("max_runs"), py::arg("allow_suite_plugins"),
      py::arg("default_gains"));
  module.def(
      "parse_suite",
      [](const std::string& text, const std::string& source, std::size_t max_runs,
         bool allow_suite_plugins, bool default_gains) {
        const py::gil_scoped_release release;
        return with_tuned_gains(parse_suite(parse_json_text(text, source), source,
                                            suite_options(max_runs, allow_suite_plugins)),
                                default_gains);
      },
      py::arg("text"), py::arg("source"), py::arg("max_runs"), py::arg("allow_suite_plugins"),
      py::arg("default_gains"));
  module.attr("default_max_runs") = kDefaultMaxRuns;
  module.def("run_suite", &run_suite, py::arg("suite"), py::arg("jobs"), py::arg("only"),
             py::arg("sweeps"));
  module.def("simulate_run", &simulate_run, py::arg("run"), py::arg("source"));
  module.def("tune_suite", &tune_suite, py::arg("suite"), py::arg("jobs"), py::arg("sections"),
             py::arg("controllers"), py::arg("replicates"));
  module.def("save_tuning", &save_tuning, py::arg("tuned"), py::arg("timing"), py::arg("directory"),
             py::arg("force"));
  module.def("save_report", &save_report, py::arg("document"), py::arg("handles"),
             py::arg("directory"), py::arg("force"));
}

}  // namespace ctrlbench::python
