// A JSON object as a two-column table, its nested members flattened to paths
// ("controller.params.Ts"): the resolved parameters of a run, a tuning's objective and budget,
// the provenance. A list of numbers or strings stays in one cell ("[1, 1]"); a list of objects
// gets a path per entry ("sweeps[0].id").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \param caption  the table's <caption>; "" for none
std::string key_value_table(const nlohmann::json& object, const std::string& caption = "");

}  // namespace ctrlbench
