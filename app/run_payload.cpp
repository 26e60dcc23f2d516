#include "app/run_payload.hpp"

#include <sstream>

#include "core/run/file_output.hpp"

namespace ctrlbench::cli {

std::string run_payload(const RunSpec& spec, const RunResult& result, bool write_csv) {
  const bool csv = write_csv && result.log.has_value();
  std::string payload = run_entry(spec, result, csv).dump();
  payload += '\n';
  if (csv) {
    std::ostringstream text;
    result.log->write_csv(text);
    payload += text.str();
  }
  return payload;
}

RunHashes selected_run_hashes(const Suite& suite, const std::vector<std::size_t>& indices) {
  RunHashes hashes;
  for (const std::size_t index : indices) {
    hashes.emplace(index, results_run_hash(suite.runs.at(index).resolved_json()));
  }
  return hashes;
}

FinishedRun parse_run_payload(const std::string& payload) {
  const std::size_t end = payload.find('\n');
  FinishedRun run;
  run.entry =
      nlohmann::json::parse(payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(end));
  run.csv = payload.substr(end + 1);
  return run;
}

}  // namespace ctrlbench::cli
