// Reading a report written by `ctrlbench run` (schema ctrlbench.report, version 1) for the
// commands that turn reports into tables, comparisons, figures and pages. The one reader of a
// report: it checks the schema, the version and every member those commands read
// (core/report/report_shape.hpp) before any of them looks inside.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \brief The report in `file`. Throws InputError naming the file for a missing file, malformed
/// JSON, another schema or version, and "FILE:LINE: JSON.PATH: problem" for a member of the
/// wrong type or shape, or a missing one.
nlohmann::json load_report(const std::filesystem::path& file);

/// \brief load_report on text already read from `file`.
nlohmann::json parse_report_text(const std::string& text, const std::string& file);

}  // namespace ctrlbench
