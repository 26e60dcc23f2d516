// The names a controller gives its internal states and signals become columns of the run's CSV
// time series, and series of the web page: they follow the rules of labels (letters, digits,
// '.', '_' and '-'), so that no name breaks the CSV (a ',', a quote or a newline) or the page.
#pragma once

#include <string>

#include "core/control/controller.hpp"

namespace ctrlbench {

/// What is wrong with the state and signal names of a configured `controller` ("state name
/// 'a,b': ..."), or an empty string when nothing is.
std::string column_names_problem(const Controller& controller);

}  // namespace ctrlbench
