// The catalogue from Python: the registered components, a controller's description, Python
// controllers registered by name, the timing of a run's controller updates, and the comparison
// tables of a report.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/metrics/metric_columns.hpp"
#include "core/params/identifier.hpp"
#include "core/run/catalogue.hpp"
#include "core/run/run_api.hpp"
#include "core/sim/trajectory_log.hpp"
#include "core/support/nearest_name.hpp"
#include "python/bindings/bindings.hpp"
#include "python/bindings/interruptible.hpp"
#include "python/bindings/nominal_model.hpp"
#include "python/bindings/python_controller.hpp"
#include "python/bindings/python_parameters.hpp"
#include "python/bindings/run_handle.hpp"
#include "reports/comparison_table.hpp"
#include "reports/controller_description.hpp"
#include "reports/paired_comparison_table.hpp"
#include "reports/report_file.hpp"
#include "reports/tuning_table.hpp"
#include "tuning/tuned_document.hpp"

namespace py = pybind11;

namespace ctrlbench::python {

namespace {

template <typename Product>
py::list entries() {
  py::list out;
  const auto& registry = Registry<Product>::instance();
  for (const std::string& name : registry.names()) {
    const auto* entry = registry.find(name);
    out.append(py::make_tuple(entry->name, entry->summary, entry->origin));
  }
  return out;
}

py::list components(const std::string& kind) {
  if (kind == "controllers") return entries<Controller>();
  if (kind == "plants") return entries<PlantBuilder>();
  if (kind == "references") return entries<ReferenceTrajectory>();
  if (kind == "disturbances") return entries<Disturbance>();
  throw py::value_error(
      fmt::format("kind '{}'; allowed: controllers, plants, references, disturbances", kind));
}

/// A table as columns of values: numbers at full precision (NaN for none), text where the
/// column is not numeric or the cell is not a number ("unsettled").
py::dict table_columns(const ComparisonTable& table) {
  py::list labels, units, numeric, cells, best;
  for (const TableColumn& column : table.columns) {
    labels.append(column.label);
    units.append(column.unit);
    numeric.append(column.numeric);
  }
  for (const auto& row : table.rows) {
    py::list values, marks;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const TableCell& cell = row[c];
      const bool number = table.columns[c].numeric && !std::isnan(cell.value);
      if (number) {
        values.append(cell.value);
      } else if (table.columns[c].numeric && (cell.text.empty() || cell.text == "-")) {
        values.append(std::numeric_limits<double>::quiet_NaN());
      } else {
        values.append(cell.text);
      }
      marks.append(cell.best);
    }
    cells.append(values);
    best.append(marks);
  }
  py::dict out;
  out["labels"] = labels;
  out["units"] = units;
  out["numeric"] = numeric;
  out["rows"] = cells;
  out["best"] = best;
  out["legend"] = table.legend;
  return out;
}

/// The table `ctrlbench table` prints.
py::dict comparison_table(const std::string& report_text, const std::string& metrics,
                          const std::string& rows_name) {
  const nlohmann::json report = parse_json_text(report_text, "<report>");
  const auto columns = parse_metric_columns(metrics, "metrics");
  TableRows rows = TableRows::kRuns;
  if (rows_name == "auto") {
    rows = automatic_table_rows(report);
  } else if (const auto named = value_named(kTableRowsNames, rows_name)) {
    rows = *named;
  } else {
    throw py::value_error(fmt::format("rows '{}'; allowed: auto, {}", rows_name,
                                      join_names(names_of(kTableRowsNames))));
  }
  py::dict out = table_columns(build_comparison_table(report, columns, rows));
  out["kind"] = name_of(kTableRowsNames, rows);
  return out;
}

/// The table `ctrlbench compare` prints: every other controller against `baseline`, per metric,
/// with the paired statistics.
py::dict paired_comparison(const std::string& report_text, const std::string& baseline,
                           const std::string& metrics, double alpha, double level,
                           std::size_t resamples, std::uint64_t seed) {
  const nlohmann::json report = parse_json_text(report_text, "<report>");
  PairedComparisonOptions options;
  options.baseline = baseline;
  options.metrics = parse_metric_columns(metrics, "metrics");
  options.alpha = alpha;
  options.level = level;
  options.resamples = resamples;
  options.seed = seed;
  std::vector<PairedComparison> comparisons;
  {
    const py::gil_scoped_release release;
    comparisons = paired_comparisons(report, options);
  }
  return table_columns(paired_comparison_table(comparisons, options));
}

/// The table `ctrlbench table tuned.json` prints for the section `section_id` (the only one
/// when empty and there is one).
py::dict tuning_table(const std::string& tuned_text, const std::string& section_id) {
  const TunedFile tuned = tuned_file_of(tuned_document_from_text(tuned_text, "<tuning>"));
  std::vector<std::string> ids;
  for (const auto& section : tuned.sections) ids.push_back(section.id);
  if (section_id.empty() && tuned.sections.size() != 1) {
    throw InputError("", "section",
                     fmt::format("the tuning has {} sections; allowed: one of {}",
                                 tuned.sections.size(), join_names(ids)));
  }
  if (const TunedSection* section =
          section_id.empty() ? &tuned.sections.front() : tuned.section(section_id)) {
    return table_columns(tuning_comparison_table(*section));
  }
  throw InputError(
      "", "section",
      fmt::format("'{}' is not a section of the tuning; allowed: {}", section_id, join_names(ids)));
}

std::string time_updates(const RunHandle& handle, int passes, int warmup_passes, double rate_hz) {
  TimingOptions options;
  options.passes = passes;
  options.warmup_passes = warmup_passes;
  options.rate_hz = rate_hz;
  UpdateTiming timing;
  {
    // Released: a Python controller's update then pays for taking the GIL, as it does in a run.
    const py::gil_scoped_release release;
    timing = time_controller_updates(handle.spec, handle.result, options);
  }
  nlohmann::json json = timing.to_json();
  json["controller"] = timing.controller;
  return json.dump();
}

}  // namespace

void bind_catalogue(py::module_& module) {
  bind_nominal_model(module);
  module.def("components", &components, py::arg("kind"));
  module.def(
      "describe", [](const std::string& name) { return controller_description(name).dump(); },
      py::arg("name"));
  module.def(
      "register_controller",
      [](const py::object& python_class, const std::string& name, const std::string& summary,
         const std::string& parameters) {
        if (const std::string problem = name_problem(name); !problem.empty()) {
          throw py::value_error(fmt::format("controller name '{}': {}", name, problem));
        }
        register_python_controller(std::make_shared<const PythonControllerType>(
            name, summary,
            parameter_schema_from_declaration(parse_json_text(parameters, "<parameters>")),
            python_class));
      },
      py::arg("python_class"), py::arg("name"), py::arg("summary"), py::arg("parameters"));
  module.def("forget_python_controllers", &forget_python_controllers);
  module.def(
      "load_plugin",
      [](const std::string& file) {
        if (work_in_flight()) {
          throw std::runtime_error("cannot load a plugin while runs are executing");
        }
        return load_plugin(file).controllers;
      },
      py::arg("file"));
  // The size limit of a time series the module reads, the one `ctrlbench html` applies.
  module.def("csv_column_groups", &TrajectoryLog::csv_column_groups, py::arg("dof"),
             py::arg("state_names"), py::arg("signal_names"));
  module.def("max_time_series_bytes", [] { return max_file_size(FileKind::kOther); });
  module.def("time_updates", &time_updates, py::arg("run"), py::arg("passes"),
             py::arg("warmup_passes"), py::arg("rate_hz"));
  module.def("comparison_table", &comparison_table, py::arg("report"), py::arg("metrics"),
             py::arg("rows"));
  module.def("paired_comparison", &paired_comparison, py::arg("report"), py::arg("baseline"),
             py::arg("metrics"), py::arg("alpha"), py::arg("level"), py::arg("resamples"),
             py::arg("seed"));
  module.def("tuning_table", &tuning_table, py::arg("tuned"), py::arg("section"));
  module.def("paired_comparison_defaults", [] {
    const PairedComparisonOptions defaults;
    py::dict out;
    out["alpha"] = defaults.alpha;
    out["level"] = defaults.level;
    out["resamples"] = defaults.resamples;
    out["seed"] = defaults.seed;
    return out;
  });
  module.def("default_metrics", &default_metric_list);
  module.def("metric_declarations", [] {
    py::list out;
    for (const MetricDeclaration& metric : metric_declarations()) {
      out.append(py::make_tuple(metric.name, metric.unit, metric.definition,
                                direction_name(metric.direction)));
    }
    return out;
  });
  module.def(
      "read_report",
      [](const std::string& file) {
        const py::gil_scoped_release release;
        return load_report(file).dump();
      },
      py::arg("file"));
}

}  // namespace ctrlbench::python
