// The parameter schema of a Python controller, from the list its class declares
// (ctrlbench.Parameter.number(...), ..., python/ctrlbench/_controller.py) as JSON: the same
// ParameterSchema a C++ law builds, so a Python controller's parameters are validated, defaulted,
// expanded per joint and described exactly as a built-in's.
//
// Each entry: {"name", "kind": number | integer | boolean | choice | joint_vector | number_list,
// "default", "unit", "description", and for numbers "greater_than" | "at_least",
// "less_than" | "at_most", for choices "choices"}.
#pragma once

#include <nlohmann/json.hpp>

#include "core/run/catalogue.hpp"

namespace ctrlbench::python {

/// \brief Throws std::invalid_argument naming the entry and what is allowed.
ParameterSchema parameter_schema_from_declaration(const nlohmann::json& declaration);

}  // namespace ctrlbench::python
