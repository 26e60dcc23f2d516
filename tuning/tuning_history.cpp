#include "tuning/tuning_history.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/text_file.hpp"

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

/// The job a record line belongs to; throws InputError naming `file` for another line.
JobKey job_of(const std::string& line, const std::filesystem::path& file, std::size_t number,
              const std::string& allowed) {
  const auto refuse = [&]() {
    throw InputError(
        file.string(), "",
        fmt::format("line {} is not an evaluation record; allowed: {}", number, allowed));
  };
  if (!Json::accept(line)) refuse();
  const Json record = Json::parse(line);
  if (!record.is_object() || !record.contains("section") || !record.contains("controller") ||
      !record.at("section").is_string() || !record.at("controller").is_string()) {
    refuse();
  }
  return {record.at("section").get<std::string>(), record.at("controller").get<std::string>()};
}

}  // namespace

Json history_header(const Suite& suite, const std::vector<Json>& declarations,
                    const std::optional<TuningShard>& shard) {
  return {{"suite", suite.name},
          {"suite_sha256", suite.sha256},
          {"sections", declarations},
          {"shard", shard ? Json::array({shard->index, shard->count}) : Json()}};
}

Json history_record(const std::string& section, const std::string& controller,
                    const CandidateEvaluation& evaluation) {
  Json record = evaluation.to_json();
  record["section"] = section;
  record["controller"] = controller;
  return record;
}

RecordedEvaluations resume_history(const std::filesystem::path& file, const Json& header) {
  const std::vector<std::string> lines = whole_lines(read_text_file(file, FileKind::kResults));
  const std::string allowed =
      "the history of an interrupted `ctrlbench tune` of this suite, or a fresh start with "
      "--force";
  if (lines.empty() || !Json::accept(lines[0]) || Json::parse(lines[0]) != header) {
    throw InputError(file.string(), "",
                     fmt::format("it is not the history of this tuning (another suite, "
                                 "section, training set, optimizer or shard); allowed: {}",
                                 allowed));
  }
  RecordedEvaluations out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const JobKey job = job_of(lines[i], file, i + 1, allowed);
    try {
      out[job].push_back(CandidateEvaluation::from_json(Json::parse(lines[i])));
    } catch (const Json::exception&) {
      throw InputError(
          file.string(), "",
          fmt::format("line {} is not an evaluation record; allowed: {}", i + 1, allowed));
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
    if (lines.empty() || !Json::accept(lines[0]) || Json::parse(lines[0]) != shard_headers[f]) {
      throw InputError(file.string(), "",
                       fmt::format("its header is not this tuning's shard; allowed: {}", allowed));
    }
    for (std::size_t i = 1; i < lines.size(); ++i) {
      by_job[job_of(lines[i], file, i + 1, allowed)].push_back(lines[i]);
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
