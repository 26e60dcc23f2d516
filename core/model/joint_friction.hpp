// Joint friction of the true plant (never of the nominal model a controller sees):
//   f_i(dq) = b_i dq_i + (Fc_i + Fs_i exp(-(dq_i / vs)^2)) tanh(dq_i / v0)
// viscous b, Coulomb Fc smoothed by tanh with velocity scale v0 (a discontinuous sign() would
// stall a fixed-step integrator), and an optional Stribeck excess Fs that decays with speed vs
// (Armstrong-Helouvry, Dupont and Canudas de Wit, Automatica 30(7), 1994). f dq >= 0: it only
// dissipates.
#pragma once

#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"
#include "core/types.hpp"

namespace ctrlbench {

struct JointFriction {
  Vector viscous;                   ///< b [N m s/rad]
  Vector coulomb;                   ///< Fc [N m]
  Vector stribeck;                  ///< Fs, static minus Coulomb [N m]
  double stribeck_velocity = 0.0;   ///< vs [rad/s]
  double smoothing_velocity = 0.0;  ///< v0 [rad/s]

  /// The parameters with their defaults (the defaults are declared there only).
  static const ParameterSchema& schema();
  /// From parameters resolved against schema() for `dof` joints (the resolved lists have `dof`
  /// entries already).
  static JointFriction from_json(const nlohmann::json& params, Eigen::Index dof);

  /// The friction torque f(dq), opposing the motion. Allocation-free.
  void torque(const ConstVectorRef& dq, VectorRef out) const;
};

}  // namespace ctrlbench
