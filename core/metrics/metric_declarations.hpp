// The metrics of a run, each declared once: its name (the key in a run's "metrics" object of
// report.json), its unit, its definition text (the report's metric_definitions), which way is
// better, how it is computed from the run's log, and the table columns that read it. The report,
// compute_run_metrics, the table columns (core/metrics/metric_columns.hpp), `ctrlbench diff` and
// docs/metrics.md (checked by tests/core/metrics/test_metric_declarations.cpp) all follow this
// one table; docs/metrics.md, "Adding a metric", says what a new metric needs.
//
// Code that optimises or compares a metric (a tuner, the Python bindings) names a column once,
// resolves it, and reads one number per run:
//
//   const MetricColumn objective = metric_column("settling_time@0.01", "objective");
//   const MetricValue v = objective.read(result.metrics);  // per run
//   // objective.direction, objective.unit: which way is better, and in what unit
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json/json_shape.hpp"
#include "core/metrics/run_metrics.hpp"

namespace ctrlbench {

/// One run's value in a table column: a number, "unsettled" (a settling time whose run never
/// settled: worse than any number), or missing (the run has no such metric).
struct MetricValue {
  enum class Kind { kValue, kUnsettled, kMissing };
  Kind kind = Kind::kMissing;
  double value = 0.0;

  static MetricValue of(double v) { return {Kind::kValue, v}; }
  static MetricValue unsettled() { return {Kind::kUnsettled, 0.0}; }
  static MetricValue missing() { return {}; }

  /// The number, or nullopt when unsettled or missing.
  std::optional<double> number() const {
    return kind == Kind::kValue ? std::optional<double>(value) : std::nullopt;
  }
};

/// Which way a metric is better. Every metric declared today is better when lower.
enum class MetricDirection { kLowerIsBetter, kHigherIsBetter };

/// "lower" or "higher": how docs/metrics.md writes a direction.
std::string direction_name(MetricDirection direction);

/// The signals of one run as the metrics read them, taken from its log once.
struct MetricInput {
  MetricInput(const TrajectoryLog& log, const MetricSettings& settings);

  const TrajectoryLog& log;
  const MetricSettings& settings;
  const std::vector<double>& t;  ///< s, the logged grid
  TrajectoryLog::RowMatrix e;    ///< e = q - qd, one row per sample
  TrajectoryLog::RowMatrix u;    ///< applied torque
  TrajectoryLog::RowMatrix dq;   ///< joint velocity
  Eigen::Index dof;              ///< joints
  double duration;               ///< T = t_end - t_0
};

/// A table column that reads a metric: one number per run.
struct MetricColumnDeclaration {
  /// As written in --metrics: "peak_torque"; a parameterised column gives its stem here,
  /// "settling_time", and is written "settling_time@0.01".
  std::string name = {};
  std::string parameter = {};  ///< "" or the parameter's placeholder: "BAND"
  /// Column title without unit: "peak |u|"; a parameterised column gives the stem, "Ts", and is
  /// titled "Ts@0.01".
  std::string label = {};
  std::optional<std::string> unit = {};  ///< nullopt: the metric's unit
  bool is_settling_time = false;  ///< the value can be "unsettled"; tables count settled runs
  bool shown_by_default = false;  ///< in the default --metrics list of `table` and `diff`
  /// Its value on the first samples of a run is never above its value on the whole run: a peak,
  /// or an integral of a signal >= 0. Tuning may then end a run early on it (docs/tuning.md).
  bool grows_with_time = false;
  /// A parameterised column: the parameter of the default list and of messages' examples.
  std::string default_parameter = {};
  /// The run's number from its metric's JSON value (null when the run has none); `parameter` is
  /// the column's parameter (0 if none).
  MetricValue (*read)(const nlohmann::json& value, double parameter) = nullptr;
};

struct MetricDeclaration {
  std::string name;        ///< the key in a run's "metrics" object: "peak_torque"
  std::string unit;        ///< of its values: "N m" ("" for none)
  std::string definition;  ///< the text of the report's metric_definitions
  MetricDirection direction = MetricDirection::kLowerIsBetter;
  /// Its JSON value in a run's "metrics" object. Called after the run, never in the control loop.
  nlohmann::json (*compute)(const MetricInput& run);
  /// The shape of that value as the readers of a report rely on it (the members a table, a
  /// diff or a figure reads): a report's check derives its "metrics" member from these
  /// (core/report/report_shape.hpp).
  JsonShape (*shape)();
  std::vector<MetricColumnDeclaration> columns;  ///< none: no table shows it
  /// Its value has "per_joint", one number per joint, which a tuning budget may bound joint by
  /// joint (tuning/tuning_definition.hpp).
  bool per_joint = false;
};

/// Every metric, in the order tables list their columns.
const std::vector<MetricDeclaration>& metric_declarations();

/// The metric whose report key is `name`, or nullptr.
const MetricDeclaration* find_metric(const std::string& name);

/// A column resolved from its name: what a table, `diff` or a tuner reads per run.
struct MetricColumn {
  std::string name;    ///< as written: "settling_time@0.01"
  std::string metric;  ///< the report key it reads: "settling_time"
  std::string label;   ///< column title without unit: "Ts@0.01"
  std::string unit;    ///< "s", "rad", "N m", ... ("" for none)
  MetricDirection direction = MetricDirection::kLowerIsBetter;
  bool is_settling_time = false;
  bool grows_with_time = false;                                    ///< see MetricColumnDeclaration
  bool per_joint = false;                                          ///< see MetricDeclaration
  std::function<MetricValue(const nlohmann::json& metrics)> read;  ///< from run["metrics"]
  /// Its metric's JSON value (MetricDeclaration::compute).
  nlohmann::json (*compute)(const MetricInput& run) = nullptr;

  /// The value on `run`, which may be the log of a run still going (tuning's early stop).
  MetricValue of(const MetricInput& run) const;
};

/// \brief The column `name` names: "itae", "settling_time@0.01". Throws InputError at `where` (an
/// option such as "--metrics", or a JSON path) for an unknown name, with a suggestion and the
/// known names, or for a malformed parameter.
MetricColumn metric_column(const std::string& name, const std::string& where);

/// \brief The column that bounds each joint by its own limit: it reads max_i value_i / limit_i
/// of `column`'s per-joint values (missing when a run has none, or another number of joints),
/// the fraction of its limit the most loaded joint reached; its label gains " / limit" and it
/// has no unit. The name stays `column`'s, as a suite wrote it. `column` must be per joint.
MetricColumn per_joint_fraction_column(MetricColumn column, const std::vector<double>& limits);

/// The column `name` names, or nullopt for an unknown name or a malformed parameter.
std::optional<MetricColumn> find_metric_column(const std::string& name);

/// \brief The value of column `name` in a run's "metrics" object (a null object: missing).
/// Resolves the name on each call: to read many runs, resolve it once with metric_column.
/// Throws InputError for a name metric_column refuses.
MetricValue read_metric(const std::string& name, const nlohmann::json& metrics);

/// The columns tables show by default: "settling_time@0.01", "rms_error_steady", ...
std::vector<std::string> default_metric_column_names();

/// The column names metric_column accepts, a parameterised one with its placeholder:
/// "settling_time@BAND", "rms_error", ...
std::vector<std::string> metric_column_names();

}  // namespace ctrlbench
