// The metrics a table or a comparison can show, by name: the columns of the metrics declared in
// core/metrics/metric_declarations.hpp (each with its label, unit and direction, and how it is
// read from a run's "metrics" object of a report). A settling time can also be "unsettled",
// which is worse than any value.
#pragma once

#include <string>
#include <vector>

#include "core/metrics/metric_declarations.hpp"

namespace ctrlbench {

/// The default --metrics list: the declared columns shown by default, comma-separated
/// (settling_time@0.01,rms_error_steady,peak_torque,torque_energy).
std::string default_metric_list();

/// \brief The columns a comma-separated list names. Throws InputError at `option` for an unknown
/// name (with a suggestion) or a malformed band.
std::vector<MetricColumn> parse_metric_columns(const std::string& list, const std::string& option);

}  // namespace ctrlbench
