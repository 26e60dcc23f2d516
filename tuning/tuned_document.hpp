// tuned.json, the result of `ctrlbench tune` (docs/tuning.md, "tuned.json"): the suite it tuned,
// and per tuning section its declaration (sweeps, training-case hash, objective, budget,
// optimizer) and its controllers' entries (tuning/tuning_job.hpp), in the suite's order. The
// same suite and seeds give the same bytes: nothing in it depends on the machine, the clock or
// the number of threads or processes (wall times go to tuning-timing.json).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/run_spec.hpp"
#include "core/suite/suite.hpp"
#include "tuning/tuning_definition.hpp"

namespace ctrlbench {

/// The schema version tuned.json files carry; read_tuned_parameters reads this one.
inline constexpr int kTunedSchemaVersion = 3;

/// An objective term ({metric, aggregate, weight}) or a budget ({metric, aggregate, at_most or
/// at_most_per_joint}) as declared.
nlohmann::json case_metric_json(const CaseMetric& metric, bool is_budget);

/// The sha256 of the training cases' resolved runs, in controller and case order.
std::string training_hash(const std::vector<std::vector<const RunSpec*>>& training);

/// A section's declaration: {"id", "description", "search": {type: [{"name", "low", "high",
/// "scale", "unit"}]}, "training": {"sweep", "hash", "cases", "seed", "random"}, "test":
/// {"sweep", "cases", "seed", "random"} (cases per controller; the sweep's random axes as
/// declared), "objective", "budget", "unsettled_penalty", "optimizer", "early_stopping"}, and
/// for a point of a budget front its "front": {"id", "budget", "metric", "at_most", "point",
/// "points", "warm_start_from"}.
nlohmann::json section_declaration_json(const TuningDefinition& section, const Suite& suite,
                                        const std::string& training_cases_hash);

/// The whole file: {"schema_version", "suite": {name, sha256, run_hash}, "sections": each
/// declaration with its "controllers" (entries)}. `controllers[s]` are section s's entries.
nlohmann::json tuned_document(const Suite& suite, const std::vector<nlohmann::json>& declarations,
                              const std::vector<nlohmann::json>& controllers);

/// Per section whose controllers were tuned with replicates, "replicate_ranking":
/// {"replicates", "rankings" (per replicate, the controllers by held-out objective, best first;
/// a failed one last), "same_ranking"}: whether the comparison's order holds under every seed.
/// A whole tuning's file has it; a shard's has not (its controllers are a part).
void add_replicate_rankings(nlohmann::json& tuned);

// A shard (tuned-K-of-N.json) carries its checksum as "sha256" (core/batch/shard_files.hpp).
// Its content holds the suite's hash, its runs' hash and every section's declaration with its
// training cases' hash, so an edited entry, or a shard of another tuning given this one's
// checksum, does not match.

/// \brief The tuned.json (or shard of one) in `file`: a regular file under the size limit, JSON,
/// an object of schema version kTunedSchemaVersion, of the shape tuning/tuned_shape.hpp declares.
/// Throws InputError naming the file and line. A file that is not JSON is refused without quoting
/// it: a suite's `tuned` may name any file.
nlohmann::json read_tuned_document(const std::filesystem::path& file);

/// The same checks on the bytes of `file` already read (whose digest the caller takes).
nlohmann::json tuned_document_from_text(const std::string& text, const std::filesystem::path& file);

/// The checks of tuned_document_from_text past the parse, on `document` parsed from `text`: an
/// object of schema version kTunedSchemaVersion, of the shape of tuning/tuned_shape.hpp.
nlohmann::json checked_tuned_document(nlohmann::json document, const std::string& text,
                                      const std::filesystem::path& file);

}  // namespace ctrlbench
