#include "core/files/output_lock.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include "core/error.hpp"

namespace ctrlbench {
namespace {

/// The PID the holder wrote, or "" when it has not written it yet (it locks, then writes).
std::string holder_pid(int descriptor) {
  char buffer[32] = {};
  // The holder writes its PID right after it takes the lock: give it a moment.
  for (int attempt = 0; attempt < 20; ++attempt) {
    const ssize_t got = ::pread(descriptor, buffer, sizeof buffer - 1, 0);
    if (got > 0) {
      std::string pid(buffer, static_cast<std::size_t>(got));
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      if (!pid.empty()) return pid;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "";
}

}  // namespace

void require_output_folder(const std::filesystem::path& directory) {
  std::error_code ec;
  const auto link = std::filesystem::symlink_status(directory, ec);
  if (link.type() == std::filesystem::file_type::not_found) return;
  const auto target = std::filesystem::status(directory, ec);
  if (link.type() == std::filesystem::file_type::symlink &&
      target.type() == std::filesystem::file_type::not_found) {
    const auto points_to = std::filesystem::read_symlink(directory, ec);
    throw InputError(directory.string(), "",
                     fmt::format("a dangling symbolic link (to '{}', which does not exist); "
                                 "allowed: a directory, a symbolic link to one, or a path that "
                                 "does not exist yet",
                                 points_to.string()));
  }
  if (target.type() != std::filesystem::file_type::directory) {
    throw InputError(directory.string(), "",
                     "not a directory; allowed: a directory, a symbolic link to one, or a path "
                     "that does not exist yet");
  }
}

namespace {

/// Opens `file` and takes the flock (`mode` LOCK_EX or LOCK_SH), then writes this PID into it.
int lock_file(const std::filesystem::path& directory, const std::filesystem::path& file, int mode) {
  const int descriptor = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (descriptor < 0) {
    throw std::runtime_error(
        fmt::format("cannot create the lock file {}: {}", file.string(), std::strerror(errno)));
  }
  if (::flock(descriptor, mode | LOCK_NB) != 0) {
    const int why = errno;
    const std::string pid = why == EWOULDBLOCK ? holder_pid(descriptor) : "";
    ::close(descriptor);
    if (why != EWOULDBLOCK) {
      throw std::runtime_error(
          fmt::format("cannot lock {}: {}", file.string(), std::strerror(why)));
    }
    throw InputError("", "",
                     fmt::format("{} is in use by ctrlbench process {}; allowed: wait until it "
                                 "ends, or choose another --out (lock file {})",
                                 directory.string(), pid.empty() ? "(PID not yet written)" : pid,
                                 file.string()));
  }
  // A fixed width, written in one pwrite: shared holders overwrite each other whole, never mix.
  const std::string pid = fmt::format("{:<20}\n", ::getpid());
  if (::pwrite(descriptor, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int why = errno;
    ::close(descriptor);
    throw std::runtime_error(
        fmt::format("cannot write the lock file {}: {}", file.string(), std::strerror(why)));
  }
  return descriptor;
}

}  // namespace

OutputFolderLock::OutputFolderLock(const std::filesystem::path& directory,
                                   const std::string& shard) {
  require_output_folder(directory);
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("cannot create the folder {}: {}", directory.string(), ec.message()));
  }
  folder_descriptor_ =
      lock_file(directory, directory / kOutputLockName, shard.empty() ? LOCK_EX : LOCK_SH);
  if (shard.empty()) return;
  try {
    shard_descriptor_ =
        lock_file(directory, directory / fmt::format(".ctrlbench.{}.lock", shard), LOCK_EX);
  } catch (...) {
    ::close(folder_descriptor_);
    throw;
  }
}

OutputFolderLock::~OutputFolderLock() {
  // Closing releases the flocks.
  if (shard_descriptor_ >= 0) ::close(shard_descriptor_);
  if (folder_descriptor_ >= 0) ::close(folder_descriptor_);
}

}  // namespace ctrlbench
