#include "core/report/results_log.hpp"

#include <algorithm>
#include <climits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/report/report_shape.hpp"
#include "core/sweep/parameter_path.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

/// The header without what may differ between equal runs: where the suite file was given from
/// and its bytes (the run hash covers what the runs are).
Json identity(const Json& header, bool with_selection) {
  Json id = {{"schema", header.value("schema", Json())},
             {"schema_version", header.value("schema_version", Json())},
             {"run_hash", header.value("run_hash", Json())}};
  Json build = header.value("provenance", Json::object());
  if (build.is_object()) {
    build.erase("suite_file");
    build.erase("suite_sha256");
  }
  id["build"] = build;
  if (with_selection) id["selection"] = header.value("selection", Json());
  return id;
}

/// The header's group_by paths are read as parameter paths when the report is built: one that
/// is not a path is refused here, with the header's line.
void require_parameter_paths(const Json& header, const std::string& file) {
  const Json& sweeps = header.at("sweeps");
  for (std::size_t s = 0; s < sweeps.size(); ++s) {
    const Json& by = sweeps[s].at("group_by");
    for (std::size_t k = 0; k < by.size(); ++k) {
      const std::string path = fmt::format("sweeps[{}].group_by[{}]", s, k);
      try {
        ParameterPath::parse(by[k].get<std::string>(), path);
      } catch (const InputError& error) {
        throw InputError(file, path, error.detail(), 1);
      }
    }
  }
}

const JsonShape& record_shape() {
  static const JsonShape kShape = JsonShape::object({
      required_member("index", JsonShape::count()),
      required_member("run", report_run_shape()),
      required_member("run_hash", JsonShape::string()),
      required_member("sha256", JsonShape::string()),
  });
  return kShape;
}

}  // namespace

std::string results_run_hash(const Json& resolved_run) { return sha256_hex(resolved_run.dump()); }

// Keyed with the suite's run hash: a record moved to the results of another suite no longer
// matches.
std::string results_record_checksum(const std::string& suite_run_hash, const Json& record) {
  return journal_record_checksum(suite_run_hash, record);
}

const JournalFormat& results_journal_format() {
  static const JournalFormat kFormat = [] {
    JournalFormat format;
    format.name = "results file";
    format.check_header = [](const Json& header, const std::string& file) {
      if (header.is_null()) {
        throw InputError(file, "",
                         "not a ctrlbench results file: its first line is not a JSON header", 1);
      }
      // Json defaults only: value(key, "") would throw type_error on a header whose member
      // has another type, and this line is the first thing read of an untrusted file.
      if (!header.is_object() || header.value("schema", Json()) != kResultsSchema) {
        throw InputError(file, "",
                         "not a ctrlbench results file (its first line has no \"schema\": \"" +
                             std::string(kResultsSchema) + "\")",
                         1);
      }
      if (header.value("schema_version", Json()) != kResultsSchemaVersion) {
        throw InputError(
            file, "schema_version",
            fmt::format("results file version {} is not supported; this ctrlbench "
                        "reads version {}",
                        header.value("schema_version", Json()).dump(), kResultsSchemaVersion),
            1);
      }
      if (const auto problem = results_header_shape().check(header, "")) {
        throw InputError(file, problem->path, problem->detail, 1);
      }
      require_parameter_paths(header, file);
    };
    format.record_key = [](const Json& header) { return header.at("run_hash").get<std::string>(); };
    format.check_record = [](const Json& record) -> std::optional<ShapeProblem> {
      auto problem = record_shape().check(record, "");
      if (problem)
        problem->detail += "; a record is {\"index\", \"run\", \"run_hash\", \"sha256\"}";
      return problem;
    };
    format.foreign = "the results of another suite";
    format.advice = "remove the line to run that run again";
    return format;
  }();
  return kFormat;
}

ResultsFile read_results_file(const std::filesystem::path& file) {
  return read_journal(file, results_journal_format());
}

ResultsFile parse_results_text(const std::string& text, const std::string& file) {
  return parse_journal(text, file, results_journal_format());
}

void require_expected_runs(const ResultsFile& results, const RunHashes& expected,
                           const std::filesystem::path& file) {
  for (std::size_t k = 0; k < results.records.size(); ++k) {
    const Json& record = results.records[k];
    const auto index = record.at("index").get<std::size_t>();
    const int line = static_cast<int>(std::min<std::size_t>(results.record_lines[k], INT_MAX));
    const auto want = expected.find(index);
    if (want == expected.end()) {
      throw InputError(file.string(), "index",
                       fmt::format("run {} (index {}) is not one of the runs this command runs",
                                   record.at("run").at("id").dump(), index),
                       line);
    }
    if (record.at("run_hash") != want->second) {
      throw InputError(file.string(), "run_hash",
                       fmt::format("the record of run {} (index {}) is the result of another run "
                                   "than the suite's run at that index (run hash {} in the file, "
                                   "{} in the suite); remove the line to run it again",
                                   record.at("run").at("id").dump(), index,
                                   record.at("run_hash").get<std::string>().substr(0, 12),
                                   want->second.substr(0, 12)),
                       line);
    }
  }
}

void require_same_run(const Json& expected, const Json& found, const std::filesystem::path& file,
                      bool same_selection) {
  const Json want = identity(expected, same_selection);
  const Json have = identity(found, same_selection);
  if (want == have) return;
  std::string why;
  if (want.at("run_hash") != have.at("run_hash")) {
    why = fmt::format("it holds the runs of another suite (run hash {} here, {} in the file)",
                      want.at("run_hash").get<std::string>().substr(0, 12),
                      have.at("run_hash").is_string()
                          ? have.at("run_hash").get<std::string>().substr(0, 12)
                          : std::string("none"));
  } else if (want.at("build") != have.at("build")) {
    why =
        "it was written by another build of ctrlbench or with other plugins, whose numbers may "
        "differ";
  } else {
    why =
        fmt::format("it holds another selection of runs ({} in the file, {} here)",
                    have.value("selection", Json()).dump(), want.value("selection", Json()).dump());
  }
  throw InputError(
      file.string(), "",
      fmt::format("refusing the results file: {}; remove it, or choose another --out", why));
}

ResultsLog::ResultsLog(JournalWriter journal, std::vector<Json> previous, RunHashes expected)
    : file_(journal.file()),
      journal_(std::move(journal)),
      previous_(std::move(previous)),
      expected_(std::move(expected)) {}

ResultsLog::ResultsLog(ResultsLog&& other) noexcept
    : file_(std::move(other.file_)),
      journal_(std::move(other.journal_)),
      previous_(std::move(other.previous_)),
      expected_(std::move(other.expected_)) {}

ResultsLog::~ResultsLog() = default;

ResultsLog ResultsLog::create(const std::filesystem::path& file, const Json& header,
                              RunHashes expected) {
  return {JournalWriter::create(file, header, header.at("run_hash").get<std::string>()),
          {},
          std::move(expected)};
}

ResultsLog ResultsLog::resume(const std::filesystem::path& file, const Json& header,
                              RunHashes expected) {
  ResultsFile previous = read_results_file(file);
  require_same_run(header, previous.header, file, true);
  require_expected_runs(previous, expected, file);
  JournalWriter journal =
      JournalWriter::reopen(file, previous, header.at("run_hash").get<std::string>());
  return {std::move(journal), std::move(previous.records), std::move(expected)};
}

void ResultsLog::append(std::size_t index, const Json& entry) {
  journal_.append({{"index", index}, {"run", entry}, {"run_hash", expected_.at(index)}});
}

}  // namespace ctrlbench
