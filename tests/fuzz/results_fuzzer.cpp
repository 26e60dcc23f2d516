// libFuzzer target: results-file text through what `--resume` and `ctrlbench merge` do with it:
// the reader (parse_results_text: header and record shapes, checksums), the check of the records
// against the runs expected, and the report built from the records. Any input must end in a
// report or an InputError whose line lies in the text; anything else is a finding. Checksums
// make most mutations fail early; the seeds then keep the valid records that reach the report.
//   ./build-fuzz/tests/ctrlbench_results_fuzzer -max_total_time=60 CORPUS SEEDS
// with SEEDS a folder holding tests/bad_inputs/results_*.jsonl (docs/hardening.md, Fuzzing).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "app/suite_report.hpp"
#include "core/error.hpp"
#include "core/report/results_log.hpp"

namespace {

using namespace ctrlbench;

/// `text` with the checksum of every record line that is a JSON object made right, so that
/// mutations reach the shape checks and the report behind the checksum.
std::string with_checksums(const std::string& text) {
  std::string out, run_hash;
  std::size_t start = 0;
  for (std::size_t line = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string piece = text.substr(start, end - start);
    const auto value = nlohmann::json::parse(piece, nullptr, false);
    if (line == 0 && value.is_object() && value.contains("run_hash") &&
        value.at("run_hash").is_string()) {
      run_hash = value.at("run_hash").get<std::string>();
    } else if (line > 0 && value.is_object()) {
      nlohmann::json record = value;
      record["sha256"] = results_record_checksum(run_hash, record);
      piece = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    out += piece;
    if (end < text.size()) out += '\n';
    start = end + 1;
  }
  return out;
}

void read_like_resume_and_merge(const std::string& text) {
  const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
  try {
    const ResultsFile results = parse_results_text(text, "fuzz.jsonl");
    // --resume: the records against the runs expected (here: whatever the records claim, and
    // one run that no record holds).
    RunHashes expected;
    for (const auto& record : results.records) {
      expected.emplace(record.at("index").get<std::size_t>(),
                       record.at("run_hash").get<std::string>());
    }
    require_expected_runs(results, expected, "fuzz.jsonl");
    // merge: the report of the records, as one process that ran them would write it.
    std::map<std::size_t, nlohmann::json> entries;
    for (const auto& record : results.records) {
      entries.emplace(record.at("index").get<std::size_t>(), record.at("run"));
    }
    cli::complete_report(results.header, entries);
  } catch (const InputError& error) {
    if (error.line() < 0 || error.line() > lines) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  read_like_resume_and_merge(text);
  read_like_resume_and_merge(with_checksums(text));
  return 0;
}
