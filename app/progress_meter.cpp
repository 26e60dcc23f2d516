#include "app/progress_meter.hpp"

#include <cmath>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/run/run_api.hpp"

namespace ctrlbench::cli {

namespace {

// Redraws of the bar: often enough to look alive, rarely enough to cost nothing.
constexpr double kTerminalPeriod = 0.1;
// Plain lines in a log: one every few seconds keeps a long sweep's log short.
constexpr double kLogPeriod = 5.0;

}  // namespace

std::string format_duration(double seconds) {
  const auto total = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  return h > 0 ? fmt::format("{}:{:02}:{:02}", h, m, s) : fmt::format("{}:{:02}", m, s);
}

std::string progress_line(const ProgressCounts& c, int bar_width) {
  std::string line;
  const double fraction =
      c.total == 0 ? 1.0 : static_cast<double>(c.done) / static_cast<double>(c.total);
  if (bar_width > 0) {
    const auto filled = static_cast<int>(std::floor(fraction * bar_width));
    line = fmt::format("[{}{}] ", std::string(static_cast<std::size_t>(filled), '#'),
                       std::string(static_cast<std::size_t>(bar_width - filled), '-'));
  }
  line += fmt::format("{}/{} runs {:5.1f} %", c.done, c.total, 100.0 * fraction);
  // The rate counts only this process's runs: resumed ones took no time here.
  const std::size_t computed = c.done - c.resumed;
  if (computed > 0 && c.elapsed_seconds > 0.0) {
    const double rate = static_cast<double>(computed) / c.elapsed_seconds;
    line += fmt::format("  {:.3g} runs/s", rate);
    if (c.done < c.total) {
      line += "  ETA " + format_duration(static_cast<double>(c.total - c.done) / rate);
    }
  }
  line += fmt::format("  diverged {}", c.diverged);
  if (c.timeouts > 0) line += fmt::format("  timeouts {}", c.timeouts);
  if (c.errors > 0) line += fmt::format("  errors {}", c.errors);
  return line;
}

ProgressMeter::ProgressMeter(std::ostream& err, std::size_t total, std::size_t resumed,
                             bool terminal, bool quiet)
    : err_(err),
      terminal_(terminal),
      quiet_(quiet),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  counts_.total = total;
  counts_.done = resumed;
  counts_.resumed = resumed;
  if (!quiet_ && resumed > 0) {
    fmt::print(err_, "resuming: {} of {} runs are in the results file\n", resumed, total);
  }
}

void ProgressMeter::finished(const nlohmann::json& entry) {
  ++counts_.done;
  const std::string status = entry.at("status").get<std::string>();
  const bool error = status == status_name(RunStatus::kError);
  if (status == status_name(RunStatus::kDiverged)) ++counts_.diverged;
  // Apart: an error makes the exit code 1, a timeout is a recorded outcome like a divergence.
  if (status == status_name(RunStatus::kTimeout)) ++counts_.timeouts;
  if (error) ++counts_.errors;
  // Shown even with --quiet: an allocation in compute() breaks the real-time contract that the
  // timings and the comparison assume.
  const auto allocations = entry.at("statistics").value("controller_allocations", 0LL);
  if (allocations > 0) {
    if (terminal_ && bar_shown_) fmt::print(err_, "\r\033[K");
    fmt::print(err_,
               "warning: {}: controller '{}' allocated heap memory {} times in compute(); an "
               "update must not allocate (docs/plugins.md, What compute() may do)\n",
               entry.at("id").get<std::string>(),
               entry.at("controller").at("type").get<std::string>(), allocations);
    bar_shown_ = false;
  }
  if (quiet_) return;
  if (status != status_name(RunStatus::kOk)) {
    if (terminal_ && bar_shown_) fmt::print(err_, "\r\033[K");
    const std::string detail = error
                                   ? "error: " + entry.at("error").get<std::string>()
                                   : fmt::format("{} at t = {:.4g} s: {}", status,
                                                 entry.at(status).at("time").get<double>(),
                                                 entry.at(status).at("reason").get<std::string>());
    fmt::print(err_, "{} {}\n", entry.at("id").get<std::string>(), detail);
    bar_shown_ = false;
  }
  draw();
}

void ProgressMeter::draw() {
  const auto now = std::chrono::steady_clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  // On a terminal the bar comes back at once after a run's own line; a log gets a line per period.
  const double period = terminal_ ? kTerminalPeriod : kLogPeriod;
  if (since_draw < period && (bar_shown_ || !terminal_)) return;
  last_draw_ = now;
  counts_.elapsed_seconds = std::chrono::duration<double>(now - start_).count();
  if (terminal_) {
    fmt::print(err_, "\r\033[K{}", progress_line(counts_, 30));
    err_.flush();
    bar_shown_ = true;
  } else {
    fmt::print(err_, "{}\n", progress_line(counts_, 0));
  }
}

void ProgressMeter::close() {
  if (quiet_) return;
  counts_.elapsed_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) {
    fmt::print(err_, "\r\033[K{}\n", progress_line(counts_, 30));
  } else {
    fmt::print(err_, "{} in {}\n", progress_line(counts_, 0),
               format_duration(counts_.elapsed_seconds));
  }
}

}  // namespace ctrlbench::cli
