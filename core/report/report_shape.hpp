// What the readers of a report rely on, declared once beside its writer (report_writer.cpp):
// the members that `table`, `diff`, `plot`, `report`, `merge` and `--resume` read, with their
// types and shapes. A report or a results file is checked against these before any of them looks
// inside, so a file edited by hand is refused with its line and JSON path. Members the readers do
// not look at are not constrained (a report may carry more than this).
#pragma once

#include "core/json/json_shape.hpp"

namespace ctrlbench {

/// One run of a report (`runs[i]`), which is also the "run" of a results-file record.
const JsonShape& report_run_shape();

/// A whole report.json (schema ctrlbench.report, version 1; the schema and version are checked
/// first, by the reader).
const JsonShape& report_shape();

/// The header line of a results file (schema ctrlbench.results, version 1).
const JsonShape& results_header_shape();

}  // namespace ctrlbench
