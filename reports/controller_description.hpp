// What `ctrlbench describe NAME --json` prints and the Python module's describe() returns: a
// registered controller's summary, origin, parameters (core/params/parameter_schema.hpp's
// description) and, for its default gains on the paper's two-link arm, its declared settling
// bound and internal states (both depend on the gains, so they need a configured instance).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \brief {"name", "summary", "origin", "declared_bound_with_defaults", "internal_states",
/// "parameters"}. Throws InputError for a name no registry entry has, naming the known ones.
nlohmann::json controller_description(const std::string& name);

}  // namespace ctrlbench
