// libFuzzer target: suite text through the JSON reader and the whole suite validation layer
// (parse_suite: keys, types, ranges, names, sweeps, the configuration of every component; then
// the "tuning" and "falsify" sections against the suite), and the line an error names
// (JsonLineMap). Any input must end in a suite or an InputError; anything
// else (another exception, a crash, a sanitizer report, a hang) is a finding. Plugins are not
// loaded: a fuzzed path could name any library on the machine.
//   ./build-fuzz/tests/ctrlbench_suite_fuzzer -max_total_time=60 CORPUS benchmarks/suites
//   tests/bad_inputs
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "core/json/json_line_map.hpp"
#include "core/json/json_reader.hpp"
#include "core/suite/suite.hpp"
#include "falsification/falsify_definition.hpp"
#include "tuning/tuning_definition.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    nlohmann::json document = ctrlbench::parse_json_text(text, "fuzz.json");
    if (document.is_object()) document.erase("plugins");
    // Few runs: the validation of each is what is fuzzed, not the patience of the machine.
    ctrlbench::SuiteOptions options;
    options.max_runs = 64;
    const ctrlbench::Suite suite = ctrlbench::parse_suite(document, "fuzz.json", options);
    if (!suite.tuning.is_null()) ctrlbench::read_tuning_sections(suite.tuning, suite);
    if (!suite.falsify.is_null()) ctrlbench::read_falsify_sections(suite.falsify, suite);
  } catch (const ctrlbench::InputError& error) {
    // The expected answer to a bad suite. Its line, as load_suite finds it, must be a line of
    // the text.
    const int line = ctrlbench::JsonLineMap(text).line_of(error.json_path());
    const auto lines = 1 + std::count(text.begin(), text.end(), '\n');
    if (line < 0 || line > lines) __builtin_trap();
  }
  return 0;
}
