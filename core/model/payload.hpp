// A payload picked up by the true arm at a given time: a rigid body fixed to the arm's last link.
// The nominal model never carries it, so a controller meets it as a step in the plant's
// parameters, the classic test of adaptation (e.g. Slotine and Li, IJRR 6(3), 1987).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"

namespace ctrlbench {

struct Payload {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< in the last link's frame [m]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  ///< principal, about the com [kg m^2]
  double time = 0.0;                                  ///< when it is attached [s]

  static const ParameterSchema& schema();
  /// From parameters resolved against schema().
  static Payload from_json(const nlohmann::json& params);
};

}  // namespace ctrlbench
