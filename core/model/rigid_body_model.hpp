// Rigid manipulator dynamics M(q) ddq + C(q,dq) dq + G(q) = tau, (1) of the paper.
// The same interface serves the true plant and the nominal model (M0, C0, G0) a controller sees;
// which one a component gets is decided by the framework, never by the component.
#pragma once

#include <memory>
#include <string>

#include "core/types.hpp"

namespace ctrlbench {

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
  // form, the recursive Newton-Euler algorithm, a physics engine) overrides these; the defaults
  // return false and the caller assembles the result from the terms above.

  /// \brief tau = M(q) a + C(q,dq) dq + G(q), the inverse dynamics, in one pass; false if this
  /// model has no direct method. Allocation-free where overridden.
  virtual bool inverse_dynamics(const ConstVectorRef& /*q*/, const ConstVectorRef& /*dq*/,
                                const ConstVectorRef& /*a*/, VectorRef /*tau*/) const {
    return false;
  }

  // A physics engine (plants/mujoco) owns forces a rigid-body model does not have: joint damping,
  // joint limits, contacts. It computes the accelerations itself, and may advance its own state
  // at its own timestep.

  /// \brief ddq for total joint force `tau`, computed by the model itself (a closed form, or a
  /// physics engine with its own forces); false if the Plant is to solve
  /// M ddq = tau - C dq - G. Allocation-free where overridden.
  virtual bool forward_dynamics(const ConstVectorRef& /*q*/, const ConstVectorRef& /*dq*/,
                                const ConstVectorRef& /*tau*/, VectorRef /*ddq*/) const {
    return false;
  }

  /// \brief The engine's own timestep [s]; 0 if it cannot step itself.
  virtual double engine_timestep() const { return 0.0; }

  /// \brief One engine step of engine_timestep() with `tau` held, updating q and dq in place.
  virtual void engine_step(VectorRef /*q*/, VectorRef /*dq*/, const ConstVectorRef& /*tau*/) const {
  }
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
