// The report of a suite run, put together from a results header and the report entries of its
// runs (by suite position), the same way after a plain run, a resumed one, an MPI run or a merge
// of shards; and the summary printed after it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <map>

#include <nlohmann/json.hpp>

namespace ctrlbench::cli {

/// build_report over the entries in suite order, with the sweeps' aggregates.
nlohmann::json complete_report(const nlohmann::json& header,
                               const std::map<std::size_t, nlohmann::json>& entries);

/// The run table (runs not in a sweep), each sweep's aggregate table, the bound summary and
/// where the report is.
void print_report_summary(const nlohmann::json& report, const std::filesystem::path& directory,
                          std::ostream& out);

}  // namespace ctrlbench::cli
