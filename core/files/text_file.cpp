#include "core/files/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.hpp"

namespace ctrlbench {
namespace {

constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20U;
constexpr std::uintmax_t kGiB = std::uintmax_t{1} << 30U;

std::string system_reason() { return std::strerror(errno); }

/// "16 MiB" for the messages.
std::string human_size(std::uintmax_t bytes) {
  if (bytes % kGiB == 0) return fmt::format("{} GiB", bytes / kGiB);
  return fmt::format("{} MiB", bytes / kMiB);
}

std::string allowed(FileKind kind) {
  return fmt::format("allowed: a regular file of at most {} bytes ({})", max_file_size(kind),
                     human_size(max_file_size(kind)));
}

const char* type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISCHR(mode)) return "it is a character device";
  if (S_ISBLK(mode)) return "it is a block device";
  if (S_ISFIFO(mode)) return "it is a FIFO";
  if (S_ISSOCK(mode)) return "it is a socket";
  return "it is of an unknown type";
}

/// The checks on what stat() or fstat() says about the file.
void require_regular(const std::filesystem::path& file, const struct stat& status, FileKind kind) {
  if (!S_ISREG(status.st_mode)) {
    throw InputError(
        file.string(), "",
        fmt::format("not a regular file ({}); {}", type_name(status.st_mode), allowed(kind)));
  }
  if (static_cast<std::uintmax_t>(status.st_size) > max_file_size(kind)) {
    throw InputError(file.string(), "",
                     fmt::format("the file has {} bytes, more than the limit; {}", status.st_size,
                                 allowed(kind)));
  }
}

/// Closes the descriptor on every path out of read_text_file.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }
  /// Closes now, so that a failing close (a deferred write error) can be reported.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};

}  // namespace

std::uintmax_t max_file_size(FileKind kind) {
  switch (kind) {
    case FileKind::kSuite:
    case FileKind::kModel:
      return 16 * kMiB;
    case FileKind::kResults:
      return 4 * kGiB;
    case FileKind::kReport:
    case FileKind::kOther:
      // A parsed JSON document takes up to about 14 times its bytes (nlohmann::json's nodes
      // and strings), so 256 MiB is at most about 3.5 GiB in memory (docs/hardening.md).
      return 256 * kMiB;
    case FileKind::kPlugin:
      return kGiB;
  }
  return kGiB;
}

void require_regular_file(const std::filesystem::path& file, FileKind kind) {
  struct stat status {};
  if (::stat(file.c_str(), &status) != 0) {
    throw InputError(file.string(), "", "cannot read: " + system_reason());
  }
  require_regular(file, status, kind);
}

std::string read_text_file(const std::filesystem::path& file, FileKind kind) {
  require_regular_file(file, kind);
  // O_NONBLOCK: should the path have been replaced by a FIFO since the check, open() does not
  // wait for a writer; the fstat() below then refuses it.
  const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) throw InputError(file.string(), "", "cannot read: " + system_reason());
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0) {
    throw InputError(file.string(), "", "cannot read: " + system_reason());
  }
  require_regular(file, status, kind);
  const std::uintmax_t limit = max_file_size(kind);
  std::string content;
  content.reserve(static_cast<std::size_t>(status.st_size));
  char buffer[1 << 16];
  // At most limit + 1 bytes: a file that grew past the limit since fstat() is refused, not read
  // to its end.
  while (content.size() <= limit) {
    const std::uintmax_t wanted =
        std::min<std::uintmax_t>(sizeof buffer, limit + 1 - content.size());
    const ssize_t got = ::read(fd.get(), buffer, static_cast<std::size_t>(wanted));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw InputError(file.string(), "", "cannot read: " + system_reason());
    }
    if (got == 0) break;
    content.append(buffer, static_cast<std::size_t>(got));
  }
  if (content.size() > limit) {
    throw InputError(
        file.string(), "",
        fmt::format("the file grew beyond the limit while it was read; {}", allowed(kind)));
  }
  return content;
}

void require_replaceable_file(const std::filesystem::path& file) {
  struct stat status {};
  if (::lstat(file.c_str(), &status) != 0) {
    if (errno == ENOENT) return;
    throw InputError(file.string(), "", "cannot write: " + system_reason());
  }
  if (S_ISREG(status.st_mode)) return;
  const char* what = S_ISLNK(status.st_mode) ? "it is a symbolic link" : type_name(status.st_mode);
  throw InputError(file.string(), "",
                   fmt::format("exists and is not a regular file ({}), so it is not replaced; "
                               "allowed: a new file or a regular file",
                               what));
}

std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

void require_output_file(const std::filesystem::path& file) {
  require_replaceable_file(file);
  const std::filesystem::path folder = folder_of(file);
  struct stat status {};
  if (::stat(folder.c_str(), &status) != 0 || !S_ISDIR(status.st_mode)) {
    throw InputError(file.string(), "",
                     fmt::format("its folder {} does not exist; allowed: a file in an existing "
                                 "folder (the folder is not created)",
                                 folder.string()));
  }
}

void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write) {
  std::ostringstream text;
  write(text);
  write_file_atomically(file, std::move(text).str());
}

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  require_replaceable_file(file);
  const std::filesystem::path temporary =
      file.parent_path() / fmt::format(".{}.tmp.{}", file.filename().string(), getpid());
  // O_NOFOLLOW: a symbolic link planted under the temporary name is not written through.
  Descriptor fd(
      ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (fd.get() < 0) {
    throw std::runtime_error(
        fmt::format("cannot create {}: {}", temporary.string(), system_reason()));
  }
  try {
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t wrote = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
      if (wrote < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(
            fmt::format("write failed: {}: {}", temporary.string(), system_reason()));
      }
      done += static_cast<std::size_t>(wrote);
    }
    // Make the bytes durable before the rename makes them visible under the final name.
    if (::fsync(fd.get()) != 0 && errno != EINVAL) {
      throw std::runtime_error(
          fmt::format("write failed: {}: {}", temporary.string(), system_reason()));
    }
    if (fd.close() != 0) {
      throw std::runtime_error(
          fmt::format("write failed: {}: {}", temporary.string(), system_reason()));
    }
    std::filesystem::rename(temporary, file);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace ctrlbench
