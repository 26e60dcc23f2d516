// How one run is simulated: horizon, mode, integrator, step, log period and divergence bound.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/params/name_table.hpp"
#include "core/sim/sensor_model.hpp"

namespace ctrlbench {

enum class SimulationMode {
  kContinuous,  ///< controller inside the ODE right-hand side, its states integrated with the plant
  kSampledData,  ///< controller every control period under a zero-order hold, plant sub-stepped
};

enum class IntegratorType {
  kRk4,     ///< classical fixed-step Runge-Kutta 4
  kDopri5,  ///< adaptive Dormand-Prince 5(4) with absolute and relative tolerances
  kEngine,  ///< the plant's physics engine steps itself at its own timestep (sampled-data only)
};

inline constexpr NameTable<SimulationMode, 2> kSimulationModeNames{
    {{SimulationMode::kContinuous, "continuous"}, {SimulationMode::kSampledData, "sampled-data"}}};

inline constexpr NameTable<IntegratorType, 3> kIntegratorNames{
    {{IntegratorType::kRk4, "rk4"},
     {IntegratorType::kDopri5, "dopri5"},
     {IntegratorType::kEngine, "engine"}}};

struct SimulationSettings {
  double horizon = 10.0;  ///< s
  SimulationMode mode = SimulationMode::kContinuous;
  double control_period = 1e-3;  ///< s, sampled-data mode only
  IntegratorType integrator = IntegratorType::kRk4;
  double dt = 1e-4;             ///< s: the RK4 step, or the first Dormand-Prince step
  double abs_tol = 1e-8;        ///< Dormand-Prince only
  double rel_tol = 1e-8;        ///< Dormand-Prince only
  double log_period = 1e-3;     ///< s
  double max_state_norm = 1e6;  ///< a run whose max |x_i| exceeds this is stopped as diverged
  /// Wall-clock budget of one run [s]; 0: none. A run over it stops with status "timeout". It
  /// is checked at every log instant, so a run overshoots it by at most one log period's work.
  double wall_time_limit = 0.0;
  /// The most steps a Dormand-Prince run may try (accepted or rejected), from the suite's
  /// limits.max_steps_per_run: its step adapts, so the bound is checked as it runs. Over it, the
  /// run stops as diverged with the reason. Not part of the resolved run: it changes no result
  /// of a run that stays within it.
  double max_steps = 1e8;
  /// Actuator limit |u_i| <= torque_limit[i] [N m], applied by the framework to whatever the
  /// controller commands, by the Actuator (core/sim/actuator.hpp) alone; empty: no limit.
  std::vector<double> torque_limit;
  /// Actuator slew limit |du_i/dt| <= torque_rate_limit[i] [N m/s], sampled-data mode only;
  /// empty: none. The applied torque starts from 0. Applied by the Actuator alone.
  std::vector<double> torque_rate_limit;
  /// What the controller measures (sampled-data mode only); ideal by default.
  SensorSettings sensing;
};

/// The smallest step the simulator takes over a horizon [s]: an adaptive step below it has
/// collapsed, and a fixed step below it is refused as input.
inline double minimum_step(double horizon) { return 1e-12 * std::max(1.0, std::abs(horizon)); }

inline std::string mode_name(SimulationMode mode) { return name_of(kSimulationModeNames, mode); }
inline std::string integrator_name(IntegratorType type) { return name_of(kIntegratorNames, type); }

}  // namespace ctrlbench
