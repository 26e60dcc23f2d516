// libFuzzer target: history.jsonl text through what `tune --resume` and `tune --merge` do with
// it: resume_history (the header, each record's checksum, each evaluation read back) and
// merged_history (the shards' histories joined and signed again); and through what `falsify
// --resume` does with it: resume_falsify_history (each case read back). The input's first line is
// taken as the tuning's own header, and every record line that is a JSON object is signed for
// it, so that mutations reach the record readers behind the checksum; the unsigned input is
// read too. Any input must end in evaluations or an InputError whose line lies in the text;
// anything else is a finding.
//   ./build-fuzz/tests/ctrlbench_history_fuzzer -max_total_time=60 CORPUS SEEDS
// with SEEDS a folder holding tests/fuzz/seeds/history/* (docs/hardening.md, Fuzzing).
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "core/error.hpp"
#include "falsification/falsify_history.hpp"
#include "tuning/tuning_history.hpp"

namespace {

using namespace ctrlbench;
using Json = nlohmann::json;

const std::filesystem::path& scratch_file() {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("ctrlbench-history-fuzz-" + std::to_string(::getpid()) + ".jsonl");
  return file;
}

/// The first line as a header (null when it is not JSON).
Json header_of(const std::string& text) {
  return Json::parse(text.substr(0, text.find('\n')), nullptr, false);
}

/// `text` with every record line that is a JSON object signed with `key`.
std::string signed_for(const std::string& text, const std::string& key) {
  std::string out;
  std::size_t start = 0;
  for (std::size_t line = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string piece = text.substr(start, end - start);
    Json record = Json::parse(piece, nullptr, false);
    if (line > 0 && record.is_object()) {
      record["sha256"] = journal_record_checksum(key, record);
      piece = record.dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    out += piece;
    if (end < text.size()) out += '\n';
    start = end + 1;
  }
  return out;
}

void read_like_resume_and_merge(const std::string& text, const Json& header) {
  const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
  const auto line_in_text = [&](const InputError& error) {
    if (error.line() < 0 || error.line() > lines) __builtin_trap();
  };
  const auto write = [&] {
    std::ofstream file(scratch_file(), std::ios::binary | std::ios::trunc);
    file << text;
  };
  write();
  std::set<std::pair<std::string, std::string>> jobs;
  try {
    for (const auto& [job, evaluations] : resume_history(scratch_file(), header).recorded) {
      jobs.insert(job);
    }
  } catch (const InputError& error) {
    line_in_text(error);
  }
  write();  // resume cut off a torn last line
  try {
    merged_history({scratch_file()}, {header}, Json::object({{"merged", true}}),
                   {jobs.begin(), jobs.end()});
  } catch (const InputError& error) {
    line_in_text(error);
  }
}

void read_like_falsify_resume(const std::string& text, const Json& header) {
  const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
  {
    std::ofstream file(scratch_file(), std::ios::binary | std::ios::trunc);
    file << text;
  }
  try {
    resume_falsify_history(scratch_file(), header);
  } catch (const InputError& error) {
    if (error.line() < 0 || error.line() > lines) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Json header = header_of(text);
  if (header.is_discarded()) {
    read_like_resume_and_merge(text, Json::object());
    read_like_falsify_resume(text, Json::object());
    return 0;
  }
  read_like_resume_and_merge(text, header);
  read_like_resume_and_merge(signed_for(text, history_key(header)), header);
  read_like_falsify_resume(text, header);
  read_like_falsify_resume(signed_for(text, falsify_history_key(header)), header);
  return 0;
}
