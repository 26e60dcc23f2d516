// The controller interface. A controller is configured once from validated JSON (every buffer is
// sized there), then evaluated by a const compute() that returns the torque and the derivative of
// its own continuous state. The framework integrates that state with the plant's (continuous mode)
// or once per control period (sampled-data mode), so compute() may be called any number of times
// per step, at Runge-Kutta stages included, without side effects on the closed loop.
//
// Real-time rules for compute(): no heap allocation, no locks, no I/O, no exceptions.
//
// Scratch memory: compute() is const but not reentrant. A controller keeps its work buffers as
// mutable members sized in configure (NominalDynamics does too), so one instance must never be
// evaluated from two threads at once. Each run or thread owns its own instance: execute_run
// creates and configures one controller per run, so parallel runs share none, and code that
// evaluates one law on several threads gives each thread a clone(). Scratch is not moved into a
// workspace object passed to compute() because that would double the interface every plugin
// implements (a workspace type, its sizing and copying beside the controller's) to share what a
// clone already separates at the same cost.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/control/settling_bound.hpp"
#include "core/model/rigid_body_model.hpp"
#include "core/params/parameter_schema.hpp"
#include "core/registry.hpp"
#include "core/types.hpp"

namespace ctrlbench {

/// \brief What a controller may see at one instant: time, measured joint state, the reference and
/// its own internal state. Never the true plant.
struct ControllerInput {
  double t;
  ConstVectorRef q;
  ConstVectorRef dq;
  const ReferenceSample& reference;
  ConstVectorRef state;  ///< internal continuous state, state_size() entries
};

/// \brief Where compute() writes: torque (dof entries) and state derivative (state_size()).
struct ControllerOutput {
  VectorRef torque;
  VectorRef state_derivative;
};

/// \brief Design information a controller may use besides its nominal model: the actuator
/// limits the run declares (`actuator` in a suite), which a law such as an anti-windup scheme
/// needs. Never anything of the true plant. An empty vector: no limit declared.
struct ControllerDesign {
  Vector torque_limit;       ///< |u_i| <= torque_limit[i] [N m], one entry per joint
  Vector torque_rate_limit;  ///< |du_i/dt| <= torque_rate_limit[i] [N m/s], sampled-data mode
};

class Controller {
 public:
  virtual ~Controller() = default;

  /// Registered name, e.g. "aptbc".
  virtual std::string name() const = 0;

  /// Every parameter with type, default, allowed range and meaning.
  virtual const ParameterSchema& schema() const = 0;

  /// \brief Reads parameters already resolved against schema() (defaults filled, ranges checked)
  /// and sizes every buffer. `nominal` is the only model the controller may use; it keeps a copy.
  /// Throws InputError (path relative to the params object) for cross-parameter constraints.
  virtual void configure(const nlohmann::json& params, const RigidBodyModel& nominal) = 0;

  /// \brief The same with the run's design information: the framework calls this one. A law that
  /// needs the declared actuator limits overrides it (and may leave the two-argument form to call
  /// it with an empty design); by default the design is not used.
  virtual void configure(const nlohmann::json& params, const RigidBodyModel& nominal,
                         const ControllerDesign& design) {
    static_cast<void>(design);
    configure(params, nominal);
  }

  /// Number of internal continuous states (APTBC: theta_hat and dl_hat); none by default, so a
  /// law without internal state declares nothing.
  virtual Eigen::Index state_size() const { return 0; }

  /// Initial internal state, state_size() entries; zeros by default.
  virtual void initial_state(VectorRef state) const { state.setZero(); }

  /// The control law. Real-time safe: no allocation, no locks, no I/O, no exceptions. Not
  /// reentrant: one thread at a time per instance (see the scratch contract above).
  virtual void compute(const ControllerInput& in, ControllerOutput& out) const = 0;

  /// A deep copy with scratch of its own: what another run or thread evaluates.
  virtual std::unique_ptr<Controller> clone() const = 0;

  /// The settling-time guarantee of the law for the configured gains.
  virtual SettlingBound declared_bound() const { return {}; }

  /// Gains derived from the parameters, for the report.
  virtual nlohmann::json derived_gains() const { return nlohmann::json::object(); }

  /// Names of the internal signals published into the log (APTBC: z, alpha, estimates).
  virtual std::vector<std::string> signal_names() const { return {}; }

  /// Values of those signals at one instant (called at log times only, not in the ODE).
  virtual void signals(const ControllerInput& in, VectorRef values) const {
    (void)in;
    (void)values;
  }

  /// Names of the internal states, state_size() entries.
  virtual std::vector<std::string> state_names() const { return {}; }
};

using ControllerRegistry = Registry<Controller>;

}  // namespace ctrlbench

/// Registers a built-in controller made by `factory` (returns std::unique_ptr<Controller>).
#define CTRLBENCH_REGISTER_CONTROLLER_FACTORY(name, summary, factory) \
  CTRLBENCH_REGISTER_COMPONENT_FACTORY(::ctrlbench::Controller, name, summary, factory)

/// Registers a built-in controller under `name`. Put it in the controller's .cpp file.
#define CTRLBENCH_REGISTER_CONTROLLER(Type, name, summary) \
  CTRLBENCH_REGISTER_COMPONENT(::ctrlbench::Controller, Type, name, summary)
