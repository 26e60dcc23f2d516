// The JSON report of a suite (schema "ctrlbench.report", version 1) and the per-run CSV time
// series. Files are written atomically, each CSV as its run finishes and the report last, so a
// report under its final name always describes complete files.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/execute/run_executor.hpp"
#include "core/suite/suite.hpp"

namespace ctrlbench {

inline constexpr const char* kReportSchema = "ctrlbench.report";
inline constexpr int kReportSchemaVersion = 1;

/// Provenance: ctrlbench version, git commit, compiler, build type, suite file and its hash.
nlohmann::json provenance(const Suite& suite);

/// The report entry of one run: its resolved spec, status, controller data, metrics and
/// statistics; "timeseries" names its CSV when `with_timeseries`.
nlohmann::json run_entry(const RunSpec& spec, const RunResult& result, bool with_timeseries);

/// The header of a results file (see core/report/results_log.hpp) for the runs `selection`
/// describes ({"only": ids or null, "shard": [K, N] or null}) out of `suite`.
nlohmann::json results_header(const Suite& suite, const nlohmann::json& selection,
                              std::size_t selected_count);

/// The report from a results header and run entries, given in suite order. Everything in it comes
/// from these two, so the same records give the same bytes however they were computed.
nlohmann::json build_report(const nlohmann::json& header,
                            const std::vector<nlohmann::json>& entries);

/// Relative path of a run's CSV inside the output directory.
std::filesystem::path timeseries_path(const std::string& run_id);

/// Writes `csv` to DIR/runs/<id>.csv atomically.
void write_timeseries(const std::filesystem::path& directory, const std::string& run_id,
                      std::string_view csv);

/// Writes DIR/report.json atomically.
void write_report(const std::filesystem::path& directory, const nlohmann::json& report);

}  // namespace ctrlbench
