#include "falsification/requirement_margin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// The margin of value v against bound A on the requirement's side.
double requirement_value_margin(const Requirement& requirement, double value, double bound) {
  return requirement.sense == RequirementSense::kAtMost ? (bound - value) / bound
                                                        : (value - bound) / bound;
}

/// max_j |e_j| at the log's last sample.
double final_error_magnitude(const TrajectoryLog& log) {
  if (log.size() == 0) return 0.0;
  const auto last = static_cast<Eigen::Index>(log.size() - 1);
  return (log.q().row(last) - log.qd().row(last)).cwiseAbs().maxCoeff();
}

}  // namespace

double settling_band_of(const MetricColumn& column) {
  const std::size_t at = column.name.find('@');
  if (!column.is_settling_time || at == std::string::npos) {
    throw std::logic_error("'" + column.name + "' is not a settling time with a band");
  }
  return std::stod(column.name.substr(at + 1));
}

std::optional<double> requirement_bound(const Requirement& requirement, const RunResult& result) {
  if (!requirement.declared_bound) return requirement.bound;
  const Json& seconds =
      result.declared_bound.is_object() ? result.declared_bound.value("seconds", Json()) : Json();
  if (!seconds.is_number() || !(seconds.get<double>() > 0.0)) return std::nullopt;
  return seconds.get<double>();
}

RequirementCheck check_requirement(const Requirement& requirement, const RunSpec& spec,
                                   const RunResult& result, const RequirementWatch* watch) {
  RequirementCheck check;
  if (result.status == RunStatus::kStopped && watch != nullptr && watch->stopped()) {
    check.bound = *requirement_bound(requirement, result);
    check.margin = watch->margin_at_stop();
    check.value = watch->value_at_stop();
    check.violated = true;
    check.outcome = "stopped";
    return check;
  }
  if (result.status != RunStatus::kOk) {
    check.bound = requirement_bound(requirement, result).value_or(0.0);
    check.margin = kFailedMargin;
    check.violated = true;
    check.outcome = "failed: " + status_name(result.status);
    return check;
  }
  const std::optional<double> bound = requirement_bound(requirement, result);
  if (!bound) {
    throw std::runtime_error(
        fmt::format("run {}: controller '{}' declares no settling bound in "
                    "seconds to check '{}' against",
                    spec.id, spec.controller.type, requirement.text()));
  }
  check.bound = *bound;
  const MetricValue value = requirement.column.read(result.metrics);
  if (value.kind == MetricValue::Kind::kValue && std::isfinite(value.value)) {
    check.value = value.value;
    check.margin = requirement_value_margin(requirement, value.value, *bound);
    check.violated = check.margin < 0.0;
    check.outcome = check.violated ? "violated" : "met";
    return check;
  }
  if (value.kind == MetricValue::Kind::kUnsettled && result.log) {
    const double horizon = spec.settings.horizon;
    const double band = settling_band_of(requirement.column);
    const double beyond = std::max(0.0, final_error_magnitude(*result.log) / band - 1.0);
    check.margin = (*bound - horizon) / *bound - 1.0 - std::log1p(beyond);
    check.violated = true;
    check.outcome = "unsettled";
    return check;
  }
  // A finished run without a finite value of the metric (a per-joint bound of another joint
  // count): no margin a search could rank, so a failure.
  check.margin = kFailedMargin;
  check.violated = true;
  check.outcome = "failed: no value of " + requirement.column.name;
  return check;
}

RequirementWatch::RequirementWatch(const Requirement& requirement, std::size_t expected_samples)
    : requirement_(requirement),
      bound_(requirement.bound),
      check_every_(std::max<std::size_t>(1, expected_samples / kRequirementChecksPerRun)) {}

bool RequirementWatch::can_stop(const Requirement& requirement) {
  if (requirement.sense != RequirementSense::kAtMost) return false;
  return requirement.column.is_settling_time || requirement.column.grows_with_time;
}

void RequirementWatch::start(const MetricSettings& settings) {
  settings_ = settings;
  if (requirement_.declared_bound) bound_ = settings.declared_bound.value_or(0.0);
  if (requirement_.column.is_settling_time) band_ = settling_band_of(requirement_.column);
}

std::optional<std::string> RequirementWatch::check(const TrajectoryLog& log) {
  if (stopped_ || !can_stop(requirement_) || !(bound_ > 0.0)) return std::nullopt;
  if (log.size() % check_every_ != 0) return std::nullopt;
  if (requirement_.column.is_settling_time) {
    // Outside the band at t > T: the last exit from the band is at t or later, so t_s > T.
    const double t = log.time().back();
    if (t > bound_ && final_error_magnitude(log) > band_) {
      stopped_ = true;
      margin_ = (bound_ - t) / bound_;
      return fmt::format("the error is outside its band {} at t = {} s, past the bound {} s", band_,
                         t, bound_);
    }
    return std::nullopt;
  }
  // A metric that grows with time: its value so far is a lower bound of the whole run's.
  const MetricValue value = requirement_.column.of(MetricInput(log, settings_));
  if (value.kind == MetricValue::Kind::kValue && value.value > bound_) {
    stopped_ = true;
    value_ = value.value;
    margin_ = requirement_value_margin(requirement_, value.value, bound_);
    return fmt::format("{} = {} is above {} already", requirement_.column.name, value.value,
                       bound_);
  }
  return std::nullopt;
}

}  // namespace ctrlbench
