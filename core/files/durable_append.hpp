// A file that grows by whole lines, each on disk before append_line returns: written in full
// (a short write is continued), then fsync'ed. A SIGKILL or a power cut therefore keeps every
// line appended, and at worst leaves one torn last line, which the readers drop. The results
// file of a suite (core/report/results_log.hpp) and the history of a tuning use it.
#pragma once

#include <filesystem>
#include <string_view>

namespace ctrlbench {

class DurableAppendFile {
 public:
  /// Opens an existing file for appending. Throws std::runtime_error naming the file.
  explicit DurableAppendFile(std::filesystem::path file);
  DurableAppendFile(DurableAppendFile&& other) noexcept;
  DurableAppendFile& operator=(DurableAppendFile&&) = delete;
  DurableAppendFile(const DurableAppendFile&) = delete;
  DurableAppendFile& operator=(const DurableAppendFile&) = delete;
  ~DurableAppendFile();

  /// Appends `line` and a newline, then fsync()s. Throws std::runtime_error naming the file.
  void append_line(std::string_view line);

  const std::filesystem::path& file() const { return file_; }
  int descriptor() const { return descriptor_; }

 private:
  std::filesystem::path file_;
  int descriptor_ = -1;
};

}  // namespace ctrlbench
