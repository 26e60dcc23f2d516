// Smooth point-to-point move with the minimum-jerk quintic s(u) = 10u^3 - 15u^4 + 6u^5,
// u = (t - t_start)/duration clamped to [0, 1]: zero velocity and acceleration at both ends.
#include <algorithm>

#include "core/params/parameter_binding.hpp"
#include "core/scenario/reference_trajectory.hpp"

namespace ctrlbench {
namespace {

class QuinticReference final : public ReferenceTrajectory {
 public:
  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, Eigen::Index) override {
    parameters().assign(params, *this);
    delta_ = q_goal_ - q_start_;
  }

  void evaluate(double t, ReferenceSample& out) const override {
    const double u = std::clamp((t - t_start_) / duration_, 0.0, 1.0);
    const bool moving = u > 0.0 && u < 1.0;
    const double u2 = u * u;
    const double s = u2 * u * (10.0 + u * (-15.0 + 6.0 * u));
    const double ds = moving ? u2 * (30.0 + u * (-60.0 + 30.0 * u)) / duration_ : 0.0;
    const double dds =
        moving ? u * (60.0 + u * (-180.0 + 120.0 * u)) / (duration_ * duration_) : 0.0;
    out.qd = q_start_ + s * delta_;
    out.dqd = ds * delta_;
    out.ddqd = dds * delta_;
  }

 private:
  static const ParameterBinding<QuinticReference>& parameters() {
    using Self = QuinticReference;
    static const auto kParameters =
        ParameterBinding<Self>()
            .joint_vector("q_start", &Self::q_start_, nlohmann::json(), Range::any(), "rad",
                          "start configuration")
            .joint_vector("q_goal", &Self::q_goal_, nlohmann::json(), Range::any(), "rad",
                          "goal configuration")
            .number("t_start", &Self::t_start_, 0.0, Range::at_least(0.0), "s",
                    "time the move begins")
            .number("duration", &Self::duration_, 2.0, Range::greater_than(0.0), "s",
                    "length of the move");
    return kParameters;
  }

  Vector q_start_, q_goal_, delta_;
  double t_start_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_REFERENCE(ctrlbench::QuinticReference, "quintic",
                             "minimum-jerk point-to-point move from q_start to q_goal")
