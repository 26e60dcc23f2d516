// The parts of the ctrlbench._ctrlbench extension module, each binding one concept of the
// library API (core/run/run_api.hpp); module.cpp puts them together. JSON crosses the boundary as
// text, which Python's json module and nlohmann-json both read back to the same doubles, so a
// metric in Python is bit for bit the one in report.json.
#pragma once

#include <pybind11/pybind11.h>

namespace ctrlbench::python {

/// Suite, load_suite, parse_suite, run_suite, simulate_run, tune_suite, save_report,
/// save_tuning: suites, runs and tunings (suite_bindings.cpp).
void bind_suites(pybind11::module_& module);

/// RunHandle: a finished run, its time series as NumPy arrays over the run's own memory
/// (run_handle.cpp).
void bind_run_handle(pybind11::module_& module);

/// controllers, describe, register_controller, time_updates, comparison_table,
/// paired_comparison, tuning_table, read_report: the catalogue, Python controllers and the
/// tables of reports and tunings (catalogue_bindings.cpp).
void bind_catalogue(pybind11::module_& module);

}  // namespace ctrlbench::python
