#include "core/files/durable_append.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

std::runtime_error append_failure(const std::string& what, const std::filesystem::path& file) {
  return std::runtime_error(fmt::format("{}: {}: {}", file.string(), what, std::strerror(errno)));
}

}  // namespace

DurableAppendFile::DurableAppendFile(std::filesystem::path file)
    : file_(std::move(file)), descriptor_(::open(file_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC)) {
  if (descriptor_ < 0) throw append_failure("cannot open for appending", file_);
}

DurableAppendFile::DurableAppendFile(DurableAppendFile&& other) noexcept
    : file_(std::move(other.file_)), descriptor_(std::exchange(other.descriptor_, -1)) {}

DurableAppendFile::~DurableAppendFile() {
  if (descriptor_ >= 0) ::close(descriptor_);
}

void DurableAppendFile::append_line(std::string_view line) {
  std::string bytes(line);
  bytes += '\n';
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(descriptor_, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw append_failure("cannot append", file_);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(descriptor_) != 0) throw append_failure("cannot fsync", file_);
}

}  // namespace ctrlbench
