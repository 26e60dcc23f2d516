// The report of a suite run, put together from a results header and the report entries of its
// runs (by suite position), the same way after a plain run, a resumed one, an MPI run or a merge
// of shards; and the summary printed after it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <map>

#include <nlohmann/json.hpp>

#include "core/run/file_output.hpp"

namespace ctrlbench::cli {

/// \brief Throws std::runtime_error naming what is missing unless every output of the run is
/// under its final name in `directory`: the results file is the one `log` wrote, the CSV of
/// every entry this process recorded that names one exists, and so does report.json when
/// `with_report`. A folder
/// removed while the suite ran is an error, not an exit 0 with nothing left.
void require_outputs_in_place(const ResultsLog& log, const std::filesystem::path& directory,
                              const std::map<std::size_t, nlohmann::json>& entries,
                              bool with_report);

/// build_report over the entries in suite order, with the sweeps' aggregates.
nlohmann::json complete_report(const nlohmann::json& header,
                               const std::map<std::size_t, nlohmann::json>& entries);

/// The run table (runs not in a sweep), each sweep's aggregate table, the bound summary and
/// where the report is.
void print_report_summary(const nlohmann::json& report, const std::filesystem::path& directory,
                          std::ostream& out);

}  // namespace ctrlbench::cli
