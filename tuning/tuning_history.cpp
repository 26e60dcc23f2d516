#include "tuning/tuning_history.hpp"

#include <algorithm>
#include <climits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;
using JobKey = std::pair<std::string, std::string>;

JobKey job_of(const Json& record) {
  return {record.at("section").get<std::string>(), record.at("controller").get<std::string>()};
}

/// The history journal of the tuning whose header is `header`: any other header is refused
/// (`problem`), and an older history's header says its version.
JournalFormat history_format(const Json& header, const std::string& problem,
                             const std::string& allowed) {
  JournalFormat format;
  format.name = "tuning history";
  format.check_header = [header, problem, allowed](const Json& first, const std::string& file) {
    if (first == header) return;
    if (first.is_object() && first.contains("suite_sha256") &&
        first.value("schema_version", Json(1)) != header.at("schema_version")) {
      throw InputError(file, "schema_version",
                       fmt::format("a history of version {}, whose records carry no checksum; "
                                   "allowed: version {} ({})",
                                   printable_excerpt(first.value("schema_version", Json(1)).dump()),
                                   kHistorySchemaVersion, allowed),
                       1);
    }
    throw InputError(file, "", fmt::format("{}; allowed: {}", problem, allowed), 1);
  };
  format.record_key = history_key;
  format.check_record = [allowed](const Json& record) -> std::optional<ShapeProblem> {
    if (record.is_object() && record.contains("section") && record.contains("controller") &&
        record.at("section").is_string() && record.at("controller").is_string()) {
      return std::nullopt;
    }
    return ShapeProblem{"", fmt::format("not an evaluation record; allowed: {}", allowed)};
  };
  format.foreign = "another tuning";
  format.advice = "remove it and the lines after it to evaluate them again";
  return format;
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

std::string history_key(const Json& header) { return sha256_hex(header.dump()); }

std::string history_record_checksum(const Json& header, const Json& record) {
  return journal_record_checksum(history_key(header), record);
}

Json history_record(const Json& header, const std::string& section, const std::string& controller,
                    const CandidateEvaluation& evaluation) {
  Json record = evaluation.to_json();
  record["section"] = section;
  record["controller"] = controller;
  record["sha256"] = history_record_checksum(header, record);
  return record;
}

ResumedHistory resume_history(const std::filesystem::path& file, const Json& header) {
  const std::string allowed =
      "the history of an interrupted `ctrlbench tune` of this suite, or a fresh start with "
      "--force";
  const JournalText previous = read_journal(
      file, history_format(header,
                           "it is not the history of this tuning (another suite, section, "
                           "training set, optimizer or shard)",
                           allowed));
  RecordedEvaluations recorded;
  for (std::size_t k = 0; k < previous.records.size(); ++k) {
    const Json& record = previous.records[k];
    try {
      recorded[job_of(record)].push_back(CandidateEvaluation::from_json(record));
    } catch (const Json::exception&) {
      throw InputError(file.string(), "",
                       fmt::format("not an evaluation record; allowed: {}", allowed),
                       static_cast<int>(std::min<std::size_t>(previous.record_lines[k], INT_MAX)));
    }
  }
  return {JournalWriter::reopen(file, previous, history_key(header)), std::move(recorded)};
}

std::vector<std::string> merged_history(const std::vector<std::filesystem::path>& shard_files,
                                        const std::vector<Json>& shard_headers, const Json& header,
                                        const std::vector<JobKey>& jobs) {
  ShardJournals shards;
  shards.files = shard_files;
  for (const Json& shard_header : shard_headers) {
    shards.formats.push_back(history_format(shard_header, "its header is not this tuning's shard",
                                            "the history a shard of this tuning wrote"));
  }
  // A section id and a controller type hold no newline (they are file names): the pair joined
  // by one is a key of the job.
  const auto group_of = [](const JobKey& job) { return job.first + '\n' + job.second; };
  shards.group = [&](const Json& record) { return group_of(job_of(record)); };
  for (const JobKey& job : jobs) shards.order.push_back(group_of(job));
  shards.missing = [](const std::string& group) {
    const auto cut = group.find('\n');
    return fmt::format(
        "no shard's history has an evaluation of '{}' in section '{}'; allowed: "
        "the histories of every shard",
        group.substr(cut + 1), group.substr(0, cut));
  };
  return merged_shard_journals(shards, header, history_key(header));
}

}  // namespace ctrlbench
