#include "support/shipped_arms.hpp"

#include <random>

#include "core/model/plant_builder.hpp"
#include "plants/urdf_chain.hpp"
#include "support/test_paths.hpp"

namespace ctrlbench::test {
namespace {

ShippedArm arm(const std::string& name, nlohmann::json params) {
  ShippedArm out;
  out.name = name;
  out.urdf = source_path("plants/models/" + name + ".urdf").string();
  out.mjcf = source_path("plants/models/" + name + ".xml").string();
  out.urdf_params = std::move(params);
  const UrdfChain loaded = load_urdf_chain(out.urdf);
  out.lower = loaded.lower_limit;
  out.upper = loaded.upper_limit;
  return out;
}

std::unique_ptr<RigidBodyModel> build(const std::string& type, const nlohmann::json& params) {
  const auto builder = PlantRegistry::instance().create(type);
  const nlohmann::json resolved = builder->schema(ModelRole::kTruth).resolve(params, "true", 0);
  return builder->build(resolved, resolved).truth;
}

}  // namespace

const std::vector<ShippedArm>& shipped_arms() {
  static const std::vector<ShippedArm> kArms = {
      arm("planar_three_link", {{"armature", 100}, {"gravity", {0, -9.81, 0}}}),
      arm("puma560", {{"armature", {1.1408, 4.7542, 0.8624, 0.2024, 0.1811, 0.2058}},
                      {"gravity", {0, 0, -9.81}}}),
      arm("panda", {{"armature", 0}, {"gravity", {0, 0, -9.81}}}),
  };
  return kArms;
}

std::unique_ptr<RigidBodyModel> urdf_model(const ShippedArm& arm, const nlohmann::json& extra) {
  nlohmann::json params = arm.urdf_params;
  params["file"] = arm.urdf;
  params.update(extra);
  return build("urdf-arm", params);
}

std::unique_ptr<RigidBodyModel> mjcf_model(const ShippedArm& arm) {
  return build("mujoco-arm", {{"file", arm.mjcf}});
}

Vector random_configuration(const ShippedArm& arm, unsigned seed) {
  std::mt19937 rng(seed);
  Vector q(static_cast<Eigen::Index>(arm.lower.size()));
  for (std::size_t i = 0; i < arm.lower.size(); ++i) {
    std::uniform_real_distribution<double> within(arm.lower[i], arm.upper[i]);
    q[static_cast<Eigen::Index>(i)] = within(rng);
  }
  return q;
}

Vector uniform_vector(std::mt19937& rng, Eigen::Index n, double half_width) {
  std::uniform_real_distribution<double> within(-half_width, half_width);
  Vector v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = within(rng);
  return v;
}

}  // namespace ctrlbench::test
