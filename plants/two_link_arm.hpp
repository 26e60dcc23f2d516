// The two-link arm of Section 4 of the paper (Figure 1): point masses m1, m2 at the ends of links
// of length l1, l2, rotor inertias J1, J2, joint angles measured from the horizontal.
//   m11 = (m1 + m2) l1^2 + m2 l2^2 + 2 m2 l1 l2 cos q2 + J1
//   m12 = m21 = m2 l2^2 + m2 l1 l2 cos q2,   m22 = m2 l2^2 + J2
//   c11 = -m2 l1 l2 sin q2 dq2,  c12 = -m2 l1 l2 sin q2 (dq1 + dq2),  c21 = m2 l1 l2 sin q2 dq1,
//   c22 = 0
//   g1 = (m1 + m2) l1 g cos q1 + m2 l2 g cos(q1 + q2),  g2 = m2 l2 g cos(q1 + q2)
// Potential energy P = (m1 + m2) g l1 sin q1 + m2 g l2 sin(q1 + q2), so that G = dP/dq.
#pragma once

#include "core/model/lane_dynamics.hpp"
#include "core/model/rigid_body_model.hpp"

namespace ctrlbench {

struct TwoLinkArmParameters {
  double l1 = 1.0;  ///< m
  double l2 = 0.8;  ///< m
  double m1 = 1.5;  ///< kg (the paper's nominal value; the true arm has 1.2)
  double m2 = 0.5;  ///< kg (nominal; true 0.4)
  double j1 = 5.0;  ///< kg m^2
  double j2 = 5.0;  ///< kg m^2
  double g = 9.8;   ///< m/s^2

  static TwoLinkArmParameters paper_nominal() { return {}; }
  static TwoLinkArmParameters paper_true() {
    TwoLinkArmParameters p;
    p.m1 = 1.2;
    p.m2 = 0.4;
    return p;
  }
};

class TwoLinkArm final : public RigidBodyModel, public LaneCapableModel {
 public:
  explicit TwoLinkArm(const TwoLinkArmParameters& p);

  Eigen::Index dof() const override { return 2; }
  void mass_matrix(const ConstVectorRef& q, MatrixRef mass) const override;
  void coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                       MatrixRef coriolis) const override;
  void coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq, const ConstVectorRef& v,
                        VectorRef out) const override;
  void gravity(const ConstVectorRef& q, VectorRef gravity) const override;
  double potential_energy(const ConstVectorRef& q) const override;
  std::unique_ptr<RigidBodyModel> clone() const override;

  DirectMethods direct_methods() const override {
    return {.inverse_dynamics = true, .forward_dynamics = true};
  }
  /// The closed forms above in one pass: sin and cos of both joints by one two-lane call each
  /// (core/math/vector_math.hpp), cos(q1 + q2) by its addition formula. Never fails.
  SolverStatus inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& a, VectorRef tau) const override;
  /// ddq by Cramer's rule on the 2x2 M (det M = m11 m22 - m12^2 > 0 since M is SPD). Never fails.
  SolverStatus forward_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                const ConstVectorRef& tau, VectorRef ddq) const override;

  const TwoLinkArmParameters& parameters() const { return p_; }

  /// The configuration-independent products the closed form uses.
  struct Constants {
    double m11;     ///< (m1 + m2) l1^2 + m2 l2^2 + J1
    double m22;     ///< m2 l2^2 + J2
    double m2l2l2;  ///< m2 l2^2
    double m2l1l2;  ///< m2 l1 l2
    double g1;      ///< (m1 + m2) l1 g
    double g2;      ///< m2 l2 g
  };
  const Constants& constants() const { return constants_; }

  /// M, C dq and G at one state.
  struct Terms {
    double m11, m12, m22, bias1, bias2;  ///< bias = C dq + G
  };
  /// The closed form above from the sines and cosines of q1, q2 (shared with the lanes,
  /// plants/two_link_arm_lanes.hpp, so both compute the same numbers).
  static Terms terms(const Constants& c, double s1, double c1, double s2, double c2, double dq1,
                     double dq2) {
    const double c12 = c1 * c2 - s1 * s2;
    const double h = c.m2l1l2 * s2;
    const double g12 = c.g2 * c12;
    return {.m11 = c.m11 + 2.0 * c.m2l1l2 * c2,
            .m12 = c.m2l2l2 + c.m2l1l2 * c2,
            .m22 = c.m22,
            .bias1 = -h * dq2 * dq1 - h * (dq1 + dq2) * dq2 + c.g1 * c1 + g12,
            .bias2 = h * dq1 * dq1 + g12};
  }
  /// ddq = M^-1 (tau - bias), by the 2 x 2 inverse.
  static void accelerations(const Terms& t, double tau1, double tau2, double& ddq1, double& ddq2) {
    const double r1 = tau1 - t.bias1, r2 = tau2 - t.bias2;
    const double inverse_det = 1.0 / (t.m11 * t.m22 - t.m12 * t.m12);
    ddq1 = (t.m22 * r1 - t.m12 * r2) * inverse_det;
    ddq2 = (t.m11 * r2 - t.m12 * r1) * inverse_det;
  }

  /// Lanes of two-link arms (plants/two_link_arm_lanes.hpp); null if a model is another kind.
  std::unique_ptr<LaneDynamics> lane_dynamics(
      std::span<const RigidBodyModel* const> models) const override;

 private:
  Terms terms(const ConstVectorRef& q, const ConstVectorRef& dq) const;

  TwoLinkArmParameters p_;
  Constants constants_;  ///< formed once
};

}  // namespace ctrlbench
