#include "core/sim/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "core/params/range.hpp"

namespace ctrlbench {
namespace odeint = boost::numeric::odeint;

std::optional<std::string> state_fault(const OdeState& x, double bound) {
  double largest = 0.0;
  for (double v : x) {
    if (!std::isfinite(v)) return std::string("non-finite state (NaN or Inf)");
    largest = std::max(largest, std::abs(v));
  }
  if (largest > bound) {
    return fmt::format("state max |x_i| = {:.6g} exceeds max_state_norm = {}", largest,
                       format_number(bound));
  }
  return std::nullopt;
}

Integrator::Integrator(const SimulationSettings& settings, ClosedLoopSystem& system,
                       const OdeState& initial_state)
    : settings_(settings),
      system_(system),
      last_finite_(initial_state),
      step_(settings.dt),
      dopri5_(
          odeint::default_error_checker<double, odeint::range_algebra, odeint::default_operations>(
              settings.abs_tol, settings.rel_tol)) {}

std::optional<IntegrationFailure> Integrator::advance(OdeState& x, double t_begin, double t_end) {
  switch (settings_.integrator) {
    case IntegratorType::kRk4:
      return advance_rk4(x, t_begin, t_end);
    case IntegratorType::kDopri5:
      return advance_dopri5(x, t_begin, t_end);
    case IntegratorType::kEngine:
      return advance_engine(x, t_begin, t_end);
  }
  return std::nullopt;
}

std::optional<IntegrationFailure> Integrator::model_failure(double t_start) const {
  const SolverStatus status = system_.model_status();
  if (status.ok()) return std::nullopt;
  return IntegrationFailure{
      RunStatus::kError, t_start,
      fmt::format("the plant's model failed in the step from t = {:.6g} s: {}", t_start,
                  status.failure)};
}

std::optional<IntegrationFailure> Integrator::check_step(const OdeState& x, double t_start,
                                                         double t_end) const {
  // The model first: its failure leaves a NaN state, which is not a divergence.
  if (auto failure = model_failure(t_start)) return failure;
  if (auto reason = state_fault(x, settings_.max_state_norm)) {
    return IntegrationFailure{RunStatus::kDiverged, t_end, std::move(*reason)};
  }
  return std::nullopt;
}

std::optional<IntegrationFailure> Integrator::advance_engine(OdeState& x, double t_begin,
                                                             double t_end) {
  // Checked when the suite is read; here too, so that no other caller can step nothing.
  if (!system_.plant().has_engine()) {
    return IntegrationFailure{RunStatus::kError, t_begin,
                              "integrator \"engine\" needs a plant with a physics engine"};
  }
  if (system_.mode() != SimulationMode::kSampledData) {
    return IntegrationFailure{RunStatus::kError, t_begin,
                              "integrator \"engine\" steps the plant with a held torque: it "
                              "needs mode \"sampled-data\""};
  }
  // The engine steps itself at its own timestep, which divides every event interval (the
  // control period is a multiple of it, checked when the suite is read).
  const double h = system_.plant().engine_timestep();
  const auto count = std::max<long long>(1, std::llround((t_end - t_begin) / h));
  for (long long k = 0; k < count; ++k) {
    const double t = t_begin + static_cast<double>(k) * h;
    step_begins(x);
    system_.engine_step(x, t);
    if (auto failure = step_ended(x, t, t + h)) return failure;
  }
  return std::nullopt;
}

std::optional<IntegrationFailure> Integrator::advance_rk4(OdeState& x, double t_begin,
                                                          double t_end) {
  // The step divides every event interval (checked when the suite is read), so rounding only
  // removes floating-point noise and each interval ends exactly on its event time.
  const auto count = std::max<long long>(1, std::llround((t_end - t_begin) / settings_.dt));
  const double h = (t_end - t_begin) / static_cast<double>(count);
  for (long long k = 0; k < count; ++k) {
    const double t = t_begin + static_cast<double>(k) * h;
    step_begins(x);
    rk4_.do_step(std::ref(system_), x, t, h);
    if (auto failure = step_ended(x, t, t + h)) return failure;
  }
  return std::nullopt;
}

std::optional<IntegrationFailure> Integrator::advance_dopri5(OdeState& x, double t_begin,
                                                             double t_end) {
  double t = t_begin;
  const double min_step = minimum_step(t_end);
  while (t < t_end) {
    const bool last = step_ >= t_end - t;
    double h = last ? t_end - t : step_;
    last_finite_ = x;
    if (static_cast<double>(++tried_steps_) > settings_.max_steps) {
      return IntegrationFailure{
          RunStatus::kDiverged, t,
          fmt::format("step budget exhausted: {} adaptive steps tried before t = {:.6g} s "
                      "(limits.max_steps_per_run)",
                      tried_steps_ - 1, t)};
    }
    const double t_start = t;
    const auto result = dopri5_.try_step(std::ref(system_), x, t, h);
    if (auto failure = model_failure(t_start)) return failure;
    if (result == odeint::success) {
      ++steps_;
      if (last) t = t_end;  // land exactly on the event
      if (auto reason = state_fault(x, settings_.max_state_norm)) {
        return IntegrationFailure{RunStatus::kDiverged, t, std::move(*reason)};
      }
      if (!last) step_ = h;  // odeint proposes the next step in h
    } else {
      step_ = h;
    }
    if (step_ < min_step || !std::isfinite(step_)) {
      return IntegrationFailure{
          RunStatus::kDiverged, t,
          fmt::format("step-size collapse: adaptive step {:.3g} s below {:.3g} s", step_,
                      min_step)};
    }
  }
  return std::nullopt;
}

}  // namespace ctrlbench
