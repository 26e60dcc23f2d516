#include "plants/two_link_arm_lanes.hpp"

#include "core/math/math_kernels.hpp"

namespace ctrlbench {

TwoLinkArmLanes::TwoLinkArmLanes(std::span<const TwoLinkArm* const> arms) {
  for (std::size_t k = 0; k < arms.size() && k < static_cast<std::size_t>(kMaxLanes); ++k) {
    const TwoLinkArm::Constants& c = arms[k]->constants();
    lanes_.m11[k] = c.m11;
    lanes_.m22[k] = c.m22;
    lanes_.m2l2l2[k] = c.m2l2l2;
    lanes_.m2l1l2[k] = c.m2l1l2;
    lanes_.g1[k] = c.g1;
    lanes_.g2[k] = c.g2;
  }
}

void TwoLinkArmLanes::forward_dynamics(int active, const double* q, const double* dq,
                                       const double* tau, double* ddq) const {
  constexpr int L = kMaxLanes;
  // The sines and cosines of every lane's q1 and q2 (joint-major, as q is): one kernel pass over
  // the 2 * active angles, packed when lanes are empty. Only the active lanes' entries are
  // written and read, so no array is cleared first (clearing them was half of this function).
  alignas(32) double sines[2 * L], cosines[2 * L];
  const math_kernels::KernelTable& kernels = math_kernels::active();
  if (active == L) {
    kernels.sin(q, sines, 2 * L);
    kernels.cos(q, cosines, 2 * L);
  } else {
    alignas(32) double angles[2 * L], packed_sines[2 * L], packed_cosines[2 * L];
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
  // TwoLinkArm's closed form over the active lanes, from one array per constant: the compiler
  // makes it vector arithmetic, the same operations per lane and so the same values.
  for (int k = 0; k < active; ++k) {
    const TwoLinkArm::Constants c{lanes_.m11[k],    lanes_.m22[k], lanes_.m2l2l2[k],
                                  lanes_.m2l1l2[k], lanes_.g1[k],  lanes_.g2[k]};
    const TwoLinkArm::Terms t =
        TwoLinkArm::terms(c, sines[k], cosines[k], sines[L + k], cosines[L + k], dq[k], dq[L + k]);
    TwoLinkArm::accelerations(t, tau[k], tau[L + k], ddq[k], ddq[L + k]);
  }
}

}  // namespace ctrlbench
