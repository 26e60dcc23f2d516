// Per-joint sinusoid qd_i = offset_i + amplitude_i sin(2 pi f_i t + phase_i), derivatives exact.
#include <cmath>
#include <numbers>

#include "core/params/parameter_binding.hpp"
#include "core/scenario/reference_trajectory.hpp"

namespace ctrlbench {
namespace {

class SinusoidReference final : public ReferenceTrajectory {
 public:
  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, Eigen::Index) override {
    parameters().assign(params, *this);
    omega_ = 2.0 * std::numbers::pi * frequency_;
  }

  void evaluate(double t, ReferenceSample& out) const override {
    for (Eigen::Index i = 0; i < offset_.size(); ++i) {
      const double angle = omega_[i] * t + phase_[i];
      const double s = std::sin(angle);
      const double c = std::cos(angle);
      out.qd[i] = offset_[i] + amplitude_[i] * s;
      out.dqd[i] = amplitude_[i] * omega_[i] * c;
      out.ddqd[i] = -amplitude_[i] * omega_[i] * omega_[i] * s;
    }
  }

 private:
  static const ParameterBinding<SinusoidReference>& parameters() {
    using Self = SinusoidReference;
    static const auto kParameters =
        ParameterBinding<Self>()
            .joint_vector("offset", &Self::offset_, 0.0, Range::any(), "rad",
                          "centre of the oscillation")
            .joint_vector("amplitude", &Self::amplitude_, 0.5, Range::any(), "rad",
                          "amplitude per joint")
            .joint_vector("frequency", &Self::frequency_, 0.2, Range::at_least(0.0), "Hz",
                          "frequency per joint")
            .joint_vector("phase", &Self::phase_, 0.0, Range::any(), "rad", "phase per joint");
    return kParameters;
  }

  Vector offset_, amplitude_, frequency_, omega_, phase_;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_REFERENCE(ctrlbench::SinusoidReference, "sinusoid",
                             "offset + amplitude sin(2 pi f t + phase), per joint")
