#include "core/metrics/metric_declarations.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/metrics/signal_metrics.hpp"
#include "core/support/nearest_name.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;
using RowMatrix = TrajectoryLog::RowMatrix;

// ---------------------------------------------------------------------------------------------
// Computation: one function per metric, from the run's signals to its JSON value.

std::vector<double> column(const RowMatrix& m, Eigen::Index c, std::size_t first = 0) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(m.rows()) - first);
  for (auto k = static_cast<Eigen::Index>(first); k < m.rows(); ++k) out.push_back(m(k, c));
  return out;
}

Json nullable(const std::optional<double>& v) { return v ? Json(*v) : Json(); }

/// e_i^2 at every sample.
std::vector<double> squared_error(const MetricInput& run, Eigen::Index i) {
  std::vector<double> e2 = column(run.e, i);
  for (double& v : e2) v *= v;
  return e2;
}

/// integral u_i^2 dt.
double joint_torque_energy(const MetricInput& run, Eigen::Index i) {
  std::vector<double> u2 = column(run.u, i);
  for (double& v : u2) v *= v;
  return trapezoid(run.t, u2);
}

/// max |u_i| over the run, read in place: a tuning forms it for every case of every
/// evaluation, and a copy of the column costs more than the maximum.
double joint_peak_torque(const MetricInput& run, Eigen::Index i) {
  double peak = 0.0;
  for (Eigen::Index k = 0; k < run.u.rows(); ++k) peak = std::max(peak, std::abs(run.u(k, i)));
  return peak;
}

/// ||e(t_k)||_1 at every sample.
std::vector<double> error_one_norm(const MetricInput& run) {
  std::vector<double> abs_sum(run.t.size());
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    abs_sum[k] = run.e.row(static_cast<Eigen::Index>(k)).cwiseAbs().sum();
  }
  return abs_sum;
}

Json settling_entry(const MetricInput& run, double band) {
  const std::vector<double>& t = run.t;
  const std::optional<double>& bound = run.settings.declared_bound;
  Json per_joint = Json::array();
  Json settled = Json::array();
  double latest = 0.0;
  bool all_settled = true;
  for (Eigen::Index i = 0; i < run.e.cols(); ++i) {
    const auto ts = settling_time_last_exit(t, column(run.e, i), band);
    per_joint.push_back(nullable(ts));
    settled.push_back(ts.has_value());
    all_settled = all_settled && ts.has_value();
    if (ts) latest = std::max(latest, *ts);
  }

  std::vector<double> norm_inf(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    norm_inf[k] = run.e.row(static_cast<Eigen::Index>(k)).cwiseAbs().maxCoeff();
  }
  Json entry = {
      {"band", band},           {"rule", "last-exit"},
      {"per_joint", per_joint}, {"max", all_settled ? Json(latest) : Json()},
      {"settled", settled},     {"norm_inf", nullable(settling_time_last_exit(t, norm_inf, band))}};
  if (bound) entry["within_declared_bound"] = all_settled && latest <= *bound;
  return entry;
}

Json settling_time(const MetricInput& run) {
  Json settling = Json::array();
  for (double band : run.settings.settling_bands) settling.push_back(settling_entry(run, band));
  return settling;
}

/// The steady window [t_ss, T_end]: from the first sample at or after t_ss. `has_samples` is
/// false when fewer than two samples fall in it.
struct SteadyWindow {
  std::size_t first = 0;
  bool has_samples = false;
  std::vector<double> t;
  Json json;  ///< [start, end] or null
};

SteadyWindow steady_window(const MetricInput& run) {
  const std::vector<double>& t = run.t;
  SteadyWindow window;
  window.first = static_cast<std::size_t>(
      std::lower_bound(t.begin(), t.end(), run.settings.steady_window_start - 1e-12) - t.begin());
  window.has_samples = window.first + 1 < t.size();
  window.t.assign(t.begin() + static_cast<std::ptrdiff_t>(std::min(window.first, t.size())),
                  t.end());
  window.json = window.has_samples ? Json::array({window.t.front(), window.t.back()}) : Json();
  return window;
}

Json rms_error(const MetricInput& run) {
  Json rms = Json::array();
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    rms.push_back(std::sqrt(trapezoid(run.t, squared_error(run, i)) / run.duration));
  }
  return {{"per_joint", rms}};
}

Json rms_error_steady(const MetricInput& run) {
  const SteadyWindow window = steady_window(run);
  Json rms = Json::array();
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    if (!window.has_samples) {
      rms.push_back(nullptr);
      continue;
    }
    const std::vector<double> e2 = squared_error(run, i);
    const std::vector<double> e2s(e2.begin() + static_cast<std::ptrdiff_t>(window.first), e2.end());
    rms.push_back(std::sqrt(trapezoid(window.t, e2s) / (window.t.back() - window.t.front())));
  }
  return {{"window", window.json},
          {"window_start_from", run.settings.steady_window_source},
          {"per_joint", rms}};
}

Json max_abs_error_steady(const MetricInput& run) {
  const SteadyWindow window = steady_window(run);
  Json max_steady = Json::array();
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    if (!window.has_samples) {
      max_steady.push_back(nullptr);
      continue;
    }
    double peak = 0.0;
    for (double v : column(run.e, i, window.first)) peak = std::max(peak, std::abs(v));
    max_steady.push_back(peak);
  }
  return {{"window", window.json}, {"per_joint", max_steady}};
}

Json peak_torque(const MetricInput& run) {
  Json peak = Json::array();
  double peak_max = 0.0;
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    const double pi = joint_peak_torque(run, i);
    peak.push_back(pi);
    peak_max = std::max(peak_max, pi);
  }
  return {{"max", peak_max}, {"per_joint", peak}};
}

Json rms_torque(const MetricInput& run) {
  Json rms = Json::array();
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    rms.push_back(std::sqrt(joint_torque_energy(run, i) / run.duration));
  }
  return {{"per_joint", rms}};
}

Json torque_energy(const MetricInput& run) {
  Json energy = Json::array();
  double total = 0.0;
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    const double ei = joint_torque_energy(run, i);
    energy.push_back(ei);
    total += ei;
  }
  return {{"total", total}, {"per_joint", energy}};
}

Json total_variation_of_torque(const MetricInput& run) {
  Json tv = Json::array();
  double total = 0.0;
  for (Eigen::Index i = 0; i < run.dof; ++i) {
    const double tvi = total_variation(column(run.u, i));
    tv.push_back(tvi);
    total += tvi;
  }
  return {{"total", total}, {"per_second", total / run.duration}, {"per_joint", tv}};
}

Json iae(const MetricInput& run) { return trapezoid(run.t, error_one_norm(run)); }

Json ise(const MetricInput& run) {
  std::vector<double> sq_sum(run.t.size());
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    sq_sum[k] = run.e.row(static_cast<Eigen::Index>(k)).squaredNorm();
  }
  return trapezoid(run.t, sq_sum);
}

Json itae(const MetricInput& run) {
  std::vector<double> t_abs_sum = error_one_norm(run);
  for (std::size_t k = 0; k < run.t.size(); ++k) t_abs_sum[k] = run.t[k] * t_abs_sum[k];
  return trapezoid(run.t, t_abs_sum);
}

Json mechanical_work(const MetricInput& run) {
  std::vector<double> power(run.t.size());
  for (std::size_t k = 0; k < run.t.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    power[k] = std::abs(run.u.row(r).dot(run.dq.row(r)));
  }
  return trapezoid(run.t, power);
}

Json initial_error(const MetricInput& run) {
  const auto e0 = run.e.row(0);
  return {{"norm", e0.norm()}, {"per_joint", std::vector<double>(e0.data(), e0.data() + run.dof)}};
}

/// Measured settling time (first band) against the declared bound: ratio and verdict. A run
/// that has not settled when its horizon ends before the bound is undecided: it may still
/// settle in time, so it is neither respected nor a violation (docs/metrics.md).
Json bound_check(const MetricInput& run) {
  const std::optional<double>& bound = run.settings.declared_bound;
  const Json settling = settling_entry(run, run.settings.settling_bands.at(0));
  const Json& measured = settling.at("max");
  Json check = {{"band", settling.at("band")},
                {"settling_time", measured},
                {"declared_bound", bound ? Json(*bound) : Json()}};
  if (!bound) {
    check["ratio"] = nullptr;
    check["respected"] = nullptr;
    check["verdict"] = nullptr;
  } else if (measured.is_null() && run.t.back() < *bound) {
    check["ratio"] = nullptr;
    check["respected"] = nullptr;
    check["verdict"] = "undecided";
  } else {
    check["ratio"] = measured.is_null() ? Json() : Json(measured.get<double>() / *bound);
    const bool respected = !measured.is_null() && measured.get<double>() <= *bound;
    check["respected"] = respected;
    check["verdict"] = respected ? "respected" : measured.is_null() ? "unsettled" : "violated";
  }
  return check;
}

/// Time at the actuator limit (zero-order hold: sample k holds over [t_k, t_k+1)), the number
/// of samples with any joint at its limit, and the largest commanded excess.
Json saturation(const MetricInput& run) {
  const std::vector<double>& limit = run.settings.torque_limit;
  if (limit.empty()) return nullptr;
  const auto& t = run.t;
  const auto u_cmd = run.log.commanded_torque();
  const Eigen::Index n = run.dof;
  std::vector<double> time_at_limit(static_cast<std::size_t>(n), 0.0);
  std::vector<double> excess(static_cast<std::size_t>(n), 0.0);
  long long saturated_samples = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    bool any = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(i);
      const double over = std::abs(u_cmd(static_cast<Eigen::Index>(k), i)) - limit[j];
      if (over <= 0.0) continue;
      any = true;
      excess[j] = std::max(excess[j], over);
      if (k + 1 < t.size()) time_at_limit[j] += t[k + 1] - t[k];
    }
    saturated_samples += any ? 1 : 0;
  }
  std::vector<double> fraction(time_at_limit);
  for (double& f : fraction) f /= run.duration;
  return {{"limit", limit},
          {"time_at_limit", time_at_limit},
          {"fraction_at_limit", fraction},
          {"saturated_samples", saturated_samples},
          {"largest_excess", excess}};
}

// ---------------------------------------------------------------------------------------------
// Reading: how a table column gets one number per run from its metric's JSON value (null when
// the run has none).

/// The largest entry of value[field] (per_joint by default).
MetricValue worst_joint_of(const Json& value, const char* field) {
  if (!value.is_object()) return MetricValue::missing();
  const Json& list = value.value(field, Json());
  if (!list.is_array() || list.empty()) return MetricValue::missing();
  double worst = -1e300;
  for (const auto& v : list) {
    if (!v.is_number()) return MetricValue::missing();
    worst = std::max(worst, v.get<double>());
  }
  return MetricValue::of(worst);
}

MetricValue worst_joint(const Json& value, double) { return worst_joint_of(value, "per_joint"); }

MetricValue number(const Json& value, double) {
  return value.is_number() ? MetricValue::of(value.get<double>()) : MetricValue::missing();
}

MetricValue max_member(const Json& value, double) {
  return value.is_object() ? number(value.value("max", Json()), 0.0) : MetricValue::missing();
}

MetricValue total_member(const Json& value, double) {
  return value.is_object() ? number(value.value("total", Json()), 0.0) : MetricValue::missing();
}

/// The `max` of the settling entry for `band`: unsettled when it is null.
MetricValue settling_time_at(const Json& value, double band) {
  if (!value.is_array()) return MetricValue::missing();
  for (const auto& entry : value) {
    if (entry.at("band").get<double>() != band) continue;
    const Json& max = entry.at("max");
    return max.is_null() ? MetricValue::unsettled() : MetricValue::of(max.get<double>());
  }
  return MetricValue::missing();
}

/// A run without an actuator limit never spends time at it.
MetricValue fraction_at_limit(const Json& value, double) {
  return value.is_object() ? worst_joint_of(value, "fraction_at_limit") : MetricValue::of(0.0);
}

// ---------------------------------------------------------------------------------------------
// The shapes of the values, as readers rely on them. A per-joint list has null where a value
// does not exist (a joint that never settles, a steady window the run never reached); a scalar
// is null for NaN.

using S = JsonShape;

S per_joint_list() { return S::array_of(S::number().or_null()); }
S scalar_shape() { return S::number().or_null(); }
S per_joint_shape() { return S::object({optional_member("per_joint", per_joint_list())}); }
S settling_time_shape() {
  return S::array_of(
      S::object({required_member("band", S::number()), required_member("max", scalar_shape()),
                 optional_member("per_joint", per_joint_list())}));
}
S max_shape() {
  return S::object(
      {optional_member("max", scalar_shape()), optional_member("per_joint", per_joint_list())});
}
S total_shape() {
  return S::object(
      {optional_member("total", scalar_shape()), optional_member("per_joint", per_joint_list())});
}
S initial_error_shape() {
  return S::object(
      {required_member("norm", scalar_shape()), optional_member("per_joint", per_joint_list())});
}
S bound_check_shape() {
  return S::object({required_member("settling_time", scalar_shape()),
                    required_member("respected", S::boolean().or_null()),
                    optional_member("verdict", S::string().or_null()),
                    required_member("ratio", scalar_shape())});
}
/// Null without an actuator limit.
S saturation_shape() {
  return S::object({optional_member("fraction_at_limit", per_joint_list())}).or_null();
}

// ---------------------------------------------------------------------------------------------
// The declarations. The definition texts are the report's metric_definitions, word for word.

std::vector<MetricDeclaration> declare_metrics() {
  constexpr auto lower = MetricDirection::kLowerIsBetter;
  std::vector<MetricDeclaration> metrics = {
      {"settling_time",
       "s",
       "last exit: time of the first logged sample after the last sample with |e_i| > band; "
       "null when still outside at the last sample; 'max' is over joints (null if any joint is "
       "unsettled); 'norm_inf' applies the rule to max_i |e_i|. Resolution: one log period.",
       lower,
       settling_time,
       settling_time_shape,
       {{.parameter = "BAND",
         .label = "Ts",
         .is_settling_time = true,
         .shown_by_default = true,
         .default_parameter = "0.01",
         .read = settling_time_at}}},
      {"rms_error",
       "rad",
       "sqrt((1/T) integral e_i^2 dt) by the trapezoid rule on the logged samples [rad]",
       lower,
       rms_error,
       per_joint_shape,
       {{.label = "RMS e, worst joint", .read = worst_joint}},
       /*per_joint=*/true},
      {"rms_error_steady",
       "rad",
       "the same over the steady window [t_ss, T_end] [rad]",
       lower,
       rms_error_steady,
       per_joint_shape,
       {{.label = "steady RMS e, worst joint", .shown_by_default = true, .read = worst_joint}},
       /*per_joint=*/true},
      {"max_abs_error_steady",
       "rad",
       "max |e_i| over the steady window [rad]",
       lower,
       max_abs_error_steady,
       per_joint_shape,
       {{.label = "steady max |e|", .read = worst_joint}},
       /*per_joint=*/true},
      {"peak_torque",
       "N m",
       "max |u_i| over the run [N m]",
       lower,
       peak_torque,
       max_shape,
       {{.label = "peak |u|",
         .shown_by_default = true,
         .grows_with_time = true,
         .read = max_member}},
       /*per_joint=*/true},
      {"rms_torque",
       "N m",
       "sqrt((1/T) integral u_i^2 dt) [N m]",
       lower,
       rms_torque,
       per_joint_shape,
       {{.label = "RMS u, worst joint", .read = worst_joint}},
       /*per_joint=*/true},
      {"torque_energy",
       "N^2 m^2 s",
       "integral u^T u dt, per joint and total [N^2 m^2 s]",
       lower,
       torque_energy,
       total_shape,
       {{.label = "torque energy",
         .shown_by_default = true,
         .grows_with_time = true,
         .read = total_member}},
       /*per_joint=*/true},
      {"total_variation",
       "N m",
       "sum_k |u_i(k+1) - u_i(k)| on the logged samples [N m]; per_second = total / T",
       lower,
       total_variation_of_torque,
       total_shape,
       {{.label = "total variation of u", .grows_with_time = true, .read = total_member}},
       /*per_joint=*/true},
      {"iae",
       "rad s",
       "integral ||e||_1 dt [rad s]",
       lower,
       iae,
       scalar_shape,
       {{.label = "IAE", .grows_with_time = true, .read = number}}},
      {"ise",
       "rad^2 s",
       "integral ||e||_2^2 dt [rad^2 s]",
       lower,
       ise,
       scalar_shape,
       {{.label = "ISE", .grows_with_time = true, .read = number}}},
      {"itae",
       "rad s^2",
       "integral t ||e||_1 dt [rad s^2]",
       lower,
       itae,
       scalar_shape,
       {{.label = "ITAE", .grows_with_time = true, .read = number}}},
      {"mechanical_work",
       "J",
       "integral |u^T dq| dt [J]",
       lower,
       mechanical_work,
       scalar_shape,
       {{.label = "mechanical work", .grows_with_time = true, .read = number}}},
      {"initial_error",
       "rad",
       "e(0) = q(0) - qd(0): norm and per joint [rad]",
       lower,
       initial_error,
       initial_error_shape,
       {}},
      {"bound_check",
       "s",
       "settling time of the first band against the controller's declared bound: ratio = "
       "measured / declared; respected = settled and measured <= declared",
       lower,
       bound_check,
       bound_check_shape,
       {}},
      {"saturation",
       "N m",
       "with an actuator limit: time the commanded |u_i| exceeds it (zero-order hold), its "
       "fraction of the run, samples with any joint at the limit, largest excess [N m]; effort "
       "metrics use the applied torque",
       lower,
       saturation,
       saturation_shape,
       {{.name = "fraction_at_limit",
         .label = "time at the torque limit, worst joint",
         .unit = "",
         .read = fraction_at_limit}}},
  };
  // A column without a name of its own is named as its metric.
  for (MetricDeclaration& metric : metrics) {
    for (MetricColumnDeclaration& c : metric.columns) {
      if (c.name.empty()) c.name = metric.name;
    }
  }
  return metrics;
}

// ---------------------------------------------------------------------------------------------
// Resolving a column name.

std::string written_name(const MetricColumnDeclaration& c) {
  return c.parameter.empty() ? c.name : c.name + "@" + c.parameter;
}

MetricColumn resolved(const MetricDeclaration& metric, const MetricColumnDeclaration& c,
                      const std::string& name, std::string label, double parameter) {
  return {name,
          metric.name,
          std::move(label),
          c.unit.value_or(metric.unit),
          metric.direction,
          c.is_settling_time,
          c.grows_with_time,
          metric.per_joint,
          [read = c.read, key = metric.name, parameter](const Json& metrics) {
            const Json absent;
            return read(metrics.contains(key) ? metrics.at(key) : absent, parameter);
          },
          metric.compute};
}

/// A parameter is a number > 0 written in full ("0.01", "1e-3").
std::optional<double> parameter_value(const std::string& text) {
  double value = 0.0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !(value > 0.0)) return std::nullopt;
  return value;
}

/// The column `name` names; nullopt when no column has its name or stem. `malformed` is set for
/// a parameterised column whose parameter is not a number > 0.
std::optional<MetricColumn> resolve(const std::string& name,
                                    const MetricColumnDeclaration** malformed) {
  for (const MetricDeclaration& metric : metric_declarations()) {
    for (const MetricColumnDeclaration& c : metric.columns) {
      if (c.parameter.empty()) {
        if (name == c.name) return resolved(metric, c, name, c.label, 0.0);
        continue;
      }
      const std::string stem = c.name + "@";
      if (name.rfind(stem, 0) != 0) continue;
      const auto value = parameter_value(name.substr(stem.size()));
      if (!value) {
        *malformed = &c;
        return std::nullopt;
      }
      return resolved(metric, c, name, fmt::format("{}@{:g}", c.label, *value), *value);
    }
  }
  return std::nullopt;
}

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return text;
}

}  // namespace

MetricInput::MetricInput(const TrajectoryLog& run_log, const MetricSettings& metric_settings)
    : log(run_log),
      settings(metric_settings),
      t(run_log.time()),
      e(run_log.error()),
      u(run_log.torque()),
      dq(run_log.dq()),
      dof(run_log.dof()),
      duration(t.back() - t.front()) {}

MetricValue MetricColumn::of(const MetricInput& run) const {
  return read(Json{{metric, compute(run)}});
}

std::string direction_name(MetricDirection direction) {
  return direction == MetricDirection::kLowerIsBetter ? "lower" : "higher";
}

const std::vector<MetricDeclaration>& metric_declarations() {
  static const std::vector<MetricDeclaration> kMetrics = declare_metrics();
  return kMetrics;
}

const MetricDeclaration* find_metric(const std::string& name) {
  const auto& metrics = metric_declarations();
  const auto it = std::find_if(metrics.begin(), metrics.end(),
                               [&](const MetricDeclaration& m) { return m.name == name; });
  return it == metrics.end() ? nullptr : &*it;
}

std::vector<std::string> metric_column_names() {
  std::vector<std::string> names;
  for (const MetricDeclaration& metric : metric_declarations()) {
    for (const MetricColumnDeclaration& c : metric.columns) names.push_back(written_name(c));
  }
  return names;
}

std::vector<std::string> default_metric_column_names() {
  std::vector<std::string> names;
  for (const MetricDeclaration& metric : metric_declarations()) {
    for (const MetricColumnDeclaration& c : metric.columns) {
      if (!c.shown_by_default) continue;
      names.push_back(c.parameter.empty() ? c.name : c.name + "@" + c.default_parameter);
    }
  }
  return names;
}

std::optional<MetricColumn> find_metric_column(const std::string& name) {
  const MetricColumnDeclaration* malformed = nullptr;
  return resolve(name, &malformed);
}

MetricColumn metric_column(const std::string& name, const std::string& where) {
  const MetricColumnDeclaration* malformed = nullptr;
  if (auto column = resolve(name, &malformed)) return std::move(*column);
  if (malformed != nullptr) {
    throw InputError("", where,
                     fmt::format("'{}': the {} after {}@ must be a number > 0, as in {}@{}", name,
                                 lower_case(malformed->parameter), malformed->name, malformed->name,
                                 malformed->default_parameter));
  }
  const auto names = metric_column_names();
  throw InputError("", where,
                   fmt::format("unknown metric '{}'{}; known: {}", name, did_you_mean(name, names),
                               join_names(names)));
}

MetricColumn per_joint_fraction_column(MetricColumn column, const std::vector<double>& limits) {
  column.label += " / limit";
  column.unit.clear();
  column.read = [key = column.metric, limits](const Json& metrics) {
    if (!metrics.contains(key) || !metrics.at(key).is_object()) return MetricValue::missing();
    const Json& values = metrics.at(key).value("per_joint", Json());
    if (!values.is_array() || values.size() != limits.size()) return MetricValue::missing();
    double worst = 0.0;
    for (std::size_t i = 0; i < limits.size(); ++i) {
      if (!values[i].is_number()) return MetricValue::missing();
      worst = std::max(worst, values[i].get<double>() / limits[i]);
    }
    return MetricValue::of(worst);
  };
  return column;
}

MetricValue read_metric(const std::string& name, const nlohmann::json& metrics) {
  return metric_column(name, "metric").read(metrics);
}

}  // namespace ctrlbench
