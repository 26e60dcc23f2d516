#include "core/batch/batch_folder.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace ctrlbench {

namespace {

/// The names of the earlier outputs that exist, journal included, for the refusal.
std::vector<std::string> earlier_files(const BatchFolderLayout& layout) {
  std::vector<std::string> found;
  if (!layout.journal.empty() && std::filesystem::exists(layout.journal)) {
    found.push_back(layout.journal.filename().string());
  }
  for (const auto& output : layout.outputs) {
    if (std::filesystem::exists(output)) found.push_back(output.filename().string());
  }
  return found;
}

}  // namespace

BatchFolder::BatchFolder(const BatchFolderLayout& layout, EarlierOutputs mode)
    : lock_(layout.directory, layout.lock_name) {
  if (mode == EarlierOutputs::kReplace) return;
  const bool has_journal = !layout.journal.empty() && std::filesystem::exists(layout.journal);
  if (mode == EarlierOutputs::kResume) {
    resumes_ = has_journal;
    const auto found = earlier_files(layout);
    if (!resumes_ && !found.empty()) {
      throw InputError(
          layout.directory.string(), "",
          fmt::format("holds the outputs of an earlier {} ({}) but no {} to "
                      "continue; allowed: --force to replace them, or another --out",
                      layout.batch, fmt::join(found, ", "), layout.journal.filename().string()));
    }
    return;
  }
  if (const auto interrupted =
          has_journal && layout.interrupted ? layout.interrupted() : std::nullopt) {
    throw InputError(layout.journal.string(), "",
                     fmt::format("holds {}; allowed: --resume to continue it, --force to start "
                                 "again, or another --out",
                                 *interrupted));
  }
  if (const auto found = earlier_files(layout); !found.empty()) {
    // A command without a journal (a merge) has no --resume to offer.
    throw InputError(layout.directory.string(), "",
                     fmt::format("holds the outputs of an earlier {} ({}); allowed: --force to "
                                 "replace them, {}or another --out",
                                 layout.batch, fmt::join(found, ", "),
                                 layout.journal.empty() ? ""
                                                        : "--resume to continue an unfinished "
                                                          "one, "));
  }
}

}  // namespace ctrlbench
