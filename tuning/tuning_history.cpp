#include "tuning/tuning_history.hpp"

#include <algorithm>
#include <climits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;
using JobKey = std::pair<std::string, std::string>;

/// The file's whole lines; a last line without its newline (cut short by a kill) is dropped.
std::vector<std::string> whole_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

/// A record line checked: JSON, an object with the section and controller it belongs to, and
/// the checksum it was written with under `header`. Throws InputError naming `file` and the line.
Json checked_record(const std::string& line, const Json& header, const std::filesystem::path& file,
                    std::size_t number, const std::string& allowed) {
  const int line_number = static_cast<int>(std::min<std::size_t>(number, INT_MAX));
  const auto refuse = [&]() {
    throw InputError(file.string(), "",
                     fmt::format("not an evaluation record; allowed: {}", allowed), line_number);
  };
  Json record;
  try {
    record = parse_json_text(line, file.string());
  } catch (const InputError&) {
    refuse();
  }
  if (!record.is_object() || !record.contains("section") || !record.contains("controller") ||
      !record.at("section").is_string() || !record.at("controller").is_string()) {
    refuse();
  }
  const auto checksum = record.find("sha256");
  if (checksum == record.end() || !checksum->is_string() ||
      *checksum != history_record_checksum(header, record)) {
    throw InputError(file.string(), "sha256",
                     "the record does not match its checksum: it was changed after ctrlbench "
                     "wrote it, or comes from another tuning; remove it and the lines after it "
                     "to evaluate them again",
                     line_number);
  }
  return record;
}

JobKey job_of(const Json& record) {
  return {record.at("section").get<std::string>(), record.at("controller").get<std::string>()};
}

/// Whether `line` is the header `header`; an older history's header says so in the message.
void require_header(const std::vector<std::string>& lines, const Json& header,
                    const std::filesystem::path& file, const std::string& problem,
                    const std::string& allowed) {
  Json first;
  if (!lines.empty()) {
    try {
      first = parse_json_text(lines[0], file.string());
    } catch (const InputError&) {
      first = Json();
    }
  }
  if (first == header) return;
  if (first.is_object() && first.contains("suite_sha256") &&
      first.value("schema_version", Json(1)) != header.at("schema_version")) {
    throw InputError(file.string(), "schema_version",
                     fmt::format("a history of version {}, whose records carry no checksum; "
                                 "allowed: version {} ({})",
                                 printable_excerpt(first.value("schema_version", Json(1)).dump()),
                                 kHistorySchemaVersion, allowed),
                     1);
  }
  throw InputError(file.string(), "", fmt::format("{}; allowed: {}", problem, allowed), 1);
}

}  // namespace

Json history_header(const Suite& suite, const std::vector<Json>& declarations,
                    const std::optional<BatchShard>& shard) {
  return {{"schema_version", kHistorySchemaVersion},
          {"suite", suite.name},
          {"suite_sha256", suite.sha256},
          {"sections", declarations},
          {"shard", shard ? Json::array({shard->index, shard->count}) : Json()}};
}

std::string history_record_checksum(const Json& header, Json record) {
  record.erase("sha256");
  return sha256_hex(sha256_hex(header.dump()) + "\n" + record.dump());
}

Json history_record(const Json& header, const std::string& section, const std::string& controller,
                    const CandidateEvaluation& evaluation) {
  Json record = evaluation.to_json();
  record["section"] = section;
  record["controller"] = controller;
  record["sha256"] = history_record_checksum(header, record);
  return record;
}

RecordedEvaluations resume_history(const std::filesystem::path& file, const Json& header) {
  const std::vector<std::string> lines = whole_lines(read_text_file(file, FileKind::kResults));
  const std::string allowed =
      "the history of an interrupted `ctrlbench tune` of this suite, or a fresh start with "
      "--force";
  require_header(lines, header, file,
                 "it is not the history of this tuning (another suite, section, training set, "
                 "optimizer or shard)",
                 allowed);
  RecordedEvaluations out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Json record = checked_record(lines[i], header, file, i + 1, allowed);
    try {
      out[job_of(record)].push_back(CandidateEvaluation::from_json(record));
    } catch (const Json::exception&) {
      throw InputError(file.string(), "",
                       fmt::format("not an evaluation record; allowed: {}", allowed),
                       static_cast<int>(std::min<std::size_t>(i + 1, INT_MAX)));
    }
  }
  write_file_atomically(file, [&](std::ostream& stream) {
    for (const auto& line : lines) stream << line << '\n';
  });
  return out;
}

std::vector<std::string> merged_history(const std::vector<std::filesystem::path>& shard_files,
                                        const std::vector<Json>& shard_headers, const Json& header,
                                        const std::vector<JobKey>& jobs) {
  std::map<JobKey, std::vector<std::string>> by_job;
  const std::string allowed = "the history a shard of this tuning wrote";
  for (std::size_t f = 0; f < shard_files.size(); ++f) {
    const std::filesystem::path& file = shard_files[f];
    const std::string text = read_text_file(file, FileKind::kResults);
    if (!text.empty() && text.back() != '\n') {
      throw InputError(file.string(), "",
                       fmt::format("its last line is cut short: the shard did not finish; "
                                   "allowed: {}, finished (run the shard again with --resume)",
                                   allowed));
    }
    const std::vector<std::string> lines = whole_lines(text);
    require_header(lines, shard_headers[f], file, "its header is not this tuning's shard", allowed);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      Json record = checked_record(lines[i], shard_headers[f], file, i + 1, allowed);
      // Signed again for the merged history, as the unsharded tuning signs it.
      record["sha256"] = history_record_checksum(header, record);
      by_job[job_of(record)].push_back(record.dump());
    }
  }
  std::vector<std::string> out = {header.dump()};
  for (const JobKey& job : jobs) {
    const auto it = by_job.find(job);
    if (it == by_job.end()) {
      throw InputError("", "",
                       fmt::format("no shard's history has an evaluation of '{}' in section "
                                   "'{}'; allowed: the histories of every shard",
                                   job.second, job.first));
    }
    out.insert(out.end(), it->second.begin(), it->second.end());
  }
  return out;
}

}  // namespace ctrlbench
