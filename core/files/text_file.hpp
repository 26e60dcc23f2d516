// Whole-file reads with errors that name the file, and atomic writes: the content goes to a
// temporary file in the same directory, is flushed, then renamed over the final name, so a reader
// never sees a half-written file.
//
// Every file ctrlbench reads is first checked to be a regular file (a symbolic link to one is
// fine) no larger than the limit of its kind: /dev/zero, a FIFO or a socket named as a suite or
// a model would otherwise be read without end or block for ever. The limits are documented in
// docs/hardening.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace ctrlbench {

/// What a file is read as; each kind has its own size limit.
enum class FileKind {
  kSuite,    ///< a suite file
  kModel,    ///< a URDF or MJCF model
  kReport,   ///< report.json
  kResults,  ///< a results file (results.jsonl)
  kPlugin,   ///< a controller plugin (.so)
  kOther,    ///< any other input
};

/// The largest file of `kind` ctrlbench reads, in bytes.
std::uintmax_t max_file_size(FileKind kind);

/// \brief Throws InputError("FILE", "", ...) unless `file` is a regular file (after following
/// symbolic links) of at most max_file_size(kind) bytes: for a missing file "cannot read: REASON",
/// for a device, FIFO, socket or directory "not a regular file (it is a FIFO); allowed: ...".
/// For paths handed to a library that opens the file itself (dlopen, MuJoCo).
void require_regular_file(const std::filesystem::path& file, FileKind kind);

/// \brief The bytes of `file`, checked as require_regular_file does before it is opened, then
/// again on the open descriptor, and read to at most the limit. Throws InputError naming the file.
std::string read_text_file(const std::filesystem::path& file, FileKind kind = FileKind::kOther);

/// \brief Throws InputError("FILE", "", ...) unless `file` may be replaced by a regular file:
/// it does not exist, or it is a regular file (not a symbolic link, a FIFO, a device, a socket or
/// a directory). A rename over /dev/null or a FIFO would replace it, not write into it.
void require_replaceable_file(const std::filesystem::path& file);

/// The folder that holds `file`: "." for a bare file name ("tuned.json"), whose parent_path()
/// is empty.
std::filesystem::path folder_of(const std::filesystem::path& file);

/// \brief require_replaceable_file, and the folder that is to hold `file` exists: an output
/// file named on the command line is checked before anything is computed, and its folder is
/// never created for it.
void require_output_file(const std::filesystem::path& file);

/// Writes through `write` into a temporary file next to `file`, then renames it to `file`.
/// On any failure the temporary file is removed and `file` is left as it was; the error says why
/// (the system's reason). A `file` that exists and is not a regular file is refused with
/// InputError (require_replaceable_file) before anything is written.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);
/// The same with the bytes at hand: written as they are, without a copy through a stream.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace ctrlbench
