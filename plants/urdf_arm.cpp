// "urdf-arm": any serial arm described by a URDF file. Its dynamics are the recursive algorithms
// of plants/serial_chain (RNEA, CRBA, the articulated-body algorithm, over fixed-size spatial
// algebra) by default, or Orocos KDL's (plants/kdl_chain_model) with "dynamics": "kdl"; a chain
// with a prismatic joint always takes KDL's. Both agree to 1e-10 (tests/plants/serial_chain).
// URDF has no rotor inertia, so each model takes an armature per joint. Each link's mass, centre
// of mass and inertia can be scaled, explicitly or by seeded random factors (plants/link_scaling):
// the true and the nominal arm are the same file with different factors.
#include <filesystem>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/model/plant_builder.hpp"
#include "plants/kdl_chain_model.hpp"
#include "plants/link_scaling.hpp"
#include "plants/serial_chain/serial_chain.hpp"
#include "plants/serial_chain/serial_chain_model.hpp"
#include "plants/urdf_chain.hpp"

namespace ctrlbench {
namespace {

/// Which implementation computes the arm's dynamics.
enum class ChainDynamics { kRecursive, kKdl };

constexpr NameTable<ChainDynamics, 2> kChainDynamicsNames{
    {{ChainDynamics::kRecursive, "recursive"}, {ChainDynamics::kKdl, "kdl"}}};

struct UrdfArmParameters {
  std::string file;
  ChainDynamics dynamics;
  std::vector<double> armature;  ///< one for all joints, or one per joint
  Eigen::Vector3d gravity;
  LinkScalingParameters scaling;
};

const ParameterBinding<UrdfArmParameters>& urdf_arm_parameters() {
  using P = UrdfArmParameters;
  static const auto kParameters =
      ParameterBinding<P>()
          .text("file", &P::file, nullptr,
                "URDF file; a relative path is relative to the suite file")
          .choice("dynamics", &P::dynamics, kChainDynamicsNames, ChainDynamics::kRecursive,
                  "recursive: RNEA, CRBA and the articulated-body algorithm on fixed-size "
                  "spatial algebra (a chain with a prismatic joint uses kdl); kdl: Orocos KDL")
          .number_list("armature", &P::armature, {0.0}, Range::at_least(0.0), 0, "kg m^2",
                       "rotor inertia per joint (one number for all joints, or one per joint)")
          .number_list("gravity", &P::gravity, {0.0, 0.0, -9.81}, Range::any(), 3, "m/s^2",
                       "gravitational acceleration in the root frame")
          .include(&P::scaling, link_scaling_parameters());
  return kParameters;
}

std::unique_ptr<RigidBodyModel> build_model(const nlohmann::json& resolved, const char* role,
                                            const Payload* payload = nullptr) {
  const UrdfArmParameters params = urdf_arm_parameters().values(resolved);
  const UrdfChain loaded = load_urdf_chain(params.file);
  const auto n = static_cast<Eigen::Index>(loaded.joint_names.size());
  const std::vector<double>& armature = params.armature;
  Vector rotor(n);
  if (armature.size() == 1) {
    rotor.setConstant(armature[0]);
  } else if (static_cast<Eigen::Index>(armature.size()) == n) {
    rotor = Eigen::Map<const Vector>(armature.data(), n);
  } else {
    throw InputError("", fmt::format("{}.armature", role),
                     fmt::format("expected 1 or {} numbers (the URDF has {} joints), got {}", n, n,
                                 armature.size()));
  }
  const LinkScaling scaling = link_scaling(params.scaling, loaded.link_names, role);
  const KDL::Chain chain = scaled_chain(loaded, scaling, payload);
  if (params.dynamics == ChainDynamics::kRecursive && SerialChain::supports(chain)) {
    return make_serial_chain_model(
        std::make_shared<const SerialChain>(chain, params.gravity, rotor));
  }
  return std::make_unique<KdlChainModel>(chain, params.gravity, rotor);
}

class UrdfArmBuilder final : public PlantBuilder {
 public:
  const ParameterSchema& schema(ModelRole) const override { return urdf_arm_parameters().schema(); }

  PlantModels build(const nlohmann::json& truth_params,
                    const nlohmann::json& nominal_params) const override {
    PlantModels models{build_model(truth_params, "true"), build_model(nominal_params, "nominal"),
                       nullptr, 0.0};
    require_same_dof(models);
    return models;
  }

  std::unique_ptr<RigidBodyModel> build_with_payload(const nlohmann::json& truth_params,
                                                     const Payload& payload) const override {
    return build_model(truth_params, "true", &payload);
  }
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_PLANT(ctrlbench::UrdfArmBuilder, "urdf-arm",
                         "any serial arm from a URDF file, dynamics by recursive algorithms "
                         "(or Orocos KDL)")
