// Rigid manipulator dynamics M(q) ddq + C(q,dq) dq + G(q) = tau, (1) of the paper.
// The same interface serves the true plant and the nominal model (M0, C0, G0) a controller sees;
// which one a component gets is decided by the framework, never by the component.
#pragma once

#include <memory>
#include <string>

#include "core/types.hpp"

namespace ctrlbench {

class PhysicsEngine;

/// \brief Which direct methods a model has (RigidBodyModel::direct_methods()).
struct DirectMethods {
  bool inverse_dynamics = false;
  bool forward_dynamics = false;
  bool inverse_dynamics_with_reference_velocity = false;
};

/// \brief What a direct method reports: it computed its result, or the model's solver failed.
/// `failure` has static storage duration (a string literal, or a solver's own error text), so a
/// failure is reported without allocating, and its text outlives the call.
struct SolverStatus {
  const char* failure = nullptr;  ///< why the solver failed; nullptr: the result is computed
  bool ok() const { return failure == nullptr; }
};

class RigidBodyModel {
 public:
  virtual ~RigidBodyModel() = default;

  virtual Eigen::Index dof() const = 0;

  /// \brief M(q), symmetric positive definite. `mass` is dof x dof.
  virtual void mass_matrix(const ConstVectorRef& q, MatrixRef mass) const = 0;

  /// \brief C(q,dq) in the Christoffel form, so that dM/dt - 2C is skew-symmetric.
  virtual void coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                               MatrixRef coriolis) const = 0;

  /// \brief C(q,dq) v for any v: the Coriolis/centrifugal force is coriolis_product(q, dq, dq).
  /// Allocation-free: it runs inside the ODE right-hand side and inside control laws.
  virtual void coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& v, VectorRef out) const = 0;

  /// \brief G(q), the gradient of potential_energy.
  virtual void gravity(const ConstVectorRef& q, VectorRef gravity) const = 0;

  /// \brief Potential energy P(q) with G = dP/dq (used by energy checks).
  virtual double potential_energy(const ConstVectorRef& q) const = 0;

  virtual std::unique_ptr<RigidBodyModel> clone() const = 0;

  // Direct methods. A model that has a cheaper way than forming M, C v and G separately (a closed
  // form, the recursive Newton-Euler algorithm, a physics engine) declares it in direct_methods()
  // and overrides it. Callers ask direct_methods() once, when they are configured, and call only
  // the methods a model declares: "unsupported" is known before a run starts, and a method that
  // is called can only succeed or fail.

  /// \brief The direct methods this model overrides; fixed for the model's lifetime.
  virtual DirectMethods direct_methods() const { return {}; }

  /// \brief tau = M(q) a + C(q,dq) dq + G(q), the inverse dynamics, in one pass. Called only when
  /// direct_methods().inverse_dynamics. A failed solver is reported, never replaced by the separate
  /// terms: the caller ends the run. Allocation-free and exception-free where overridden.
  [[nodiscard]] virtual SolverStatus inverse_dynamics(const ConstVectorRef& /*q*/,
                                                      const ConstVectorRef& /*dq*/,
                                                      const ConstVectorRef& /*a*/,
                                                      VectorRef /*tau*/) const {
    return {"inverse_dynamics called on a model without it (see direct_methods())"};
  }

  /// \brief tau = M(q) a + C(q,dq) v + G(q) for a reference velocity v, in one pass (the
  /// modified recursive Newton-Euler algorithm), with C in the Christoffel form of
  /// coriolis_product. Called only when direct_methods().inverse_dynamics_with_reference_velocity.
  /// Allocation-free and exception-free where overridden.
  [[nodiscard]] virtual SolverStatus inverse_dynamics_with_reference_velocity(
      const ConstVectorRef& /*q*/, const ConstVectorRef& /*dq*/, const ConstVectorRef& /*a*/,
      const ConstVectorRef& /*v*/, VectorRef /*tau*/) const {
    return {
        "inverse_dynamics_with_reference_velocity called on a model without it (see "
        "direct_methods())"};
  }

  /// \brief ddq for total joint force `tau`, computed by the model itself (a closed form, or a
  /// physics engine with its own forces: joint damping, limits, contacts). Called only when
  /// direct_methods().forward_dynamics; otherwise the Plant solves M ddq = tau - C dq - G.
  /// Allocation-free and exception-free where overridden.
  [[nodiscard]] virtual SolverStatus forward_dynamics(const ConstVectorRef& /*q*/,
                                                      const ConstVectorRef& /*dq*/,
                                                      const ConstVectorRef& /*tau*/,
                                                      VectorRef /*ddq*/) const {
    return {"forward_dynamics called on a model without it (see direct_methods())"};
  }

  /// \brief The engine that advances this model's state (core/model/physics_engine.hpp), or
  /// nullptr: the simulator's integrator then integrates the dynamics.
  virtual const PhysicsEngine* physics_engine() const { return nullptr; }
};

/// \brief The true and nominal models of one plant. A controller only ever receives `nominal`.
struct PlantModels {
  std::unique_ptr<RigidBodyModel> truth;
  std::unique_ptr<RigidBodyModel> nominal;
  /// The true model once it carries its payload (null for none), from payload_time on.
  std::unique_ptr<RigidBodyModel> truth_with_payload;
  double payload_time = 0.0;
};

}  // namespace ctrlbench
