// libFuzzer target: tuned.json text (a whole tuning's, or a shard's tuned-K-of-N.json) through
// everything that reads one: the reader and its shape check (tuned_document_from_text), the
// shard's checksum (`tune --merge`), the gains `run --params` applies (read_tuned_parameters),
// the held-out tables in every format, the fronts' tables and figures, the convergence figures
// and the tuning's page. Any input must end in output or an InputError whose line lies in the
// text; anything else (an exception from inside a table, a crash) is a finding.
//   ./build-fuzz/tests/ctrlbench_tuned_fuzzer -max_total_time=60 CORPUS SEEDS
// with SEEDS a folder holding tests/bad_inputs/tuned_*.json and tests/fuzz/seeds/tuned/*
// (docs/hardening.md, Fuzzing).
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/batch/shard_files.hpp"
#include "core/error.hpp"
#include "reports/budget_front.hpp"
#include "reports/convergence_figure.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"
#include "reports/web/tuning_page.hpp"
#include "tuning/tuned_document.hpp"
#include "tuning/tuned_file.hpp"
#include "tuning/tuned_parameters.hpp"

namespace {

using namespace ctrlbench;

/// The file read_tuned_parameters reads: the input, written once per input.
const std::filesystem::path& scratch_file() {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("ctrlbench-tuned-fuzz-" + std::to_string(::getpid()) + ".json");
  return file;
}

void read_like_every_command(const std::string& text) {
  const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
  const auto line_in_text = [&](const InputError& error) {
    if (error.line() < 0 || error.line() > lines) __builtin_trap();
  };
  nlohmann::json tuned;
  try {
    tuned = tuned_document_from_text(text, "fuzz.json");
  } catch (const InputError& error) {
    line_in_text(error);
    return;
  }
  // A shard: its checksum (what --merge checks before it reads the entries).
  if (tuned.contains("shard")) {
    try {
      require_shard_document_checksum(tuned, "fuzz.json", "ctrlbench tune SUITE --shard K/N");
    } catch (const InputError& error) {
      line_in_text(error);
    }
  }
  // The typed reader, then what the tables, figures and page read, past the shape check, must
  // not throw.
  const TunedFile typed = tuned_file_of(tuned);
  for (const TableFormat format : {TableFormat::kMarkdown, TableFormat::kHtml, TableFormat::kLatex,
                                   TableFormat::kCsv, TableFormat::kJson}) {
    try {
      render_tuning_tables(typed, format);
    } catch (const InputError&) {
      // Several sections in a format of one table: refused by design, whatever the file.
    }
    for (const auto& section : typed.sections) render_tuning_tables(typed, format, section.id);
  }
  for (const auto& front : budget_front_ids(typed)) {
    budget_front_svg(typed, front);
    render_table(budget_front_table(typed, front), TableFormat::kCsv);
  }
  tuning_convergence_figures(typed);
  render_tuning_page(typed);
  // `run --params`: the typed reader of the gains.
  {
    std::ofstream file(scratch_file(), std::ios::binary | std::ios::trunc);
    file << text;
  }
  try {
    read_tuned_parameters(scratch_file());
  } catch (const InputError& error) {
    line_in_text(error);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  read_like_every_command(text);
  return 0;
}
