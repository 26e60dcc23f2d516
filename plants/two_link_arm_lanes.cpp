#include "plants/two_link_arm_lanes.hpp"

#include "core/math/math_kernels.hpp"

namespace ctrlbench {

TwoLinkArmLanes::TwoLinkArmLanes(std::span<const TwoLinkArm* const> arms) {
  for (std::size_t k = 0; k < arms.size() && k < lanes_.size(); ++k) {
    lanes_[k] = arms[k]->constants();
  }
}

void TwoLinkArmLanes::forward_dynamics(int active, const double* q, const double* dq,
                                       const double* tau, double* ddq) const {
  constexpr int L = kMaxLanes;
  // The sines and cosines of every lane's q1 and q2 (joint-major, as q is): one kernel pass over
  // the 2 * active angles, packed when lanes are empty.
  alignas(32) double sines[2 * L] = {}, cosines[2 * L] = {};
  const math_kernels::KernelTable& kernels = math_kernels::active();
  if (active == L) {
    kernels.sin(q, sines, 2 * L);
    kernels.cos(q, cosines, 2 * L);
  } else {
    double angles[2 * L] = {}, packed_sines[2 * L], packed_cosines[2 * L];
    for (int k = 0; k < active; ++k) {
      angles[k] = q[k];
      angles[active + k] = q[L + k];
    }
    kernels.sin(angles, packed_sines, 2 * active);
    kernels.cos(angles, packed_cosines, 2 * active);
    for (int k = 0; k < active; ++k) {
      sines[k] = packed_sines[k];
      sines[L + k] = packed_sines[active + k];
      cosines[k] = packed_cosines[k];
      cosines[L + k] = packed_cosines[active + k];
    }
  }
  // TwoLinkArm's closed form, lane by lane.
  for (int k = 0; k < active; ++k) {
    const TwoLinkArm::Terms t =
        TwoLinkArm::terms(lanes_[static_cast<std::size_t>(k)], sines[k], cosines[k], sines[L + k],
                          cosines[L + k], dq[k], dq[L + k]);
    TwoLinkArm::accelerations(t, tau[k], tau[L + k], ddq[k], ddq[L + k]);
  }
}

}  // namespace ctrlbench
