#include "core/error.hpp"

#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

/// "FILE:LINE: PATH: detail". Every part may hold text from a file (a key, an id, a file name),
/// so each is made printable: a NUL would end the message, a newline or ESC would reach the
/// terminal.
std::string compose(const std::string& file, int line, const std::string& path,
                    const std::string& detail) {
  std::string message;
  if (!file.empty()) {
    message += printable(file);
    if (line > 0) {
      message += ':';
      message += std::to_string(line);
    }
    message += ": ";
  }
  if (!path.empty()) message += printable(path) + ": ";
  return message + printable(detail);
}

}  // namespace

InputError::InputError(std::string file, std::string json_path, std::string detail, int line)
    : std::runtime_error(compose(file, line, json_path, detail)),
      file_(std::move(file)),
      json_path_(std::move(json_path)),
      detail_(std::move(detail)),
      line_(line) {}

InputError InputError::in_file(const std::string& file) const {
  return InputError(file, json_path_, detail_, line_);
}

InputError InputError::at_line(int line) const {
  return InputError(file_, json_path_, detail_, line);
}

}  // namespace ctrlbench
