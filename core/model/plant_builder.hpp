// A plant kind ("two-link-arm", ...): its parameter description and how to build the true and the
// nominal model from resolved parameters. Registered by name.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/model/payload.hpp"
#include "core/model/rigid_body_model.hpp"
#include "core/params/parameter_schema.hpp"
#include "core/registry.hpp"

namespace ctrlbench {

enum class ModelRole { kTruth, kNominal };

class PlantBuilder {
 public:
  virtual ~PlantBuilder() = default;

  /// \brief Why this plant kind cannot be built in this build (an optional component left out),
  /// or empty when it can.
  virtual std::string unavailable() const { return {}; }

  /// \brief Parameters of one model. The two roles share keys but may differ in defaults (the
  /// paper's nominal and true masses differ).
  virtual const ParameterSchema& schema(ModelRole role) const = 0;

  /// \brief Builds both models from parameters resolved against schema(kTruth)/schema(kNominal).
  virtual PlantModels build(const nlohmann::json& truth_params,
                            const nlohmann::json& nominal_params) const = 0;

  /// \brief The true model carrying `payload` on its last link, or nullptr if this plant kind
  /// cannot carry one (the caller then reports it).
  virtual std::unique_ptr<RigidBodyModel> build_with_payload(const nlohmann::json& /*truth_params*/,
                                                             const Payload& /*payload*/) const {
    return nullptr;
  }
};

using PlantRegistry = Registry<PlantBuilder>;

/// \brief Throws InputError at "nominal" unless the nominal model has as many joints as the true
/// one (a nominal model from another file, or of another plant kind, may not).
void require_same_dof(const PlantModels& models);

}  // namespace ctrlbench

#define CTRLBENCH_REGISTER_PLANT(Type, name, summary) \
  CTRLBENCH_REGISTER_COMPONENT(::ctrlbench::PlantBuilder, Type, name, summary)
