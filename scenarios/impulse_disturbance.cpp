// impulse: a rectangular pulse of area `magnitude` [N m s] and width `width` from `time`, on one
// joint.
#include "core/params/parameter_binding.hpp"
#include "core/scenario/disturbance.hpp"
#include "core/scenario/dof_check.hpp"

namespace ctrlbench {
namespace {

class ImpulseDisturbance final : public Disturbance {
 public:
  bool depends_on_state() const override { return false; }

  const ParameterSchema& schema() const override { return parameters().schema(); }
  void configure(const nlohmann::json& params, Eigen::Index dof) override {
    parameters().assign(params, *this);
    joint_ = joint_index(joint_number_, dof);
    height_ = magnitude_ / width_;
  }
  void evaluate(double t, const ConstVectorRef&, const ConstVectorRef&,
                VectorRef out) const override {
    out.setZero();
    if (t >= time_ && t < time_ + width_) out[joint_] = height_;
  }

 private:
  static const ParameterBinding<ImpulseDisturbance>& parameters() {
    using Self = ImpulseDisturbance;
    static const auto kParameters =
        ParameterBinding<Self>()
            .integer("joint", &Self::joint_number_, 1, Range::at_least(1),
                     "joint it acts on, 1-based")
            .number("magnitude", &Self::magnitude_, 1.0, Range::any(), "N m s", "area of the pulse")
            .number("time", &Self::time_, 1.0, Range::at_least(0.0), "s", "when it starts")
            .number("width", &Self::width_, 1e-2, Range::greater_than(0.0), "s",
                    "duration; keep it several integrator steps long");
    return kParameters;
  }

  long long joint_number_ = 0;  ///< 1-based, as given
  Eigen::Index joint_ = 0;      ///< 0-based
  double magnitude_ = 0.0, time_ = 0.0, width_ = 0.0, height_ = 0.0;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::ImpulseDisturbance, "impulse",
                               "a short rectangular pulse of given area on one joint")
