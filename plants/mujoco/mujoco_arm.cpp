// "mujoco-arm": an arm whose true dynamics MuJoCo integrates from an MJCF file (joint damping,
// armature, limits and, if asked, contacts come from the file). Its nominal model is, by default,
// MuJoCo's own rigid-body terms of a (perturbed) copy of the file; plant.nominal_type
// "urdf-arm" gives the controller a KDL model instead.
#include <array>
#include <filesystem>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"
#include "core/model/plant_builder.hpp"
#include "plants/link_scaling.hpp"
#include "plants/mujoco/mujoco_model.hpp"

namespace ctrlbench {
namespace {

/// MuJoCo's default warning handler writes MUJOCO_LOG.TXT into the working directory; runs read
/// the warning counters in mjData instead (plants/mujoco/mujoco_model.cpp).
void quiet_warning(const char*) {}

struct MujocoArmParameters {
  std::string file;
  bool contacts;
  bool joint_limits;
  double timestep;  ///< 0: the file's
  LinkScalingParameters scaling;
};

const ParameterBinding<MujocoArmParameters>& mujoco_arm_parameters() {
  using P = MujocoArmParameters;
  static const auto kParameters =
      ParameterBinding<P>()
          .text("file", &P::file, nullptr,
                "MJCF file; a relative path is relative to the suite file")
          .boolean("contacts", &P::contacts, false, "keep the contact constraints of the file")
          .boolean("joint_limits", &P::joint_limits, true,
                   "keep the joint-limit constraints of the file")
          .number("timestep", &P::timestep, 0.0, Range::at_least(0.0), "s",
                  "engine timestep; 0 keeps the file's <option timestep>")
          .include(&P::scaling, link_scaling_parameters());
  return kParameters;
}

std::shared_ptr<const mjModel> load_model(const nlohmann::json& resolved, const std::string& role) {
  static const bool kQuiet = [] {
    mju_user_warning = quiet_warning;
    return true;
  }();
  (void)kQuiet;
  const MujocoArmParameters params = mujoco_arm_parameters().values(resolved);
  const std::string& file = params.file;
  if (!std::filesystem::exists(file)) {
    throw InputError(file, role + ".file", fmt::format("no such file: {}", file));
  }
  // mj_loadXML opens the file itself: a FIFO would block it, /dev/zero feed it without end.
  try {
    require_regular_file(file, FileKind::kModel);
  } catch (const InputError& error) {
    throw InputError(file, role + ".file", error.detail());
  }
  std::array<char, 1024> error{};
  // One model load at a time: runs build their plants on parallel threads (--jobs), and
  // mj_loadXML keeps the last parsed model in global state (freed at the next load,
  // mj_freeLastXML).
  static std::mutex load_mutex;
  mjModel* raw = nullptr;
  {
    const std::lock_guard<std::mutex> lock(load_mutex);
    raw = mj_loadXML(file.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  }
  if (raw == nullptr) {
    throw InputError(file, role + ".file",
                     fmt::format("MuJoCo could not load it: {}", error.data()));
  }
  std::shared_ptr<mjModel> model(raw, mj_deleteModel);
  for (int j = 0; j < model->njnt; ++j) {
    if (model->jnt_type[j] != mjJNT_HINGE && model->jnt_type[j] != mjJNT_SLIDE) {
      const char* name = mj_id2name(model.get(), mjOBJ_JOINT, j);
      throw InputError(file, role + ".file",
                       fmt::format("joint '{}' is free or ball; an arm has hinge and slide joints",
                                   name != nullptr ? name : fmt::format("#{}", j)));
    }
  }
  if (model->nv == 0) throw InputError(file, role + ".file", "the model has no joint");

  if (!params.contacts) model->opt.disableflags |= mjDSBL_CONTACT;
  if (!params.joint_limits) model->opt.disableflags |= mjDSBL_LIMIT;
  // mj_energyPos computes nothing unless energy is enabled; potential_energy needs it.
  model->opt.enableflags |= mjENBL_ENERGY;
  if (params.timestep > 0.0) model->opt.timestep = params.timestep;

  // Body 0 is the world; bodies 1.. are the links, root to tip in a serial arm.
  std::vector<std::string> links;
  for (int b = 1; b < model->nbody; ++b) {
    const char* name = mj_id2name(model.get(), mjOBJ_BODY, b);
    links.emplace_back(name != nullptr ? name : fmt::format("body{}", b));
  }
  const LinkScaling scaling = link_scaling(params.scaling, links, role);
  for (int b = 1; b < model->nbody; ++b) {
    const auto i = static_cast<std::size_t>(b - 1);
    model->body_mass[b] *= scaling.mass[i];
    for (int k = 0; k < 3; ++k) {
      model->body_ipos[3 * b + k] *= scaling.com[i];
      model->body_inertia[3 * b + k] *= scaling.mass[i] * scaling.inertia[i];
    }
  }
  // Derived constants (subtree masses, constraint weights) follow the new inertias.
  mjData* scratch = mj_makeData(model.get());
  mj_setConst(model.get(), scratch);
  mj_deleteData(scratch);
  return model;
}

class MujocoArmBuilder final : public PlantBuilder {
 public:
  const ParameterSchema& schema(ModelRole) const override {
    return mujoco_arm_parameters().schema();
  }

  PlantModels build(const nlohmann::json& truth_params,
                    const nlohmann::json& nominal_params) const override {
    PlantModels models{std::make_unique<MujocoModel>(load_model(truth_params, "true")),
                       std::make_unique<MujocoModel>(load_model(nominal_params, "nominal")),
                       nullptr, 0.0};
    require_same_dof(models);
    return models;
  }
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_PLANT(ctrlbench::MujocoArmBuilder, "mujoco-arm",
                         "an arm from an MJCF file, true dynamics integrated by MuJoCo")
