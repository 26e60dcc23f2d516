// A run's time series as report.json points to it ("timeseries": "runs/ID.csv"), read back for
// the web page's charts. The path must stay inside the report's folder (no absolute path, no
// "..", no symbolic link out of it), and the file is read as every input is (a regular file
// under the size limit, core/files/text_file.hpp). Each row must have one number per column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ctrlbench {

struct RunTimeSeries {
  std::vector<std::string> names;            ///< the CSV header: t, then q1, ..., per joint
  std::vector<std::vector<double>> columns;  ///< one per name

  /// The column called `name`; nullptr when there is none.
  const std::vector<double>* column(const std::string& name) const;
  /// How many columns are called PREFIX1, PREFIX2, ... (the joints of a quantity).
  std::size_t joint_count(const std::string& prefix) const;
};

/// \brief The CSV at `relative` (as a run entry gives it) inside `report_directory`. Throws
/// InputError naming the file (and the line) for a path outside the folder, an unreadable file,
/// a row of the wrong length or a cell that is not a number.
RunTimeSeries read_run_time_series(const std::filesystem::path& report_directory,
                                   const std::string& relative);

}  // namespace ctrlbench
