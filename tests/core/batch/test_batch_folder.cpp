// BatchFolder (core/batch/batch_folder.hpp): what a batch command does with an earlier batch's
// outputs for each of --force, --resume and neither, and the folder's lock while it is held.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/batch/batch_folder.hpp"
#include "core/error.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

BatchFolderLayout folder_layout(const std::filesystem::path& dir, bool interrupted) {
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.journal = dir / "journal.jsonl";
  layout.outputs = {dir / "report.json"};
  layout.batch = "run";
  layout.interrupted = [interrupted]() -> std::optional<std::string> {
    if (!interrupted) return std::nullopt;
    return std::string("3 of the 5 runs of an interrupted run");
  };
  return layout;
}

void touch_file(const std::filesystem::path& file) { std::ofstream(file) << "x\n"; }

std::string folder_refusal(const BatchFolderLayout& layout, EarlierOutputs mode) {
  try {
    const BatchFolder folder(layout, mode);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a new folder is made and nothing in it is refused") {
  const auto dir = test::scratch_directory("batch-folder-new") / "out";
  for (const auto mode : {EarlierOutputs::kRefuse, EarlierOutputs::kResume}) {
    const BatchFolder folder(folder_layout(dir, false), mode);
    CHECK(std::filesystem::is_directory(dir));
    CHECK_FALSE(folder.resumes());
  }
}

TEST_CASE("an interrupted journal is kept unless --resume or --force says what to do") {
  const auto dir = test::scratch_directory("batch-folder-interrupted");
  touch_file(dir / "journal.jsonl");
  const auto layout = folder_layout(dir, true);
  CHECK(folder_refusal(layout, EarlierOutputs::kRefuse) ==
        (dir / "journal.jsonl").string() +
            ": holds 3 of the 5 runs of an interrupted run; allowed: --resume to continue it, "
            "--force to start again, or another --out");
  CHECK(BatchFolder(layout, EarlierOutputs::kResume).resumes());
  CHECK_FALSE(BatchFolder(layout, EarlierOutputs::kReplace).resumes());
  CHECK(test::file_text(dir / "journal.jsonl") == "x\n");  // the check itself writes nothing
}

TEST_CASE("a finished batch's outputs are replaced only with --force") {
  const auto dir = test::scratch_directory("batch-folder-finished");
  touch_file(dir / "report.json");
  const auto layout = folder_layout(dir, false);
  CHECK(folder_refusal(layout, EarlierOutputs::kRefuse) ==
        dir.string() +
            ": holds the outputs of an earlier run (report.json); allowed: --force to replace "
            "them, --resume to continue an unfinished one, or another --out");
  // Nothing to continue: --resume would start afresh over them.
  CHECK(folder_refusal(layout, EarlierOutputs::kResume) ==
        dir.string() +
            ": holds the outputs of an earlier run (report.json) but no journal.jsonl to "
            "continue; allowed: --force to replace them, or another --out");
  CHECK_NOTHROW(BatchFolder(layout, EarlierOutputs::kReplace));

  // A complete journal (not an interrupted one) is an earlier output too.
  touch_file(dir / "journal.jsonl");
  CHECK_THAT(folder_refusal(layout, EarlierOutputs::kRefuse),
             Catch::Contains("(journal.jsonl, report.json)"));
  CHECK(BatchFolder(layout, EarlierOutputs::kResume).resumes());
}

TEST_CASE("a folder is held by one batch at a time, and shards share it") {
  const auto dir = test::scratch_directory("batch-folder-lock");
  auto layout = folder_layout(dir, false);
  {
    const BatchFolder held(layout, EarlierOutputs::kRefuse);
    CHECK_THAT(folder_refusal(layout, EarlierOutputs::kReplace), Catch::Contains("is in use"));
  }
  CHECK_NOTHROW(BatchFolder(layout, EarlierOutputs::kRefuse));

  auto first = layout;
  first.lock_name = "journal-1-of-2";
  first.journal = dir / "journal-1-of-2.jsonl";
  auto second = first;
  second.lock_name = "journal-2-of-2";
  second.journal = dir / "journal-2-of-2.jsonl";
  const BatchFolder one(first, EarlierOutputs::kRefuse);
  CHECK_NOTHROW(BatchFolder(second, EarlierOutputs::kRefuse));
  CHECK_THAT(folder_refusal(first, EarlierOutputs::kRefuse), Catch::Contains("is in use"));
  CHECK_THAT(folder_refusal(layout, EarlierOutputs::kRefuse), Catch::Contains("is in use"));
}

TEST_CASE("a command without a journal refuses only its own outputs, and offers no --resume") {
  const auto dir = test::scratch_directory("batch-folder-merge");
  touch_file(dir / "results-1-of-2.jsonl");  // a shard's journal: the merge's input
  BatchFolderLayout layout;
  layout.directory = dir;
  layout.outputs = {dir / "report.json"};
  layout.batch = "merge";
  CHECK_NOTHROW(BatchFolder(layout, EarlierOutputs::kRefuse));
  touch_file(dir / "report.json");
  CHECK(folder_refusal(layout, EarlierOutputs::kRefuse) ==
        dir.string() +
            ": holds the outputs of an earlier merge (report.json); allowed: --force to replace "
            "them, or another --out");
  CHECK_NOTHROW(BatchFolder(layout, EarlierOutputs::kReplace));
}
