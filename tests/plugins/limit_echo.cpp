// A plugin whose controller commands exactly the torque limit its run declares, read from the
// design information configure() receives: a run's peak torque per joint is then that limit, and
// 0 for a run without one.
#include "core/control/controller_base.hpp"

namespace {

class LimitEcho final : public ctrlbench::StatelessController<LimitEcho> {
 public:
  std::string name() const override { return "limit-echo"; }
  const ctrlbench::ParameterSchema& schema() const override {
    static const ctrlbench::ParameterSchema kSchema;
    return kSchema;
  }
  void configure(const nlohmann::json&, const ctrlbench::RigidBodyModel& nominal) override {
    limit_ = ctrlbench::Vector::Zero(nominal.dof());
  }
  void configure(const nlohmann::json& params, const ctrlbench::RigidBodyModel& nominal,
                 const ctrlbench::ControllerDesign& design) override {
    configure(params, nominal);
    if (design.torque_limit.size() == nominal.dof()) limit_ = design.torque_limit;
  }
  void compute(const ctrlbench::ControllerInput&, ctrlbench::ControllerOutput& out) const override {
    out.torque = limit_;
  }

 private:
  ctrlbench::Vector limit_;
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(LimitEcho, "limit-echo", "commands its declared torque limit")
