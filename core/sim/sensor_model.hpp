// What the controller measures in sampled-data mode, instead of the true joint state:
//   q~  = quantise(q + n_q),                 n_q ~ N(0, position_noise^2), encoder resolution
//   dq~ = dq + n_dq                          (velocity "measured"), or
//   dq~ = low-pass((q~_k - q~_(k-1)) / Tc)   (velocity "finite-difference", first-order filter)
// and the pair delivered `delay` control periods late. All noise comes from one std::mt19937_64
// seeded by `seed`, drawn in a fixed order, so the same seed gives the same measurements.
// Buffers are sized at construction: measure() allocates nothing.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/params/name_table.hpp"
#include "core/types.hpp"

namespace ctrlbench {

/// Where the controller's dq comes from.
enum class VelocitySource {
  kMeasured,          ///< a velocity sensor (with velocity_noise)
  kFiniteDifference,  ///< a filtered finite difference of the measured q
};
inline constexpr NameTable<VelocitySource, 2> kVelocitySourceNames{
    {{VelocitySource::kMeasured, "measured"},
     {VelocitySource::kFiniteDifference, "finite-difference"}}};

struct SensorSettings {
  std::vector<double> position_noise;  ///< std per joint [rad]; empty: none
  std::vector<double> velocity_noise;  ///< std per joint [rad/s]; empty: none
  double position_resolution = 0.0;    ///< encoder step [rad]; 0: none
  VelocitySource velocity = VelocitySource::kMeasured;
  double velocity_filter_cutoff = 50.0;  ///< Hz, for the finite difference
  long long delay_periods = 0;           ///< measurement delay in control periods
  std::uint64_t seed = 1;

  bool ideal() const {
    return position_noise.empty() && velocity_noise.empty() && position_resolution == 0.0 &&
           velocity == VelocitySource::kMeasured && delay_periods == 0;
  }
};

class SensorModel {
 public:
  SensorModel(const SensorSettings& settings, Eigen::Index dof, double control_period);

  /// One measurement at a control instant from the true state; writes what the controller sees.
  void measure(const ConstVectorRef& q, const ConstVectorRef& dq, VectorRef q_measured,
               VectorRef dq_measured);

 private:
  SensorSettings settings_;
  double period_;
  double filter_gain_;  ///< first-order low-pass: y += a (x - y), a = Tc / (Tc + 1/(2 pi fc))
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vector position_noise_, velocity_noise_;
  Vector q_now_, dq_now_, q_previous_, filtered_velocity_;
  Matrix history_;  ///< ring buffer, one row [q~; dq~] per period, delay + 1 rows
  long long count_ = 0;
};

}  // namespace ctrlbench
