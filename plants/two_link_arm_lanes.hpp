// The two-link arm's forward dynamics (plants/two_link_arm.hpp) for up to kMaxLanes runs at once:
// the same closed form, term for term, over one array per constant, so that it compiles to
// vector arithmetic across the lanes, and the sines and cosines of every lane's angles taken in
// one pass of the process's math kernels (four entries per call with the wide ones).
#pragma once

#include <array>

#include "core/model/lane_dynamics.hpp"
#include "plants/two_link_arm.hpp"

namespace ctrlbench {

class TwoLinkArmLanes final : public LaneDynamics {
 public:
  /// Lane k follows arms[k] (at most kMaxLanes).
  explicit TwoLinkArmLanes(std::span<const TwoLinkArm* const> arms);

  Eigen::Index dof() const override { return 2; }
  void forward_dynamics(int active, const double* q, const double* dq, const double* tau,
                        double* ddq) const override;

 private:
  /// Each lane's arm, one array per constant (structure of arrays), so that the closed form
  /// runs over the lanes as vector arithmetic: the same operations per lane, so the same values.
  struct LaneConstants {
    std::array<double, kMaxLanes> m11{}, m22{}, m2l2l2{}, m2l1l2{}, g1{}, g2{};
  };
  LaneConstants lanes_;
};

}  // namespace ctrlbench
