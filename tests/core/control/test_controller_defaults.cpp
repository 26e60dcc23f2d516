// A controller without internal state declares none: state_size() and initial_state() have
// defaults, and such a law written from CopyableController alone runs like any other.
#include <catch2/catch.hpp>

#include "core/control/controller_base.hpp"
#include "plants/two_link_arm.hpp"

using namespace ctrlbench;

namespace {

class NoStateLaw final : public CopyableController<NoStateLaw> {
 public:
  std::string name() const override { return "no-state-law"; }
  const ParameterSchema& schema() const override {
    static const ParameterSchema kSchema;
    return kSchema;
  }
  void configure(const nlohmann::json&, const RigidBodyModel&) override {}
  void compute(const ControllerInput& in, ControllerOutput& out) const override {
    out.torque.noalias() = -10.0 * (in.q - in.reference.qd);
  }
};

}  // namespace

TEST_CASE("controller: a law without internal state has none by default", "[controllers]") {
  NoStateLaw law;
  law.configure(nlohmann::json::object(), TwoLinkArm(TwoLinkArmParameters{}));
  CHECK(law.state_size() == 0);
  CHECK(law.state_names().empty());
  Vector state(0);
  law.initial_state(state);  // writes nothing, and does not fail
  CHECK(state.size() == 0);
  const auto copy = law.clone();
  CHECK(copy->state_size() == 0);
}
