// The n-DOF arms shipped in plants/models, with the plant parameters their files ask for, built
// through the plant registry as a suite would build them.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/rigid_body_model.hpp"

namespace ctrlbench::test {

struct ShippedArm {
  std::string name;
  std::string urdf;                  ///< path
  std::string mjcf;                  ///< path of the MJCF twin
  nlohmann::json urdf_params;        ///< urdf-arm parameters (armature, gravity) without "file"
  std::vector<double> lower, upper;  ///< joint limits [rad]
};

const std::vector<ShippedArm>& shipped_arms();

/// The arm's model from its URDF (KDL) or its MJCF twin (MuJoCo), `extra` merged into the
/// parameters.
std::unique_ptr<RigidBodyModel> urdf_model(const ShippedArm& arm,
                                           const nlohmann::json& extra = nlohmann::json::object());
std::unique_ptr<RigidBodyModel> mjcf_model(const ShippedArm& arm);

/// A uniformly random configuration within the joint limits.
Vector random_configuration(const ShippedArm& arm, unsigned seed);

/// n values drawn uniformly from [-half_width, half_width] (random velocities, torques, ...).
Vector uniform_vector(std::mt19937& rng, Eigen::Index n, double half_width);

}  // namespace ctrlbench::test
