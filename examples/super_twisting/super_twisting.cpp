// "super-twisting": second-order sliding mode by the super-twisting algorithm (A. Levant,
// "Sliding order and sliding accuracy in sliding mode control", Int. J. Control 58(6), 1993;
// Lyapunov gains after J. A. Moreno and M. Osorio, "Strict Lyapunov functions for the
// super-twisting algorithm", IEEE TAC 57(4), 2012), on the nominal inverse dynamics:
//   e = q - qd,  s = de + Lambda e
//   u = M0(q) (ddqd - Lambda de - k1 sig^(1/2)(s) + w) + C0(q,dq) dq + G0(q)
//   dw/dt = -k2 sign(s)
// The torque is continuous (the discontinuity is integrated into w), which is the point of the
// algorithm: it rejects a Lipschitz matched disturbance without chattering. sign() is replaced by
// sat(s / phi) so that fixed-step integrators see a Lipschitz right-hand side; phi -> 0 recovers
// the discontinuous law. w is the controller's internal state, one entry per joint.
//
// An out-of-tree ctrlbench controller plugin: built with find_package(ctrlbench) and
// ctrlbench_add_controller_plugin(), loaded with --plugin. See README.md.
#include <cmath>

#include <controllers/nominal_dynamics.hpp>
#include <core/control/controller_base.hpp>
#include <core/math/sig.hpp>
#include <core/params/parameter_binding.hpp>

namespace {

using namespace ctrlbench;

class SuperTwisting final : public CopyableController<SuperTwisting> {
 public:
  std::string name() const override { return "super-twisting"; }

  // Each parameter declared once, bound to the member it fills: the framework validates the
  // suite's JSON against the schema, and configure() copies the resolved values in.
  static const ParameterBinding<SuperTwisting>& parameters() {
    static const auto kParameters =
        ParameterBinding<SuperTwisting>()
            .joint_vector("lambda", &SuperTwisting::lambda_, 5.0, Range::greater_than(0.0), "1/s",
                          "surface slope Lambda")
            .joint_vector("k1", &SuperTwisting::k1_, 4.0, Range::greater_than(0.0),
                          "rad^(1/2)/s^(3/2)", "gain of the sig^(1/2)(s) term")
            .joint_vector("k2", &SuperTwisting::k2_, 4.0, Range::greater_than(0.0), "rad/s^3",
                          "gain of the integrated sign(s) term")
            .number("phi", &SuperTwisting::phi_, 1e-3, Range::greater_than(0.0), "rad/s",
                    "width of sat(s / phi), the smoothed sign");
    return kParameters;
  }

  const ParameterSchema& schema() const override { return parameters().schema(); }

  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override {
    parameters().assign(params, *this);
    dynamics_.configure(nominal);
    acceleration_ = Vector::Zero(nominal.dof());  // every buffer sized here, none in compute()
  }

  /// Finite-time reaching of s = 0 for large enough gains (Moreno and Osorio 2012); the time
  /// grows with the initial state, and e then decays exponentially along s = 0.
  SettlingBound declared_bound() const override {
    return {SettlingBound::Kind::kDependsOnInitialState, std::nullopt,
            "Moreno and Osorio 2012: s reaches 0 in finite time, growing with the initial state; "
            "then e -> 0 exponentially with rate lambda"};
  }

  Eigen::Index state_size() const override { return lambda_.size(); }
  void initial_state(VectorRef state) const override { state.setZero(); }
  std::vector<std::string> state_names() const override {
    return indexed_names("w", lambda_.size());
  }

  void compute(const ControllerInput& in, ControllerOutput& out) const override {
    for (Eigen::Index i = 0; i < lambda_.size(); ++i) {
      const double e = in.q[i] - in.reference.qd[i];
      const double de = in.dq[i] - in.reference.dqd[i];
      const double s = de + lambda_[i] * e;
      acceleration_[i] =
          in.reference.ddqd[i] - lambda_[i] * de - k1_[i] * sig(s, 0.5) + in.state[i];
      out.state_derivative[i] = -k2_[i] * sat(s / phi_);
    }
    dynamics_.inverse_dynamics(in.q, in.dq, acceleration_, out.torque);
  }

 private:
  Vector lambda_, k1_, k2_;
  double phi_ = 1e-3;
  NominalDynamics dynamics_;
  mutable Vector acceleration_;
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(SuperTwisting, "super-twisting",
                              "super-twisting second-order sliding mode (Levant 1993)")
