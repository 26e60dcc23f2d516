// SIGINT and SIGTERM during a suite run: the first asks the run to stop taking new runs (those in
// flight finish and are recorded, so --resume continues from there); a second one ends the
// process at once. The previous handlers come back when the guard goes out of scope.
#pragma once

#include <atomic>
#include <csignal>

namespace ctrlbench::cli {

class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  /// Set by the first SIGINT or SIGTERM.
  static const std::atomic<bool>& requested();

 private:
  struct sigaction previous_interrupt_ {};
  struct sigaction previous_terminate_ {};
};

}  // namespace ctrlbench::cli
