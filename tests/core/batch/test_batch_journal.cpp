// The batch journal (core/batch/batch_journal.hpp), on a journal kind made for the test: each
// record's checksum is the SHA-256 of the key, a newline and the record without "sha256", as
// coreutils' sha256sum computes it; a torn last line is dropped by the reader and cut off by the
// writer; an edited record, one moved from another journal, a header of another kind and a
// record of the wrong shape are refused with the file and line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/batch/batch_journal.hpp"
#include "core/error.hpp"
#include "support/coreutils_sha256.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// A journal whose header is {"kind": "count"} and whose records are {"n": integer}, signed
/// with the header's "key".
JournalFormat count_format() {
  JournalFormat format;
  format.name = "count journal";
  format.check_header = [](const Json& header, const std::string& file) {
    if (!header.is_object() || header.value("kind", Json()) != "count") {
      throw InputError(file, "kind", "not a count journal; allowed: {\"kind\": \"count\"}", 1);
    }
  };
  format.record_key = [](const Json& header) { return header.at("key").get<std::string>(); };
  format.check_record = [](const Json& record) -> std::optional<ShapeProblem> {
    if (record.is_object() && record.contains("n") && record.at("n").is_number_integer()) {
      return std::nullopt;
    }
    return ShapeProblem{"n", "missing or not an integer"};
  };
  format.foreign = "another count";
  format.advice = "remove the line";
  return format;
}

void write_journal_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

std::string journal_refusal(const std::filesystem::path& file) {
  try {
    read_journal(file, count_format());
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("journal records are signed as sha256sum computes the key and the record") {
  const auto dir = test::scratch_directory("journal-checksum");
  const Json header = {{"kind", "count"}, {"key", "K"}};
  {
    JournalWriter journal = JournalWriter::create(dir / "j.jsonl", header, "K");
    journal.append({{"n", 1}});
    journal.append({{"n", 2}});
  }
  write_journal_text(dir / "signed-text", "K\n{\"n\":1}");
  const std::string expected = test::coreutils_sha256(dir / "signed-text");
  REQUIRE(expected.size() == 64);
  CHECK(journal_record_checksum("K", Json{{"n", 1}}) == expected);
  // A "sha256" member already there is not part of what is signed.
  CHECK(journal_record_checksum("K", Json{{"n", 1}, {"sha256", "x"}}) == expected);

  const JournalText read = read_journal(dir / "j.jsonl", count_format());
  CHECK(read.header == header);
  REQUIRE(read.records.size() == 2);
  CHECK(read.records[0].at("sha256") == expected);
  CHECK(read.records[1].at("n") == 2);
  CHECK(read.record_lines == std::vector<std::size_t>{2, 3});
  CHECK_FALSE(read.torn_tail);
  CHECK(read.complete_bytes == test::file_text(dir / "j.jsonl").size());
}

TEST_CASE("a torn last line is dropped by the reader and cut off by the writer") {
  const auto dir = test::scratch_directory("journal-torn");
  const auto file = dir / "j.jsonl";
  {
    JournalWriter journal = JournalWriter::create(file, {{"kind", "count"}, {"key", "K"}}, "K");
    journal.append({{"n", 1}});
  }
  const std::string whole = test::file_text(file);
  write_journal_text(file, whole + "{\"n\":2,\"sha");  // a write killed halfway
  const JournalText torn = read_journal(file, count_format());
  CHECK(torn.torn_tail);
  CHECK(torn.records.size() == 1);
  CHECK(torn.complete_bytes == whole.size());
  {
    JournalWriter journal = JournalWriter::reopen(file, torn, "K");
    journal.append({{"n", 3}});
  }
  const JournalText again = read_journal(file, count_format());
  CHECK_FALSE(again.torn_tail);
  REQUIRE(again.records.size() == 2);
  CHECK(again.records[1].at("n") == 3);
  CHECK(test::file_text(file).rfind(whole, 0) == 0);  // the complete lines are kept as they were
}

TEST_CASE("an edited, moved or malformed record and a foreign header are refused with the line") {
  const auto dir = test::scratch_directory("journal-refusals");
  const auto file = dir / "j.jsonl";
  const Json header = {{"kind", "count"}, {"key", "K"}};
  const std::string header_line = header.dump() + "\n";
  const auto line_of = [](const std::string& key, Json record) {
    record["sha256"] = journal_record_checksum(key, record);
    return record.dump() + "\n";
  };

  SECTION("an edited record") {
    std::string edited = line_of("K", {{"n", 1}});
    edited.replace(edited.find("1"), 1, "7");
    write_journal_text(file, header_line + line_of("K", {{"n", 0}}) + edited);
    CHECK(journal_refusal(file) ==
          file.string() +
              ":3: sha256: the record does not match its checksum: it was changed "
              "after ctrlbench wrote it, or comes from another count; remove the "
              "line");
  }
  SECTION("a record signed for another journal's key") {
    write_journal_text(file, header_line + line_of("other", {{"n", 1}}));
    CHECK_THAT(journal_refusal(file),
               Catch::StartsWith(file.string() + ":2: sha256: the record does not"));
  }
  SECTION("a record without its checksum") {
    write_journal_text(file, header_line + Json{{"n", 1}}.dump() + "\n");
    CHECK_THAT(journal_refusal(file), Catch::StartsWith(file.string() + ":2: sha256:"));
  }
  SECTION("a record of the wrong shape, before its checksum") {
    write_journal_text(file, header_line + line_of("K", {{"n", "one"}}));
    CHECK(journal_refusal(file) == file.string() + ":2: n: missing or not an integer");
  }
  SECTION("a line that is not JSON") {
    write_journal_text(file, header_line + "{\"n\": 1,,}\n");
    CHECK_THAT(journal_refusal(file),
               Catch::StartsWith(file.string() + ":2: not JSON (") &&
                   Catch::EndsWith("the file was changed after ctrlbench wrote it"));
  }
  SECTION("a header of another kind, or not JSON, is the format's to refuse") {
    write_journal_text(file, Json{{"kind", "other"}}.dump() + "\n");
    CHECK_THAT(journal_refusal(file),
               Catch::StartsWith(file.string() + ":1: kind: not a count journal"));
    write_journal_text(file, "not json\n");
    CHECK_THAT(journal_refusal(file),
               Catch::StartsWith(file.string() + ":1: kind: not a count journal"));
  }
  SECTION("an empty file, or a header that never got its newline") {
    write_journal_text(file, "");
    CHECK(journal_refusal(file) ==
          file.string() + ": empty count journal: it has no complete header line");
    write_journal_text(file, header.dump());
    CHECK(journal_refusal(file) ==
          file.string() + ": empty count journal: it has no complete header line");
  }
}

TEST_CASE("a journal moved away while written to is reported") {
  const auto dir = test::scratch_directory("journal-moved");
  const auto file = dir / "j.jsonl";
  JournalWriter journal = JournalWriter::create(file, {{"kind", "count"}, {"key", "K"}}, "K");
  CHECK_NOTHROW(journal.require_still_in_place());
  std::filesystem::rename(file, dir / "elsewhere.jsonl");
  CHECK_THROWS_WITH(journal.require_still_in_place(),
                    Catch::Contains("replaced or moved while the batch ran"));
  std::filesystem::remove(dir / "elsewhere.jsonl");
  CHECK_THROWS_WITH(journal.require_still_in_place(),
                    Catch::Contains("removed while the batch ran"));
}
