// A plugin whose update busy-waits 2 microseconds on the steady clock before a PD law: an update
// of known cost, for the checks of `ctrlbench timing`. Built once optimised and once at -O0
// (the unoptimised flag).
#include <chrono>

#include "core/control/controller_base.hpp"

namespace {

class SpinningPd final : public ctrlbench::StatelessController<SpinningPd> {
 public:
  std::string name() const override { return "spinning-pd"; }
  const ctrlbench::ParameterSchema& schema() const override {
    static const ctrlbench::ParameterSchema kSchema;
    return kSchema;
  }
  void configure(const nlohmann::json&, const ctrlbench::RigidBodyModel&) override {}
  void compute(const ctrlbench::ControllerInput& in,
               ctrlbench::ControllerOutput& out) const override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(2);
    while (std::chrono::steady_clock::now() < until) {
    }
    out.torque = -100.0 * (in.q - in.reference.qd) - 20.0 * (in.dq - in.reference.dqd);
  }
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(SpinningPd, "spinning-pd", "busy-waits 2 us in compute()")
