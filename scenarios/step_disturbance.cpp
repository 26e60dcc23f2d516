// step: d_j = amplitude for t >= time, on one joint.
#include "core/params/parameter_binding.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/dof_check.hpp"

namespace ctrlbench {
namespace {

class StepDisturbance final : public Disturbance {
 public:
  bool depends_on_state() const override { return false; }

  const ParameterSchema& schema() const override { return parameters().schema(); }
  void configure(const nlohmann::json& params, Eigen::Index dof) override {
    parameters().assign(params, *this);
    joint_ = joint_index(joint_number_, dof);
  }
  void evaluate(double t, const ConstVectorRef&, const ConstVectorRef&,
                VectorRef out) const override {
    out.setZero();
    if (t >= time_) out[joint_] = amplitude_;
  }

 private:
  static const ParameterBinding<StepDisturbance>& parameters() {
    using Self = StepDisturbance;
    static const auto kParameters =
        ParameterBinding<Self>()
            .integer("joint", &Self::joint_number_, 1, Range::at_least(1),
                     "joint it acts on, 1-based")
            .number("amplitude", &Self::amplitude_, 1.0, Range::any(), "N m", "size of the step")
            .number("time", &Self::time_, 1.0, Range::at_least(0.0), "s", "when it starts");
    return kParameters;
  }

  long long joint_number_ = 0;  ///< 1-based, as given
  Eigen::Index joint_ = 0;      ///< 0-based
  double amplitude_ = 0.0, time_ = 0.0;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::StepDisturbance, "step", "a torque step on one joint")
