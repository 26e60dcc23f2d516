// A controller whose signal names would break the run's CSV: "gain,raw" holds a comma and
// "quote\"d" a quote. check-plugin fails it, and a run of it is an error that names the signal.
#include "core/control/controller_base.hpp"

namespace {

const ctrlbench::ParameterSchema& no_parameters() {
  static const ctrlbench::ParameterSchema kSchema;
  return kSchema;
}

class CsvBreakingNames final : public ctrlbench::StatelessController<CsvBreakingNames> {
 public:
  std::string name() const override { return "csv-breaking-names"; }
  const ctrlbench::ParameterSchema& schema() const override { return no_parameters(); }
  void configure(const nlohmann::json&, const ctrlbench::RigidBodyModel&) override {}
  void compute(const ctrlbench::ControllerInput& in,
               ctrlbench::ControllerOutput& out) const override {
    out.torque.noalias() = -100.0 * (in.q - in.reference.qd);
    out.torque.noalias() -= 20.0 * (in.dq - in.reference.dqd);
  }
  std::vector<std::string> signal_names() const override { return {"gain,raw", "quote\"d"}; }
  void signals(const ctrlbench::ControllerInput& in, ctrlbench::VectorRef values) const override {
    values.setConstant(in.t);
  }
};

}  // namespace

CTRLBENCH_REGISTER_CONTROLLER(CsvBreakingNames, "csv-breaking-names",
                              "signal names with a comma and a quote")
