// A plugin with two controllers: one whose compute() throws (from t = 0.25 s), one well-behaved.
// check-plugin must fail the first with a [FAIL] line and go on to check the second.
#include <stdexcept>

#include "core/control/controller_base.hpp"

namespace {

const ctrlbench::ParameterSchema& no_parameters() {
  static const ctrlbench::ParameterSchema kSchema;
  return kSchema;
}

class ThrowingPd final : public ctrlbench::StatelessController<ThrowingPd> {
 public:
  std::string name() const override { return "throwing-pd"; }
  const ctrlbench::ParameterSchema& schema() const override { return no_parameters(); }
  void configure(const nlohmann::json&, const ctrlbench::RigidBodyModel&) override {}
  // Throws from t = 0.25 s on: a run records that time (tests/plugins/CMakeLists.txt).
  void compute(const ctrlbench::ControllerInput& in,
               ctrlbench::ControllerOutput& out) const override {
    if (in.t >= 0.25) throw std::runtime_error("the update gave up");
    out.torque.setZero();
  }
};

class PlainPd final : public ctrlbench::StatelessController<PlainPd> {
 public:
  std::string name() const override { return "plain-pd"; }
  const ctrlbench::ParameterSchema& schema() const override { return no_parameters(); }
  void configure(const nlohmann::json&, const ctrlbench::RigidBodyModel&) override {}
  void compute(const ctrlbench::ControllerInput& in,
               ctrlbench::ControllerOutput& out) const override {
    out.torque.noalias() = -100.0 * (in.q - in.reference.qd);
    out.torque.noalias() -= 20.0 * (in.dq - in.reference.dqd);
  }
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(ThrowingPd, "throwing-pd", "throws in compute()")
CTRLBENCH_REGISTER_CONTROLLER(PlainPd, "plain-pd", "a PD controller that passes every check")
