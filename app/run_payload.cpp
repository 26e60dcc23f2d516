#include "app/run_payload.hpp"

#include "core/run/file_output.hpp"

namespace ctrlbench::cli {

std::string run_payload(const RunSpec& spec, const RunResult& result, bool write_csv) {
  const bool csv = write_csv && result.log.has_value();
  std::string payload = run_entry(spec, result, csv).dump();
  payload += '\n';
  if (csv) result.log->append_csv(payload);  // reserved once: no reallocation while it grows
  return payload;
}

RunHashes selected_run_hashes(const Suite& suite, const std::vector<std::size_t>& indices) {
  RunHashes hashes;
  for (const std::size_t index : indices) {
    hashes.emplace(index, results_run_hash(suite.runs.at(index).resolved_json()));
  }
  return hashes;
}

FinishedRun parse_run_payload(std::string&& payload) {
  FinishedRun run;
  run.csv_offset = payload.find('\n');
  run.entry = nlohmann::json::parse(payload.begin(),
                                    payload.begin() + static_cast<std::ptrdiff_t>(run.csv_offset));
  ++run.csv_offset;
  run.payload = std::move(payload);  // the CSV stays where it is: no copy of megabytes
  return run;
}

}  // namespace ctrlbench::cli
