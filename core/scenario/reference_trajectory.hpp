// Desired joint trajectories qd(t), dqd(t), ddqd(t), registered by name.
#pragma once

#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"
#include "core/registry.hpp"
#include "core/types.hpp"

namespace ctrlbench {

class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;
  virtual const ParameterSchema& schema() const = 0;
  /// Reads resolved parameters; throws InputError if the trajectory does not fit `dof` joints.
  virtual void configure(const nlohmann::json& params, Eigen::Index dof) = 0;
  /// Writes qd, dqd, ddqd at time t into `out` (already sized). Allocation-free.
  virtual void evaluate(double t, ReferenceSample& out) const = 0;
};

using ReferenceRegistry = Registry<ReferenceTrajectory>;

}  // namespace ctrlbench

#define CTRLBENCH_REGISTER_REFERENCE(Type, name, summary) \
  CTRLBENCH_REGISTER_COMPONENT(::ctrlbench::ReferenceTrajectory, Type, name, summary)
