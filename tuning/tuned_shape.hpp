// What the readers of a tuned.json rely on, declared once beside its writer (tuned_document.cpp,
// tuning_job.cpp): the members that `table`, `html`, `plot`, `compare`, `run --params` and
// `tune --merge` read, with their types and shapes. A tuned.json, or a shard of one, is checked
// against it before any of them looks inside, so a file edited by hand is refused with its line
// and JSON path rather than by an exception from deep inside a table. Members the readers do not
// look at are not constrained.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "core/json/json_shape.hpp"

namespace ctrlbench {

/// A whole tuned.json (schema version kTunedSchemaVersion; the version is checked first).
const JsonShape& tuned_shape();

/// \brief What the shape cannot say: each controller's held-out and training budget lists have
/// one entry per declared budget, every controller's test metrics are the same list as the
/// first one's (they are the table's columns), and a front's budget index names a budget. The
/// first departure, or nothing.
std::optional<ShapeProblem> tuned_consistency_problem(const nlohmann::json& tuned);

}  // namespace ctrlbench
