// The time series' CSV text (TrajectoryLog::append_csv) against its floor: the same values of the
// paper run ic-1.0 (10,001 rows) as shortest round-trip text with nothing else, by
// std::to_chars into a buffer sized once. The CSV is the largest output of `ctrlbench run`
// (4.2 MB for this run), so this says how much of the process's output could still go.
#include <benchmark/benchmark.h>

#include <charconv>
#include <string>
#include <vector>

#include "paper_fixture.hpp"

namespace {

using namespace ctrlbench;

const bench::PaperFixture& paper() {
  static const bench::PaperFixture fixture;
  return fixture;
}

/// The CSV's fields in its order, row by row, formed once from the run's text.
const std::vector<double>& csv_values() {
  static const std::vector<double> values = [] {
    std::string text;
    paper().recorded.log->append_csv(text);
    std::vector<double> parsed;
    const char* p = text.data() + text.find('\n') + 1;  // past the header
    const char* end = text.data() + text.size();
    while (p < end) {
      double v = 0.0;
      const auto [next, error] = std::from_chars(p, end, v);
      if (error != std::errc()) break;
      parsed.push_back(v);
      p = next + 1;  // the separator
    }
    return parsed;
  }();
  return values;
}

void set_counters(benchmark::State& state, std::size_t bytes) {
  state.counters["values_per_s"] = benchmark::Counter(
      static_cast<double>(csv_values().size()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_CsvText_PaperRun(benchmark::State& state) {
  const TrajectoryLog& log = *paper().recorded.log;
  std::string text;
  for (auto _ : state) {
    text.clear();  // keeps its capacity: the reserve inside is then free, as for a new string
    log.append_csv(text);
    benchmark::DoNotOptimize(text.data());
  }
  set_counters(state, text.size());
}
BENCHMARK(BM_CsvText_PaperRun)->Unit(benchmark::kMillisecond);

void BM_CsvFloor_ToChars(benchmark::State& state) {
  const std::vector<double>& values = csv_values();
  const auto columns = static_cast<std::size_t>(paper().recorded.log->csv_columns().size());
  std::vector<char> buffer(values.size() * 25);
  std::size_t used = 0;
  for (auto _ : state) {
    char* p = buffer.data();
    char* const end = buffer.data() + buffer.size();
    for (std::size_t i = 0; i < values.size(); ++i) {
      p = std::to_chars(p, end, values[i]).ptr;
      *p++ = (i + 1) % columns == 0 ? '\n' : ',';
    }
    used = static_cast<std::size_t>(p - buffer.data());
    benchmark::DoNotOptimize(buffer.data());
  }
  set_counters(state, used);
}
BENCHMARK(BM_CsvFloor_ToChars)->Unit(benchmark::kMillisecond);

}  // namespace
