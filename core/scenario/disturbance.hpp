// External joint torque disturbances d(t, q, dq) of (1), registered by name.
#pragma once

#include <nlohmann/json.hpp>

#include "core/params/parameter_schema.hpp"
#include "core/registry.hpp"
#include "core/types.hpp"

namespace ctrlbench {

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  virtual const ParameterSchema& schema() const = 0;
  virtual void configure(const nlohmann::json& params, Eigen::Index dof) = 0;
  /// Writes d into `out` (dof entries). Allocation-free: it runs inside the ODE right-hand side.
  virtual void evaluate(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
                        VectorRef out) const = 0;
  /// False when d depends on t alone: the simulator may then reuse d at a time it has seen.
  virtual bool depends_on_state() const { return true; }
};

using DisturbanceRegistry = Registry<Disturbance>;

}  // namespace ctrlbench

#define CTRLBENCH_REGISTER_DISTURBANCE(Type, name, summary) \
  CTRLBENCH_REGISTER_COMPONENT(::ctrlbench::Disturbance, Type, name, summary)
