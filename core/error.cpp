#include "core/error.hpp"

namespace ctrlbench {
namespace {

std::string compose(const std::string& file, int line, const std::string& path,
                    const std::string& detail) {
  std::string message;
  if (!file.empty()) {
    message += file;
    if (line > 0) {
      message += ':';
      message += std::to_string(line);
    }
    message += ": ";
  }
  if (!path.empty()) message += path + ": ";
  return message + detail;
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
