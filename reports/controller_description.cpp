#include "reports/controller_description.hpp"

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/error.hpp"
#include "core/model/plant_builder.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/support/nearest_name.hpp"

namespace ctrlbench {

nlohmann::json controller_description(const std::string& name) {
  const auto& registry = ControllerRegistry::instance();
  const auto controller = registry.create(name);
  if (!controller) {
    throw InputError("", "",
                     fmt::format("unknown controller '{}'{}; known: {}{}", name,
                                 did_you_mean(name, registry.names()), join_names(registry.names()),
                                 kUnknownControllerHint));
  }
  const nlohmann::json parameters = controller->schema().describe();
  // The bound and the internal states depend on the gains: they are given for the defaults, on
  // the paper's arm.
  const auto plant = PlantRegistry::instance().create("two-link-arm");
  const PlantModels models =
      plant->build(plant->schema(ModelRole::kTruth).resolve(nullptr, "", 0),
                   plant->schema(ModelRole::kNominal).resolve(nullptr, "", 0));
  controller->configure(controller->schema().resolve(nullptr, "", 2), *models.nominal);
  const Registry<Controller>::Entry& entry = *registry.find(name);
  return {{"name", name},
          {"summary", entry.summary},
          {"origin", entry.origin},
          {"declared_bound_with_defaults", controller->declared_bound()},
          {"internal_states", controller->state_names()},
          {"parameters", parameters}};
}

}  // namespace ctrlbench
