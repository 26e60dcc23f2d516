#include "core/batch/batch_journal.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <sys/stat.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/file_digest.hpp"
#include "core/files/text_file.hpp"
#include "core/json/json_reader.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;

int line_number_of(std::size_t line) {
  return static_cast<int>(std::min<std::size_t>(line, INT_MAX));
}
}  // namespace

std::string journal_record_checksum(const std::string& key, const Json& record) {
  Json content = record;
  content.erase("sha256");
  return sha256_hex(key + "\n" + content.dump());
}

JournalText parse_journal(const std::string& text, const std::string& file,
                          const JournalFormat& format) {
  JournalText out;
  std::string key;
  std::size_t line_start = 0;
  std::size_t line = 0;
  while (line_start < text.size()) {
    const std::size_t end = text.find('\n', line_start);
    if (end == std::string::npos) {
      out.torn_tail = true;  // the process died while writing this line
      break;
    }
    ++line;
    const std::string line_text(text.data() + line_start, end - line_start);
    if (line == 1) {
      // A header that is not JSON is handed on as null: the format says what it expected.
      Json header;
      try {
        header = parse_json_text(line_text, file);
      } catch (const InputError&) {
        header = Json();
      }
      format.check_header(header, file);
      key = format.record_key(header);
      out.header = std::move(header);
    } else {
      Json record;
      try {
        record = parse_json_text(line_text, file);
      } catch (const InputError& error) {
        throw InputError(file, "",
                         fmt::format("not JSON ({}): the file was changed after ctrlbench wrote it",
                                     error.detail()),
                         line_number_of(line));
      }
      if (const auto problem = format.check_record(record)) {
        throw InputError(file, problem->path, problem->detail, line_number_of(line));
      }
      const auto checksum = record.find("sha256");
      if (checksum == record.end() || !checksum->is_string() ||
          *checksum != journal_record_checksum(key, record)) {
        throw InputError(file, "sha256",
                         fmt::format("the record does not match its checksum: it was changed "
                                     "after ctrlbench wrote it, or comes from {}; {}",
                                     format.foreign, format.advice),
                         line_number_of(line));
      }
      out.records.push_back(std::move(record));
      out.record_lines.push_back(line);
    }
    line_start = end + 1;
    out.complete_bytes = line_start;
  }
  if (line == 0) {
    // Nothing or a torn first line: the header itself never reached the disk.
    throw InputError(file, "",
                     fmt::format("empty {}: it has no complete header line", format.name));
  }
  return out;
}

JournalText read_journal(const std::filesystem::path& file, const JournalFormat& format) {
  return parse_journal(read_text_file(file, FileKind::kResults), file.string(), format);
}

std::vector<std::string> merged_shard_journals(const ShardJournals& shards, const Json& header,
                                               const std::string& key) {
  std::map<std::string, std::vector<std::string>> by_group;
  for (std::size_t f = 0; f < shards.files.size(); ++f) {
    const std::filesystem::path& file = shards.files[f];
    JournalText shard = read_journal(file, shards.formats[f]);
    if (shard.torn_tail) {
      throw InputError(file.string(), "",
                       fmt::format("its last line is cut short: the shard did not finish; "
                                   "allowed: the {} of a finished shard (run the shard again "
                                   "with --resume)",
                                   shards.formats[f].name));
    }
    for (Json& record : shard.records) {
      // Signed again for the merged journal, as the unsharded batch signs it.
      record["sha256"] = journal_record_checksum(key, record);
      by_group[shards.group(record)].push_back(record.dump());
    }
  }
  std::vector<std::string> out = {header.dump()};
  for (const std::string& group : shards.order) {
    const auto it = by_group.find(group);
    if (it == by_group.end()) throw InputError("", "", shards.missing(group));
    out.insert(out.end(), it->second.begin(), it->second.end());
  }
  return out;
}

JournalWriter::JournalWriter(DurableAppendFile out, std::string key)
    : out_(std::move(out)), key_(std::move(key)) {}

JournalWriter JournalWriter::create(const std::filesystem::path& file, const Json& header,
                                    std::string key) {
  write_file_atomically(file, [&](std::ostream& stream) { stream << header.dump() << '\n'; });
  return {DurableAppendFile(file), std::move(key)};
}

JournalWriter JournalWriter::reopen(const std::filesystem::path& file, const JournalText& previous,
                                    std::string key) {
  if (previous.torn_tail) {
    // Cut the partial line a killed process left, so the next record starts a line.
    std::filesystem::resize_file(file, previous.complete_bytes);
  }
  return {DurableAppendFile(file), std::move(key)};
}

void JournalWriter::append(Json record) {
  record["sha256"] = journal_record_checksum(key_, record);
  // On disk before the item counts as done: a power cut or SIGKILL keeps every finished item.
  out_.append_line(record.dump());
}

void JournalWriter::append_signed(const Json& record) { out_.append_line(record.dump()); }

void JournalWriter::require_still_in_place() const {
  struct stat held {};
  struct stat named {};
  const std::filesystem::path& file = out_.file();
  if (::fstat(out_.descriptor(), &held) != 0) {
    throw std::runtime_error(
        fmt::format("{}: cannot stat: {}", file.string(), std::strerror(errno)));
  }
  if (held.st_nlink == 0) {
    throw std::runtime_error(fmt::format(
        "{}: the journal was removed while the batch ran: its records are lost", file.string()));
  }
  if (::stat(file.c_str(), &named) != 0 || named.st_dev != held.st_dev ||
      named.st_ino != held.st_ino) {
    throw std::runtime_error(
        fmt::format("{}: the journal was replaced or moved while the batch ran: the records "
                    "written are not under this name",
                    file.string()));
  }
}

}  // namespace ctrlbench
