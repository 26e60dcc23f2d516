// "planted-violation": a controller whose declared settling bound is broken only inside a small
// region of initial errors, of known size, for the falsifier's tests (tests/falsification/). It is
// computed torque on the nominal model, u = M0(q) (ddqd - kd de - kp e) + C0 dq + G0, critically
// damped (kp = omega^2, kd = 2 omega), engaged at a time tau that depends on the initial error
// e0 = q(0) - qd(0); before it, u = 0 (on an arm without gravity, at rest, e stays e0). With
// d = max_i |e0_i - center_i|:
//   d < radius:            never engaged: e stays e0, the run never settles (a violation);
//   radius <= d < basin:   tau = latest (basin - d) / (basin - radius): the settling time rises
//                          towards the bound as d falls towards the radius, a slope a search can
//                          follow;
//   d >= basin:            engaged at once.
// `latest` plus the slowest settling of the critically damped response from the box's largest
// error stays under the bound, so the bound holds everywhere outside the region: a cube of side
// 2 radius, whose volume fraction of the search box the tests know.
#include <algorithm>
#include <cmath>
#include <optional>

#include <controllers/nominal_dynamics.hpp>
#include <core/control/controller_base.hpp>
#include <core/params/parameter_binding.hpp>

namespace {

using namespace ctrlbench;

class PlantedViolation final : public CopyableController<PlantedViolation> {
 public:
  std::string name() const override { return "planted-violation"; }

  static const ParameterBinding<PlantedViolation>& parameters() {
    static const auto kParameters =
        ParameterBinding<PlantedViolation>()
            .joint_vector("center", &PlantedViolation::center_, 0.0, Range::any(), "rad",
                          "the centre of the region of initial errors that breaks the bound")
            .number("radius", &PlantedViolation::radius_, 0.07, Range::greater_than(0.0), "rad",
                    "half the side of the region")
            .number("basin", &PlantedViolation::basin_, 0.6, Range::greater_than(0.0), "rad",
                    "where the engagement starts to be delayed")
            .number("latest", &PlantedViolation::latest_, 1.2, Range::at_least(0.0), "s",
                    "the latest engagement outside the region")
            .number("omega", &PlantedViolation::omega_, 10.0, Range::greater_than(0.0), "rad/s",
                    "natural frequency of the engaged error dynamics")
            .number("bound", &PlantedViolation::bound_, 2.0, Range::greater_than(0.0), "s",
                    "the declared settling bound");
    return kParameters;
  }

  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override {
    parameters().assign(params, *this);
    dynamics_.configure(nominal);
    acceleration_ = Vector::Zero(nominal.dof());
  }

  SettlingBound declared_bound() const override {
    return {SettlingBound::Kind::kPredefined, bound_,
            "a test: the bound holds except for initial errors within `radius` of `center`"};
  }

  Eigen::Index state_size() const override { return 0; }
  void initial_state(VectorRef) const override {}

  void compute(const ControllerInput& in, ControllerOutput& out) const override {
    if (!engagement_) {
      // The first call is at t = 0, at the initial state.
      double d = 0.0;
      for (Eigen::Index i = 0; i < center_.size(); ++i) {
        d = std::max(d, std::abs(in.q[i] - in.reference.qd[i] - center_[i]));
      }
      engagement_ = d < radius_   ? INFINITY
                    : d >= basin_ ? 0.0
                                  : latest_ * (basin_ - d) / (basin_ - radius_);
    }
    if (in.t < *engagement_) {
      out.torque.setZero();
      return;
    }
    const double kp = omega_ * omega_, kd = 2.0 * omega_;
    for (Eigen::Index i = 0; i < center_.size(); ++i) {
      acceleration_[i] = in.reference.ddqd[i] - kd * (in.dq[i] - in.reference.dqd[i]) -
                         kp * (in.q[i] - in.reference.qd[i]);
    }
    dynamics_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
  }

 private:
  Vector center_;
  double radius_ = 0.07, basin_ = 0.6, latest_ = 1.2, omega_ = 10.0, bound_ = 2.0;
  NominalDynamics dynamics_;
  mutable Vector acceleration_;
  mutable std::optional<double> engagement_;  ///< decided at the first call, for the whole run
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(PlantedViolation, "planted-violation",
                              "test: a declared bound broken only in a small region");
