// A controller created by a plugin, seen by the framework as any other: every call forwards to
// the plugin's object. The wrapper owns that object (destroyed by the plugin's destroy function,
// whose code, like the object's vtable, lives in the library) and a share of the library handle,
// so the library stays loaded until the last object it created is gone. compute() is one extra
// virtual call, and allocates nothing more than the plugin's own compute().
#pragma once

#include <memory>

#include "core/control/controller.hpp"
#include "core/plugin/plugin_library.hpp"

namespace ctrlbench {

class LoadedController final : public Controller {
 public:
  /// Takes ownership of `impl`, created by `library`.
  LoadedController(std::shared_ptr<const PluginLibrary> library, Controller* impl);
  ~LoadedController() override;
  LoadedController(const LoadedController&) = delete;
  LoadedController& operator=(const LoadedController&) = delete;

  std::string name() const override { return impl_->name(); }
  const ParameterSchema& schema() const override { return impl_->schema(); }
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal,
                 const ControllerDesign& design) override {
    impl_->configure(params, nominal, design);
  }
  void configure(const nlohmann::json& params, const RigidBodyModel& nominal) override {
    impl_->configure(params, nominal);
  }
  Eigen::Index state_size() const override { return impl_->state_size(); }
  void initial_state(VectorRef state) const override { impl_->initial_state(state); }
  void compute(const ControllerInput& in, ControllerOutput& out) const override {
    impl_->compute(in, out);
  }
  std::unique_ptr<Controller> clone() const override;
  SettlingBound declared_bound() const override { return impl_->declared_bound(); }
  nlohmann::json derived_gains() const override { return impl_->derived_gains(); }
  std::vector<std::string> signal_names() const override { return impl_->signal_names(); }
  void signals(const ControllerInput& in, VectorRef values) const override {
    impl_->signals(in, values);
  }
  std::vector<std::string> state_names() const override { return impl_->state_names(); }

 private:
  std::shared_ptr<const PluginLibrary> library_;
  Controller* impl_;
};

}  // namespace ctrlbench
