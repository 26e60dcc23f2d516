#include "falsification/falsify_history.hpp"

#include <algorithm>
#include <climits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

JournalFormat falsify_history_format(const Json& header, const std::string& problem,
                                     const std::string& allowed) {
  JournalFormat format;
  format.name = "falsification history";
  format.check_header = [header, problem, allowed](const Json& first, const std::string& file) {
    if (first == header) return;
    throw InputError(file, "", fmt::format("{}; allowed: {}", problem, allowed), 1);
  };
  format.record_key = falsify_history_key;
  format.check_record = [allowed](const Json& record) -> std::optional<ShapeProblem> {
    if (record.is_object() && record.contains("job") && record.at("job").is_string() &&
        record.contains("replicate") && record.at("replicate").is_number_integer() &&
        record.contains("kind") && record.at("kind").is_string() && record.contains("case") &&
        record.at("case").is_object()) {
      return std::nullopt;
    }
    return ShapeProblem{"", fmt::format("not a case record; allowed: {}", allowed)};
  };
  format.foreign = "another falsification";
  format.advice = "remove it and the lines after it to run those cases again";
  return format;
}

}  // namespace

Json falsify_history_header(const FalsifyPlan& plan, const std::optional<BatchShard>& shard) {
  Json jobs = Json::array();
  for (const auto& job : plan.jobs) jobs.push_back(plan.counterexample_id(job));
  return {{"schema", "ctrlbench.falsify-history"},
          {"schema_version", kFalsifyHistorySchemaVersion},
          {"suite", plan.suite.name},
          {"suite_sha256", plan.suite.sha256},
          {"run_hash", plan.suite.run_hash},
          {"tuned", plan.suite.tuned_provenance},
          {"jobs", std::move(jobs)},
          {"shard", shard ? Json::array({shard->index, shard->count}) : Json()}};
}

std::string falsify_history_key(const Json& header) { return sha256_hex(header.dump()); }

Json falsify_history_record(const Json& header, const FalsifySearchKey& search,
                            const FalsifyCase& falsify_case) {
  Json record = {{"job", std::get<0>(search)},
                 {"replicate", std::get<1>(search)},
                 {"kind", std::get<2>(search)},
                 {"case", falsify_case.to_json()}};
  record["sha256"] = journal_record_checksum(falsify_history_key(header), record);
  return record;
}

ResumedFalsifyHistory resume_falsify_history(const std::filesystem::path& file,
                                             const Json& header) {
  const std::string allowed =
      "the history of an interrupted `ctrlbench falsify` of this suite, or a fresh start with "
      "--force";
  const JournalText previous = read_journal(
      file, falsify_history_format(header,
                                   "it is not the history of this falsification (another suite, "
                                   "selection, tuned gains or shard)",
                                   allowed));
  RecordedCases recorded;
  for (std::size_t k = 0; k < previous.records.size(); ++k) {
    const Json& record = previous.records[k];
    try {
      recorded[{record.at("job").get<std::string>(), record.at("replicate").get<long long>(),
                record.at("kind").get<std::string>()}]
          .push_back(FalsifyCase::from_json(record.at("case")));
    } catch (const Json::exception&) {
      throw InputError(file.string(), "case",
                       fmt::format("not a case record; allowed: {}", allowed),
                       static_cast<int>(std::min<std::size_t>(previous.record_lines[k], INT_MAX)));
    }
  }
  return {JournalWriter::reopen(file, previous, falsify_history_key(header)), std::move(recorded)};
}

std::vector<std::string> merged_falsify_history(const FalsifyPlan& plan,
                                                const std::vector<std::filesystem::path>& files,
                                                const std::vector<Json>& shard_headers,
                                                const Json& header) {
  ShardJournals shards;
  shards.files = files;
  for (const Json& shard_header : shard_headers) {
    shards.formats.push_back(
        falsify_history_format(shard_header, "its header is not this falsification's shard",
                               "the history a shard of this falsification wrote"));
  }
  shards.group = [](const Json& record) { return record.at("job").get<std::string>(); };
  for (const auto& job : plan.jobs) shards.order.push_back(plan.counterexample_id(job));
  shards.missing = [](const std::string& job) {
    return fmt::format(
        "no shard's history has a case of job '{}'; allowed: the histories of "
        "every shard",
        job);
  };
  return merged_shard_journals(shards, header, falsify_history_key(header));
}

}  // namespace ctrlbench
