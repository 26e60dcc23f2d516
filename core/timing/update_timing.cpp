#include "core/timing/update_timing.hpp"

#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/control/controller.hpp"
#include "core/diagnostics/allocation_counter.hpp"
#include "core/error.hpp"
#include "core/model/plant_builder.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/support/available_memory.hpp"
#include "core/support/printable_text.hpp"
#include "core/timing/recorded_replay.hpp"

namespace ctrlbench {
namespace {

using Clock = std::chrono::steady_clock;

double nanoseconds(Clock::duration d) {
  return std::chrono::duration<double, std::nano>(d).count();
}

/// The q-quantile of sorted values, by linear interpolation between order statistics (R's
/// default, type 7).
double quantile(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

/// The median cost of reading the clock twice around nothing.
double clock_overhead() {
  constexpr int kReads = 2001;
  std::vector<double> empty(kReads);
  for (auto& value : empty) {
    const auto start = Clock::now();
    const auto stop = Clock::now();
    value = nanoseconds(stop - start);
  }
  std::nth_element(empty.begin(), empty.begin() + kReads / 2, empty.end());
  return empty[kReads / 2];
}

/// A user-space instruction counter of the calling thread, or why there is none.
class InstructionCounter {
 public:
  InstructionCounter() {
    perf_event_attr attr{};
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof attr;
    attr.config = PERF_COUNT_HW_INSTRUCTIONS;
    attr.disabled = 1;
    attr.exclude_kernel = 1;
    attr.exclude_hv = 1;
    fd_ = static_cast<int>(::syscall(SYS_perf_event_open, &attr, 0, -1, -1, 0));
    if (fd_ < 0) {
      const int error = errno;
      if (error == EACCES || error == EPERM) {
        reason_ = fmt::format(
            "perf_event_open refused the instruction counter ({}); allow it with `sysctl "
            "kernel.perf_event_paranoid=2` (or lower; see /proc/sys/kernel/perf_event_paranoid). "
            "The timings do not need it",
            std::strerror(error));
      } else if (error == ENOSYS) {
        reason_ =
            "perf_event_open is not available to this process (a container that filters the "
            "system call); allow it there, or count with `valgrind --tool=callgrind`. The "
            "timings do not need it";
      } else {
        reason_ = fmt::format(
            "this machine exposes no instruction counter (perf_event_open: {}; a virtual "
            "machine without PMU passthrough); count on a physical machine, or with `valgrind "
            "--tool=callgrind`. The timings do not need it",
            std::strerror(error));
      }
    }
  }
  ~InstructionCounter() {
    if (fd_ >= 0) ::close(fd_);
  }
  InstructionCounter(const InstructionCounter&) = delete;
  InstructionCounter& operator=(const InstructionCounter&) = delete;

  bool available() const { return fd_ >= 0; }
  const std::string& reason() const { return reason_; }
  void start() const {
    ::ioctl(fd_, PERF_EVENT_IOC_RESET, 0);
    ::ioctl(fd_, PERF_EVENT_IOC_ENABLE, 0);
  }
  /// The count since start(), or nothing when the counter could not be read (or never ran, as
  /// in a virtual machine that exposes no counters: a count of 0).
  std::optional<long long> stop() {
    ::ioctl(fd_, PERF_EVENT_IOC_DISABLE, 0);
    long long count = 0;
    if (::read(fd_, &count, sizeof count) != static_cast<ssize_t>(sizeof count) || count <= 0) {
      reason_ =
          "the instruction counter gave no count: this machine exposes no hardware counters (a "
          "virtual machine without PMU passthrough); count on a physical machine, or with "
          "`valgrind --tool=callgrind`. The timings do not need it";
      return std::nullopt;
    }
    return count;
  }

 private:
  int fd_ = -1;
  std::string reason_;
};

bool origin_optimized(const std::string& origin) {
  for (const LoadedPlugin& plugin : loaded_plugins()) {
    if (plugin.file.string() == origin) return plugin.optimized;
  }
#ifdef __OPTIMIZE__
  return true;  // a built-in, compiled as ctrlbench was
#else
  return false;
#endif
}

}  // namespace

std::string format_rate(double hz) {
  if (hz >= 1e6) return fmt::format("{:.3g} MHz", hz / 1e6);
  if (hz >= 1e3) return fmt::format("{:.3g} kHz", hz / 1e3);
  return fmt::format("{:.3g} Hz", hz);
}

/// `x` to two significant figures, without an exponent below 1e6: 6800, 12, 1.5, 0.34.
std::string two_significant(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return fmt::format("{}", x);
  const double step = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
  const double rounded = std::round(x / step) * step;
  return rounded >= 10.0 && rounded < 1e6 ? fmt::format("{:.0f}", rounded)
                                          : fmt::format("{:.2g}", rounded);
}

std::string UpdateTiming::verdict() const {
  const std::string largest =
      fmt::format("{:.0f}x margin up to {}", kTimingRateMargin, format_rate(max_rate_hz));
  if (margin >= 1.0) {
    return fmt::format("fits {} with {}x margin ({})", format_rate(rate_hz),
                       two_significant(margin), largest);
  }
  return fmt::format("does not fit {}: p99.9 is {:.2g} periods ({})", format_rate(rate_hz),
                     1.0 / margin, largest);
}

nlohmann::json UpdateTiming::to_json() const {
  nlohmann::json j = {{"run", run_id},
                      {"origin", origin},
                      {"optimized", optimized},
                      {"updates", updates},
                      {"median_ns", median_ns},
                      {"p90_ns", p90_ns},
                      {"p99_ns", p99_ns},
                      {"p999_ns", p999_ns},
                      {"max_ns", max_ns},
                      {"clock_overhead_ns", clock_overhead_ns},
                      {"cv", cv},
                      {"noisy", noisy()},
                      {"rate_hz", rate_hz},
                      {"margin", margin},
                      {"max_rate_hz_10x", max_rate_hz},
                      {"verdict", verdict()}};
  // Where allocations are not counted (the Python module) the member is absent, not a 0.
  if (allocations_counted()) j["allocations"] = allocations;
  j["instructions_per_update"] = instructions ? nlohmann::json(*instructions) : nlohmann::json();
  if (!instructions) j["instructions_unavailable"] = instructions_unavailable;
  j["machine"] = machine.to_json();
  return j;
}

UpdateTiming time_controller_updates(const RunSpec& spec, const RunResult& recorded,
                                     const TimingOptions& options) {
  if (options.passes < 1 || options.passes > kMaxTimingPasses) {
    throw InputError(
        "", "passes",
        fmt::format("{} timed passes; allowed: 1 to {}", options.passes, kMaxTimingPasses));
  }
  if (options.warmup_passes < 0 || options.warmup_passes > kMaxTimingPasses) {
    throw InputError("", "warmup_passes",
                     fmt::format("{} warm-up passes; allowed: 0 to {}", options.warmup_passes,
                                 kMaxTimingPasses));
  }
  if (!(options.rate_hz >= 0.0 && options.rate_hz <= 1e9)) {
    throw InputError("", "rate_hz",
                     fmt::format("{} is not a control rate; allowed: 0 (the run's) or a number of "
                                 "Hz, 0 < RATE <= 1e9",
                                 printable_excerpt(fmt::format("{}", options.rate_hz))));
  }
  if (!recorded.log || recorded.log->size() == 0) {
    throw std::runtime_error(fmt::format("run '{}' has no recorded states to replay{}", spec.id,
                                         recorded.error.empty() ? "" : ": " + recorded.error));
  }
  // The verdict is over the whole run: a run that ended early (the controller threw, the state
  // diverged, the step budget ran out) replays only its start, which says nothing of the rest.
  if (recorded.status != RunStatus::kOk) {
    const std::string why = !recorded.error.empty() ? recorded.error : recorded.outcome.reason;
    throw std::runtime_error(fmt::format(
        "run '{}' ended in status '{}' before its horizon of {:.6g} s{}: timing replays a whole "
        "run, so this one is not timed; allowed: a run that finishes (status ok)",
        spec.id, name_of(kRunStatusNames, recorded.status), spec.settings.horizon,
        why.empty() ? "" : " (" + why + ")"));
  }
  const TrajectoryLog& log = *recorded.log;
  const PlantModels models = spec.plant.build();
  auto controller = ControllerRegistry::instance().create(spec.controller.type);
  controller->configure(spec.controller.params, *models.nominal, controller_design(spec));
  if (controller->state_size() != log.state_count()) {
    throw std::runtime_error(
        fmt::format("run '{}': its log has {} controller states, and controller '{}' has {}",
                    spec.id, log.state_count(), spec.controller.type, controller->state_size()));
  }
  const RecordedReplay replay = recorded_replay(spec, log);
  ReplayedUpdate update(*controller, replay);

  UpdateTiming timing;
  timing.run_id = spec.id;
  timing.controller = spec.controller.type;
  timing.origin = ControllerRegistry::instance().find(spec.controller.type)->origin;
  timing.optimized = origin_optimized(timing.origin);
  const Eigen::Index samples = replay.size();
  const int passes = options.passes;
  // Bounded before anything is allocated: every timed update keeps its latency.
  const long long timed = static_cast<long long>(passes) * static_cast<long long>(samples);
  if (timed > kMaxTimedUpdates) {
    throw InputError("", "passes",
                     fmt::format("{} passes over the {} recorded samples of run '{}' are {} timed "
                                 "updates, more than the limit of {} (their latencies are kept "
                                 "for the quantiles); allowed: at most {} passes for this run",
                                 passes, samples, spec.id, timed, kMaxTimedUpdates,
                                 kMaxTimedUpdates / std::max<long long>(samples, 1)));
  }
  require_available_memory(static_cast<std::uintmax_t>(timed) * sizeof(double), spec.id,
                           "keeping the latencies of every timed update");
  for (int pass = 0; pass < options.warmup_passes; ++pass) {
    for (Eigen::Index k = 0; k < samples; ++k) update(k);
  }

  timing.clock_overhead_ns = clock_overhead();
  std::vector<double> latencies(static_cast<std::size_t>(passes * samples));
  std::vector<double> pass_means(static_cast<std::size_t>(passes));
  const std::size_t allocations_before = thread_allocations();
  std::size_t next = 0;
  for (int pass = 0; pass < passes; ++pass) {
    double sum = 0.0;
    for (Eigen::Index k = 0; k < samples; ++k) {
      const auto start = Clock::now();
      update(k);
      const auto stop = Clock::now();
      const double ns = std::max(0.0, nanoseconds(stop - start) - timing.clock_overhead_ns);
      latencies[next++] = ns;
      sum += ns;
    }
    pass_means[static_cast<std::size_t>(pass)] = sum / static_cast<double>(samples);
  }
  timing.allocations = thread_allocations() - allocations_before;

  InstructionCounter counter;
  if (counter.available()) {
    counter.start();
    for (Eigen::Index k = 0; k < samples; ++k) update(k);
    if (const auto count = counter.stop()) {
      timing.instructions = static_cast<double>(*count) / static_cast<double>(samples);
    }
  }
  if (!timing.instructions) timing.instructions_unavailable = counter.reason();
  timing.machine = describe_machine();

  std::sort(latencies.begin(), latencies.end());
  timing.updates = latencies.size();
  timing.median_ns = quantile(latencies, 0.5);
  timing.p90_ns = quantile(latencies, 0.9);
  timing.p99_ns = quantile(latencies, 0.99);
  timing.p999_ns = quantile(latencies, 0.999);
  timing.max_ns = latencies.back();
  const double mean =
      std::accumulate(pass_means.begin(), pass_means.end(), 0.0) / static_cast<double>(passes);
  double squares = 0.0;
  for (const double m : pass_means) squares += (m - mean) * (m - mean);
  timing.cv =
      passes > 1 && mean > 0.0 ? std::sqrt(squares / static_cast<double>(passes - 1)) / mean : 0.0;

  const bool sampled = spec.settings.mode == SimulationMode::kSampledData;
  timing.rate_hz = options.rate_hz > 0.0 ? options.rate_hz
                   : sampled             ? 1.0 / spec.settings.control_period
                                         : 1000.0;
  // A p99.9 of 0 (an update below the clock's resolution) counts as 1 ns.
  const double p999_s = std::max(timing.p999_ns, 1.0) * 1e-9;
  timing.margin = 1.0 / (timing.rate_hz * p999_s);
  timing.max_rate_hz = 1.0 / (kTimingRateMargin * p999_s);
  return timing;
}

}  // namespace ctrlbench
