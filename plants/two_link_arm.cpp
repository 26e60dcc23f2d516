#include "plants/two_link_arm.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/math/vector_math.hpp"
#include "core/model/plant_builder.hpp"
#include "core/params/parameter_binding.hpp"
#include "plants/two_link_arm_lanes.hpp"

namespace ctrlbench {

TwoLinkArm::TwoLinkArm(const TwoLinkArmParameters& p)
    : p_(p),
      constants_{.m11 = (p.m1 + p.m2) * p.l1 * p.l1 + p.m2 * p.l2 * p.l2 + p.j1,
                 .m22 = p.m2 * p.l2 * p.l2 + p.j2,
                 .m2l2l2 = p.m2 * p.l2 * p.l2,
                 .m2l1l2 = p.m2 * p.l1 * p.l2,
                 .g1 = (p.m1 + p.m2) * p.l1 * p.g,
                 .g2 = p.m2 * p.l2 * p.g} {}

namespace {

/// The sines and cosines of the angles this thread asked for last. In one right-hand side the
/// controller's nominal arm and the true arm evaluate the same measured angles: the second asks
/// for what the first computed, and gets it without the two calls. Keyed by the angles' bits (so
/// -0 and +0, whose sines differ in sign, are different keys, and a NaN never matches), the
/// values are those the calls give, so nothing downstream changes by a bit. Initial-exec TLS: a
/// fixed offset from the thread pointer, no allocation on first use.
struct AngleTrigonometry {
  std::uint64_t angle_bits[2] = {~std::uint64_t{0}, ~std::uint64_t{0}};  // a NaN's bits
  double sines[2] = {0.0, 0.0};
  double cosines[2] = {0.0, 0.0};
};
[[gnu::tls_model("initial-exec")]] constinit thread_local AngleTrigonometry t_last_angles;

const AngleTrigonometry& trigonometry_of(double q0, double q1) {
  AngleTrigonometry& last = t_last_angles;
  const auto b0 = std::bit_cast<std::uint64_t>(q0), b1 = std::bit_cast<std::uint64_t>(q1);
  if (last.angle_bits[0] != b0 || last.angle_bits[1] != b1) {
    // sin and cos of both joints, two lanes per call.
    const double angles[2] = {q0, q1};
    vector_math::sin_each(angles, last.sines, 2);
    vector_math::cos_each(angles, last.cosines, 2);
    last.angle_bits[0] = b0;
    last.angle_bits[1] = b1;
  }
  return last;
}

}  // namespace

TwoLinkArm::Terms TwoLinkArm::terms(const ConstVectorRef& q, const ConstVectorRef& dq) const {
  const AngleTrigonometry& trig = trigonometry_of(q[0], q[1]);
  return terms(constants_, trig.sines[0], trig.cosines[0], trig.sines[1], trig.cosines[1], dq[0],
               dq[1]);
}

SolverStatus TwoLinkArm::inverse_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                          const ConstVectorRef& a, VectorRef tau) const {
  const Terms t = terms(q, dq);
  tau[0] = t.m11 * a[0] + t.m12 * a[1] + t.bias1;
  tau[1] = t.m12 * a[0] + t.m22 * a[1] + t.bias2;
  return {};
}

SolverStatus TwoLinkArm::forward_dynamics(const ConstVectorRef& q, const ConstVectorRef& dq,
                                          const ConstVectorRef& tau, VectorRef ddq) const {
  accelerations(terms(q, dq), tau[0], tau[1], ddq[0], ddq[1]);
  return {};
}

void TwoLinkArm::mass_matrix(const ConstVectorRef& q, MatrixRef mass) const {
  const double c2 = std::cos(q[1]);
  mass(0, 0) = constants_.m11 + 2.0 * constants_.m2l1l2 * c2;
  mass(0, 1) = constants_.m2l2l2 + constants_.m2l1l2 * c2;
  mass(1, 0) = mass(0, 1);
  mass(1, 1) = constants_.m22;
}

void TwoLinkArm::coriolis_matrix(const ConstVectorRef& q, const ConstVectorRef& dq,
                                 MatrixRef coriolis) const {
  const double h = constants_.m2l1l2 * std::sin(q[1]);
  coriolis(0, 0) = -h * dq[1];
  coriolis(0, 1) = -h * (dq[0] + dq[1]);
  coriolis(1, 0) = h * dq[0];
  coriolis(1, 1) = 0.0;
}

void TwoLinkArm::coriolis_product(const ConstVectorRef& q, const ConstVectorRef& dq,
                                  const ConstVectorRef& v, VectorRef out) const {
  const double h = constants_.m2l1l2 * std::sin(q[1]);
  out[0] = -h * dq[1] * v[0] - h * (dq[0] + dq[1]) * v[1];
  out[1] = h * dq[0] * v[0];
}

void TwoLinkArm::gravity(const ConstVectorRef& q, VectorRef gravity) const {
  const double c12 = std::cos(q[0] + q[1]);
  gravity[0] = constants_.g1 * std::cos(q[0]) + constants_.g2 * c12;
  gravity[1] = constants_.g2 * c12;
}

double TwoLinkArm::potential_energy(const ConstVectorRef& q) const {
  return (p_.m1 + p_.m2) * p_.g * p_.l1 * std::sin(q[0]) +
         p_.m2 * p_.g * p_.l2 * std::sin(q[0] + q[1]);
}

std::unique_ptr<LaneDynamics> TwoLinkArm::lane_dynamics(
    std::span<const RigidBodyModel* const> models) const {
  std::array<const TwoLinkArm*, kMaxLanes> arms{};
  if (models.size() > arms.size()) return nullptr;
  for (std::size_t k = 0; k < models.size(); ++k) {
    arms[k] = dynamic_cast<const TwoLinkArm*>(models[k]);
    if (arms[k] == nullptr) return nullptr;
  }
  return std::make_unique<TwoLinkArmLanes>(std::span(arms.data(), models.size()));
}

std::unique_ptr<RigidBodyModel> TwoLinkArm::clone() const {
  return std::make_unique<TwoLinkArm>(*this);
}

namespace {

/// The parameters with the defaults `d`: the paper's true arm or its nominal model, whose values
/// TwoLinkArmParameters declares.
ParameterBinding<TwoLinkArmParameters> two_link_parameters(const TwoLinkArmParameters& d) {
  using P = TwoLinkArmParameters;
  return ParameterBinding<P>()
      .number("l1", &P::l1, d.l1, Range::greater_than(0.0), "m", "length of link 1")
      .number("l2", &P::l2, d.l2, Range::greater_than(0.0), "m", "length of link 2")
      .number("m1", &P::m1, d.m1, Range::greater_than(0.0), "kg", "point mass at the end of link 1")
      .number("m2", &P::m2, d.m2, Range::greater_than(0.0), "kg", "point mass at the end of link 2")
      .number("J1", &P::j1, d.j1, Range::at_least(0.0), "kg m^2", "rotor inertia of joint 1")
      .number("J2", &P::j2, d.j2, Range::at_least(0.0), "kg m^2", "rotor inertia of joint 2")
      .number("gravity", &P::g, d.g, Range::at_least(0.0), "m/s^2", "gravitational acceleration");
}

const ParameterBinding<TwoLinkArmParameters>& parameters(ModelRole role) {
  static const auto kTruth = two_link_parameters(TwoLinkArmParameters::paper_true());
  static const auto kNominal = two_link_parameters(TwoLinkArmParameters::paper_nominal());
  return role == ModelRole::kTruth ? kTruth : kNominal;
}

class TwoLinkArmBuilder final : public PlantBuilder {
 public:
  const ParameterSchema& schema(ModelRole role) const override { return parameters(role).schema(); }

  PlantModels build(const nlohmann::json& truth_params,
                    const nlohmann::json& nominal_params) const override {
    return {std::make_unique<TwoLinkArm>(parameters(ModelRole::kTruth).values(truth_params)),
            std::make_unique<TwoLinkArm>(parameters(ModelRole::kNominal).values(nominal_params)),
            nullptr, 0.0};
  }

  /// The arm's links are point masses, so a payload is one more point mass at the tip of link 2:
  /// m2 grows by its mass. An offset or a rotational inertia has no place in this model.
  std::unique_ptr<RigidBodyModel> build_with_payload(const nlohmann::json& truth_params,
                                                     const Payload& payload) const override {
    if (!payload.com.isZero() || !payload.inertia.isZero()) {
      throw InputError("", "payload",
                       "the two-link arm's links are point masses: its payload is a point mass at "
                       "the tip of link 2, with com [0, 0, 0] and inertia [0, 0, 0]");
    }
    TwoLinkArmParameters p = parameters(ModelRole::kTruth).values(truth_params);
    p.m2 += payload.mass;
    return std::make_unique<TwoLinkArm>(p);
  }
};

}  // namespace
}  // namespace ctrlbench

CTRLBENCH_REGISTER_PLANT(ctrlbench::TwoLinkArmBuilder, "two-link-arm",
                         "the paper's two-link arm (Section 4); true masses 1.2/0.4 kg, "
                         "nominal 1.5/0.5 kg")
