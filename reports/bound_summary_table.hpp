// The report's "bound_summary" as a table: per controller that declares a settling bound in
// seconds, its kind, the bound, the runs, how many finished, respected it, violated it or did
// not settle, the worst ratio measured / declared and the run that gave it. The same rows as the
// summary `ctrlbench run` prints (reports/summary_table.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "reports/comparison_table.hpp"

namespace ctrlbench {

ComparisonTable bound_summary_table(const nlohmann::json& report);

}  // namespace ctrlbench
