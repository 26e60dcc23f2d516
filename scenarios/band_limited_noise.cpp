// band-limited-noise: per joint, a sum of `components` sinusoids with frequencies uniform in
// (0, cutoff], random phases and equal amplitudes scaled to the requested RMS, drawn once from
// `seed` (std::mt19937_64). It is band-limited and smooth by construction, so every Runge-Kutta
// stage sees the same signal, and the same seed gives the same noise.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "core/params/parameter_binding.hpp"
#include "core/scenario/disturbance.hpp"

namespace ctrlbench {
namespace {

class BandLimitedNoise final : public Disturbance {
 public:
  bool depends_on_state() const override { return false; }

  const ParameterSchema& schema() const override { return parameters().schema(); }
  void configure(const nlohmann::json& params, Eigen::Index dof) override {
    parameters().assign(params, *this);
    std::mt19937_64 rng(seed_);
    std::uniform_real_distribution<double> frequency(0.0, cutoff_);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    omega_.resize(dof, components_);
    phase_.resize(dof, components_);
    for (Eigen::Index i = 0; i < dof; ++i) {
      for (Eigen::Index k = 0; k < components_; ++k) {
        omega_(i, k) = 2.0 * std::numbers::pi * (cutoff_ - frequency(rng));  // in (0, cutoff]
        phase_(i, k) = phase(rng);
      }
    }
    // Each unit sinusoid has mean square 1/2: equal amplitudes sqrt(2/N) give RMS 1.
    amplitude_ = rms_ * std::sqrt(2.0 / static_cast<double>(components_));
  }
  void evaluate(double t, const ConstVectorRef&, const ConstVectorRef&,
                VectorRef out) const override {
    for (Eigen::Index i = 0; i < omega_.rows(); ++i) {
      double sum = 0.0;
      for (Eigen::Index k = 0; k < components_; ++k)
        sum += std::sin(omega_(i, k) * t + phase_(i, k));
      out[i] = amplitude_[i] * sum;
    }
  }

 private:
  static const ParameterBinding<BandLimitedNoise>& parameters() {
    using Self = BandLimitedNoise;
    static const auto kParameters = ParameterBinding<Self>()
                                        .joint_vector("rms", &Self::rms_, 0.1, Range::at_least(0.0),
                                                      "N m", "RMS value per joint")
                                        .number("cutoff", &Self::cutoff_, 20.0,
                                                Range::greater_than(0.0), "Hz", "highest frequency")
                                        .integer("components", &Self::components_, 64,
                                                 Range::closed(1, 4096), "sinusoids per joint")
                                        .integer("seed", &Self::seed_, 1, Range::at_least(0),
                                                 "seed of the frequencies and phases");
    return kParameters;
  }

  Vector rms_;
  double cutoff_ = 0.0;
  Eigen::Index components_ = 0;
  std::uint64_t seed_ = 0;
  Matrix omega_, phase_;
  Vector amplitude_;
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_DISTURBANCE(ctrlbench::BandLimitedNoise, "band-limited-noise",
                               "seeded sum of random-phase sinusoids below a cut-off frequency")
