// state-dependent: d_i = position_gain_i sin(q_i) + velocity_gain_i dq_i.
#include <cmath>

#include "core/params/parameter_binding.hpp"
#include "core/scenario/disturbance.hpp"

namespace ctrlbench {
namespace {

class StateDependentDisturbance final : public Disturbance {
 public:
  const ParameterSchema& schema() const override { return parameters().schema(); }
  void configure(const nlohmann::json& params, Eigen::Index) override {
    parameters().assign(params, *this);
  }
  void evaluate(double, const ConstVectorRef& q, const ConstVectorRef& dq,
                VectorRef out) const override {
    out = position_gain_.cwiseProduct(q.array().sin().matrix()) + velocity_gain_.cwiseProduct(dq);
  }

 private:
  static const ParameterBinding<StateDependentDisturbance>& parameters() {
    using Self = StateDependentDisturbance;
    static const auto kParameters =
        ParameterBinding<Self>()
            .joint_vector("position_gain", &Self::position_gain_, 0.0, Range::any(), "N m",
                          "coefficient of sin(q_i)")
            .joint_vector("velocity_gain", &Self::velocity_gain_, 0.0, Range::any(), "N m s/rad",
                          "coefficient of dq_i");
    return kParameters;
  }

  Vector position_gain_, velocity_gain_;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::StateDependentDisturbance, "state-dependent",
                               "position_gain sin(q) + velocity_gain dq, per joint")
