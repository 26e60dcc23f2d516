#include "core/report/results_log.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/durable_append.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"
#include "core/report/report_shape.hpp"
#include "core/sweep/parameter_path.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

std::runtime_error system_failure(const std::string& what, const std::filesystem::path& file) {
  return std::runtime_error(fmt::format("{}: {}: {}", file.string(), what, std::strerror(errno)));
}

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
  Json content = record;
  content.erase("sha256");
  return sha256_hex(suite_run_hash + "\n" + content.dump());
}

ResultsFile read_results_file(const std::filesystem::path& file) {
  return parse_results_text(read_text_file(file, FileKind::kResults), file.string());
}

ResultsFile parse_results_text(const std::string& text, const std::string& file) {
  ResultsFile out;
  std::size_t line_start = 0;
  std::size_t line_number = 0;
  while (line_start < text.size()) {
    const std::size_t end = text.find('\n', line_start);
    if (end == std::string::npos) {
      out.torn_tail = true;  // the process died while writing this line
      break;
    }
    ++line_number;
    const int line = static_cast<int>(std::min<std::size_t>(line_number, INT_MAX));
    const std::string_view line_text(text.data() + line_start, end - line_start);
    Json value;
    try {
      value = parse_json_text(std::string(line_text), file);
    } catch (const InputError& error) {
      if (line_number == 1) {
        throw InputError(file, "",
                         "not a ctrlbench results file: its first line is not a JSON header", 1);
      }
      throw InputError(file, "",
                       fmt::format("not JSON ({}): the file was changed after ctrlbench wrote it",
                                   error.detail()),
                       line);
    }
    if (line_number == 1) {
      // Json defaults only: value(key, "") would throw type_error on a header whose member
      // has another type, and this line is the first thing read of an untrusted file.
      if (!value.is_object() || value.value("schema", Json()) != kResultsSchema) {
        throw InputError(file, "",
                         "not a ctrlbench results file (its first line has no \"schema\": \"" +
                             std::string(kResultsSchema) + "\")",
                         1);
      }
      if (value.value("schema_version", Json()) != kResultsSchemaVersion) {
        throw InputError(
            file, "schema_version",
            fmt::format("results file version {} is not supported; this ctrlbench "
                        "reads version {}",
                        value.value("schema_version", Json()).dump(), kResultsSchemaVersion),
            1);
      }
      if (const auto problem = results_header_shape().check(value, "")) {
        throw InputError(file, problem->path, problem->detail, 1);
      }
      require_parameter_paths(value, file);
      out.header = std::move(value);
    } else {
      if (const auto problem = record_shape().check(value, "")) {
        throw InputError(file, problem->path,
                         problem->detail +
                             "; a record is {\"index\", \"run\", \"run_hash\", "
                             "\"sha256\"}",
                         line);
      }
      const std::string suite_run_hash = out.header.at("run_hash").get<std::string>();
      if (value.at("sha256") != results_record_checksum(suite_run_hash, value)) {
        throw InputError(file, "sha256",
                         "the record does not match its checksum: it was changed after ctrlbench "
                         "wrote it, or comes from the results of another suite; remove the line "
                         "to run that run again",
                         line);
      }
      out.records.push_back(std::move(value));
      out.record_lines.push_back(line_number);
    }
    line_start = end + 1;
    out.complete_bytes = line_start;
  }
  if (out.header.is_null()) {
    throw InputError(file, "", "empty results file: it has no complete header line");
  }
  return out;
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

ResultsLog::ResultsLog(DurableAppendFile out, std::vector<Json> previous,
                       std::string suite_run_hash, RunHashes expected)
    : file_(out.file()),
      out_(std::move(out)),
      previous_(std::move(previous)),
      suite_run_hash_(std::move(suite_run_hash)),
      expected_(std::move(expected)) {}

ResultsLog::ResultsLog(ResultsLog&& other) noexcept
    : file_(std::move(other.file_)),
      out_(std::move(other.out_)),
      previous_(std::move(other.previous_)),
      suite_run_hash_(std::move(other.suite_run_hash_)),
      expected_(std::move(other.expected_)) {}

ResultsLog::~ResultsLog() = default;

ResultsLog ResultsLog::create(const std::filesystem::path& file, const Json& header,
                              RunHashes expected) {
  write_file_atomically(file, [&](std::ostream& out) { out << header.dump() << '\n'; });
  return {
      DurableAppendFile(file), {}, header.at("run_hash").get<std::string>(), std::move(expected)};
}

ResultsLog ResultsLog::resume(const std::filesystem::path& file, const Json& header,
                              RunHashes expected) {
  ResultsFile previous = read_results_file(file);
  require_same_run(header, previous.header, file, true);
  require_expected_runs(previous, expected, file);
  if (previous.torn_tail) {
    // Cut the partial line a killed process left, so the next record starts a line.
    std::filesystem::resize_file(file, previous.complete_bytes);
  }
  return {DurableAppendFile(file), std::move(previous.records),
          header.at("run_hash").get<std::string>(), std::move(expected)};
}

void ResultsLog::append(std::size_t index, const Json& entry) {
  Json record = {{"index", index}, {"run", entry}, {"run_hash", expected_.at(index)}};
  record["sha256"] = results_record_checksum(suite_run_hash_, record);
  // On disk before the run counts as done: a power cut or SIGKILL keeps every finished run.
  out_.append_line(record.dump());
}

void ResultsLog::require_still_in_place() const {
  struct stat held {};
  struct stat named {};
  if (::fstat(out_.descriptor(), &held) != 0) throw system_failure("cannot stat", file_);
  if (held.st_nlink == 0) {
    throw std::runtime_error(
        fmt::format("{}: the results file was removed while the suite ran: its records are lost",
                    file_.string()));
  }
  if (::stat(file_.c_str(), &named) != 0 || named.st_dev != held.st_dev ||
      named.st_ino != held.st_ino) {
    throw std::runtime_error(fmt::format(
        "{}: the results file was replaced or moved while the suite ran: the records written "
        "are not under this name",
        file_.string()));
  }
}

}  // namespace ctrlbench
