// The file layer of the library API, on top of runs in memory (core/run/run_api.hpp): a suite's
// report.json and CSV time series (report_writer), the results file of finished runs that
// --resume and `merge` read (results_log), the lock that keeps a second process out of an
// output folder (output_lock), atomic writes and size-limited reads of text files (text_file),
// and files that grow by fsync'ed lines (durable_append). Nothing here simulates; nothing in
// run_api.hpp writes a file.
#pragma once

#include "core/files/durable_append.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/output_lock.hpp"
#include "core/files/text_file.hpp"
#include "core/report/report_writer.hpp"
#include "core/report/results_log.hpp"
