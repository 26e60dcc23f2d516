#include "core/suite/run_settings.hpp"

#include "core/suite/run_limits.hpp"

namespace ctrlbench::run_settings {

using Settings = SimulationSettings;

const ParameterBinding<Settings>& timing() {
  static const auto kBinding =
      ParameterBinding<Settings>()
          .number("horizon", &Settings::horizon, Range::greater_than(0.0), "s", "simulated time")
          .choice("mode", &Settings::mode, kSimulationModeNames,
                  "continuous: the controller inside the ODE right-hand side; sampled-data: "
                  "the controller every control_period under a zero-order hold")
          .number("control_period", &Settings::control_period, Range::greater_than(0.0), "s",
                  "sampled-data: controller period")
          .number("log_period", &Settings::log_period, Range::greater_than(0.0), "s",
                  "logging period")
          .number("wall_time_limit", &Settings::wall_time_limit, Range::at_least(0.0), "s",
                  "wall-clock budget; 0: none");
  return kBinding;
}

const ParameterBinding<Settings>& integrator() {
  static const auto kBinding =
      ParameterBinding<Settings>()
          .choice("type", &Settings::integrator, kIntegratorNames,
                  "rk4: fixed-step Runge-Kutta 4; dopri5: adaptive Dormand-Prince 5(4); engine: "
                  "the plant's physics engine steps itself")
          .number("dt", &Settings::dt, Range::greater_than(0.0), "s",
                  "RK4 step, or first Dormand-Prince step")
          .number("abs_tol", &Settings::abs_tol, Range::greater_than(0.0), "",
                  "Dormand-Prince absolute tolerance")
          .number("rel_tol", &Settings::rel_tol, Range::greater_than(0.0), "",
                  "Dormand-Prince relative tolerance");
  return kBinding;
}

const ParameterBinding<Settings>& divergence() {
  static const auto kBinding = ParameterBinding<Settings>().number(
      "max_state_norm", &Settings::max_state_norm, Range::greater_than(0.0), "",
      "a run with max |x_i| beyond this diverged");
  return kBinding;
}

const ParameterBinding<Settings>& actuator() {
  static const auto kBinding =
      ParameterBinding<Settings>()
          .optional_joint_vector("torque_limit", &Settings::torque_limit, Range::greater_than(0.0),
                                 "N m", "actuator limit |u_i|; none by default")
          .optional_joint_vector("rate_limit", &Settings::torque_rate_limit,
                                 Range::greater_than(0.0), "N m/s",
                                 "slew limit of the applied torque, sampled-data only; none by "
                                 "default");
  return kBinding;
}

const ParameterBinding<SensorSettings>& sensing() {
  using Sensing = SensorSettings;
  static const auto kBinding =
      ParameterBinding<Sensing>()
          .joint_vector("position_noise", &Sensing::position_noise, 0.0, Range::at_least(0.0),
                        "rad", "standard deviation of Gaussian noise on q")
          .joint_vector("velocity_noise", &Sensing::velocity_noise, 0.0, Range::at_least(0.0),
                        "rad/s", "standard deviation of Gaussian noise on dq (velocity: measured)")
          .number("position_resolution", &Sensing::position_resolution, Range::at_least(0.0), "rad",
                  "encoder quantisation step of q; 0: none")
          .choice("velocity", &Sensing::velocity, kVelocitySourceNames,
                  "dq from a velocity sensor, or a filtered finite difference of q")
          .number("velocity_filter_cutoff", &Sensing::velocity_filter_cutoff,
                  Range::greater_than(0.0), "Hz",
                  "cut-off of the first-order filter on the finite difference")
          .integer("delay", &Sensing::delay_periods, Range::at_least(0),
                   "measurement delay in control periods")
          .integer("seed", &Sensing::seed, Range::at_least(0), "seed of the noise");
  return kBinding;
}

const ParameterBinding<MetricRequest>& metrics() {
  static const auto kBinding =
      ParameterBinding<MetricRequest>()
          .number_list("settling_bands", &MetricRequest::settling_bands, {0.01, 0.001},
                       Range::greater_than(0.0), 0, "rad",
                       "absolute error bands for the settling time; each is a column of every "
                       "table")
          .at_most(kMaxSettlingBands)
          .optional_number("steady_window_start", &MetricRequest::steady_window_start,
                           Range::at_least(0.0), "s",
                           "start of the steady window when the controller declares no bound; "
                           "half the horizon by default");
  return kBinding;
}

}  // namespace ctrlbench::run_settings
