#include "core/sweep/results_log.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/text_file.hpp"

namespace ctrlbench {

using Json = nlohmann::json;

namespace {

std::runtime_error system_failure(const std::string& what, const std::filesystem::path& file) {
  return std::runtime_error(fmt::format("{}: {}: {}", file.string(), what, std::strerror(errno)));
}

void write_all(int descriptor, const std::string& bytes, const std::filesystem::path& file) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(descriptor, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw system_failure("cannot append", file);
    }
    written += static_cast<std::size_t>(n);
  }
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

}  // namespace

ResultsFile read_results_file(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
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
    Json value;
    try {
      value = Json::parse(text.begin() + static_cast<std::ptrdiff_t>(line_start),
                          text.begin() + static_cast<std::ptrdiff_t>(end));
    } catch (const Json::parse_error& error) {
      if (line_number == 1) {
        throw InputError(file.string(), "",
                         "not a ctrlbench results file: its first line is not a JSON header");
      }
      throw InputError(file.string(), "",
                       fmt::format("line {} is not JSON ({}): the file was changed after "
                                   "ctrlbench wrote it",
                                   line_number, error.what()));
    }
    if (line_number == 1) {
      if (!value.is_object() || value.value("schema", "") != kResultsSchema) {
        throw InputError(file.string(), "",
                         "not a ctrlbench results file (its first line has no \"schema\": \"" +
                             std::string(kResultsSchema) + "\")");
      }
      if (value.value("schema_version", -1) != kResultsSchemaVersion) {
        throw InputError(
            file.string(), "schema_version",
            fmt::format("results file version {} is not supported; this ctrlbench "
                        "reads version {}",
                        value.value("schema_version", Json()).dump(), kResultsSchemaVersion));
      }
      out.header = std::move(value);
    } else {
      if (!value.is_object() || !value.contains("index") ||
          !value.at("index").is_number_unsigned() || !value.contains("run") ||
          !value.at("run").is_object()) {
        throw InputError(
            file.string(), "",
            fmt::format("line {} is not a run record {{\"index\", \"run\"}}", line_number));
      }
      out.records.push_back(std::move(value));
    }
    line_start = end + 1;
    out.complete_bytes = line_start;
  }
  if (out.header.is_null()) {
    throw InputError(file.string(), "", "empty results file: it has no complete header line");
  }
  return out;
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

ResultsLog::ResultsLog(std::filesystem::path file, int descriptor, std::vector<Json> previous)
    : file_(std::move(file)), descriptor_(descriptor), previous_(std::move(previous)) {}

ResultsLog::ResultsLog(ResultsLog&& other) noexcept
    : file_(std::move(other.file_)),
      descriptor_(std::exchange(other.descriptor_, -1)),
      previous_(std::move(other.previous_)) {}

ResultsLog::~ResultsLog() {
  if (descriptor_ >= 0) ::close(descriptor_);
}

ResultsLog ResultsLog::create(const std::filesystem::path& file, const Json& header) {
  write_file_atomically(file, [&](std::ostream& out) { out << header.dump() << '\n'; });
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (descriptor < 0) throw system_failure("cannot open for appending", file);
  return {file, descriptor, {}};
}

ResultsLog ResultsLog::resume(const std::filesystem::path& file, const Json& header) {
  ResultsFile previous = read_results_file(file);
  require_same_run(header, previous.header, file, true);
  if (previous.torn_tail) {
    // Cut the partial line a killed process left, so the next record starts a line.
    std::filesystem::resize_file(file, previous.complete_bytes);
  }
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (descriptor < 0) throw system_failure("cannot open for appending", file);
  return {file, descriptor, std::move(previous.records)};
}

void ResultsLog::append(const Json& record) {
  write_all(descriptor_, record.dump() + '\n', file_);
  // On disk before the run counts as done: a power cut or SIGKILL keeps every finished run.
  if (::fsync(descriptor_) != 0) throw system_failure("cannot fsync", file_);
}

}  // namespace ctrlbench
