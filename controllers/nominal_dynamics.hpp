// The nominal inverse dynamics every model-based law uses: tau = M0(q) a + C0(q,dq) v + G0(q).
// It owns a copy of the nominal model and its buffers (sized in configure), and copies deeply, so a
// controller that holds one can be cloned with its default copy constructor.
#pragma once

#include <memory>

#include "core/model/rigid_body_model.hpp"

namespace ctrlbench {

class NominalDynamics {
 public:
  NominalDynamics() = default;
  NominalDynamics(const NominalDynamics& other);
  NominalDynamics& operator=(const NominalDynamics& other);
  NominalDynamics(NominalDynamics&&) noexcept = default;
  NominalDynamics& operator=(NominalDynamics&&) noexcept = default;

  void configure(const RigidBodyModel& nominal);

  Eigen::Index dof() const { return mass_.rows(); }

  /// \brief tau = M0(q) a + C0(q,dq) v + G0(q): C0 multiplies a reference velocity v instead of
  /// dq, as in Slotine and Li's sliding-mode law and PD+. `tau` must not alias `a` or `v`.
  /// Allocation-free.
  void inverse_dynamics_with_reference_velocity(const ConstVectorRef& q, const ConstVectorRef& dq,
                                                const ConstVectorRef& a, const ConstVectorRef& v,
                                                VectorRef tau) const;

  /// \brief tau = M0(q) a + C0(q,dq) dq + G0(q), the inverse dynamics: the model's direct method
  /// (a closed form, recursive Newton-Euler) where it has one. `tau` must not alias `a`. If that
  /// method fails, `tau` is NaN.
  void inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq, const ConstVectorRef& a,
                        VectorRef tau) const;

  /// \brief tau = G0(q).
  void gravity(const ConstVectorRef& q, VectorRef tau) const;

 private:
  std::unique_ptr<RigidBodyModel> model_;
  bool direct_inverse_dynamics_ = false;    ///< the model's direct_methods(), asked in configure
  bool direct_reference_velocity_ = false;  ///< likewise
  mutable Matrix mass_;
  mutable Vector coriolis_;
  mutable Vector gravity_;
};

}  // namespace ctrlbench
