// Error types. Every user-facing failure is an InputError: it carries the file, the JSON path and
// a message that states what is allowed, so the command line can print it and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace ctrlbench {

/// \brief Bad user input: a file that cannot be read, malformed JSON, an unknown key, a wrong type
/// or an out-of-range value. `what()` is the full message: "FILE:LINE: PATH: detail", the line
/// where it is known.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string json_path, std::string detail, int line = 0);

  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& detail() const { return detail_; }
  /// The line in the file, from 1; 0 when not known.
  int line() const { return line_; }

  /// The same error attributed to a file (used when a JSON value is read before its file is known).
  InputError in_file(const std::string& file) const;

  /// The same error with the line of the file where its JSON path starts ("FILE:LINE: ...").
  InputError at_line(int line) const;

 private:
  std::string file_;
  std::string json_path_;
  std::string detail_;
  int line_ = 0;
};

}  // namespace ctrlbench
