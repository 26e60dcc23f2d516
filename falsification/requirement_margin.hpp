// The robustness of a requirement on one run: a signed, normalised margin, negative when the run
// violates it, that a search can minimise (docs/falsification.md gives each definition and
// relates it to the robustness of signal temporal logic).
//   metric <= A:                 m = (A - v) / A
//   metric >= A:                 m = (v - A) / A
//   per joint (limits L_i):      v = max_i v_i / L_i, A = 1
//   settling time <= T, settled: m = (T - t_s) / T, a time robustness: how much earlier than
//                                the bound the error entered its band for good
//   settling time, unsettled:    m = (T - H) / T - 1 - ln(1 + d), d = max_j max(0, |e_j(H)| / b
//                                - 1): below every settled run of horizon H (whose margins are
//                                at least (T - H) / T), and graded by how far outside its band
//                                b the error ends, so that a search is not left on a plateau
//   failed run:                  m = kFailedMargin (it diverged, timed out or could not run:
//                                a counterexample by itself, below every finished run)
// The watch ends a run as soon as its requirement is broken (early stopping): a metric that
// grows with time already above A, or the error outside its band after the bound. Its margin
// at that moment bounds the whole run's from above.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/execute/run_executor.hpp"
#include "core/metrics/run_metrics.hpp"
#include "core/sim/run_watch.hpp"
#include "falsification/falsify_definition.hpp"

namespace ctrlbench {

/// The margin of a run that failed; below every margin a finished run can have (an unsettled
/// run's is -ln(1 + d) - 1 - (H - T) / T, which stays above it for any error a run that did not
/// diverge can end with).
inline constexpr double kFailedMargin = -1e4;

/// The checks a watch makes over a run's horizon: often enough to stop within 1 % of it.
inline constexpr std::size_t kRequirementChecksPerRun = 100;

struct RequirementCheck {
  double margin = 0.0;
  bool violated = false;
  std::optional<double> value;  ///< the metric's value; none when unsettled or failed
  double bound = 0.0;           ///< A or T as measured: the run's own declared bound
  /// "met", "violated", "unsettled" (a settling time), "failed: STATUS", or "stopped" (ended
  /// early once broken: the margin bounds the whole run's from above)
  std::string outcome;
};

/// The requirement's bound for a run: its number, or the run's declared settling bound
/// (nullopt when the controller declares none in seconds).
std::optional<double> requirement_bound(const Requirement& requirement, const RunResult& result);

/// \brief The margin of `requirement` on `result`, a run of `spec` that ended (ok, failed, or
/// stopped by `watch`, which then holds what it saw).
RequirementCheck check_requirement(const Requirement& requirement, const RunSpec& spec,
                                   const RunResult& result,
                                   const class RequirementWatch* watch = nullptr);

/// Ends a run once its requirement is broken: a metric that grows with time above its bound
/// (at_most), or, for a settling time, the error outside its band at a time past the bound.
class RequirementWatch final : public RunWatch {
 public:
  /// The bound is the requirement's number, or (declared_bound) the run's declared settling
  /// bound, which the run's metric settings carry at start().
  RequirementWatch(const Requirement& requirement, std::size_t expected_samples);

  void start(const MetricSettings& settings) override;
  std::optional<std::string> check(const TrajectoryLog& log) override;

  bool stopped() const { return stopped_; }
  /// At the stop: the margin on the samples the run reached, an upper bound of the whole run's.
  double margin_at_stop() const { return margin_; }
  std::optional<double> value_at_stop() const { return value_; }

  /// Whether a watch can ever stop a run of `requirement`.
  static bool can_stop(const Requirement& requirement);

 private:
  Requirement requirement_;  ///< a copy: a watch may outlive the requirement it was made from
  double bound_;
  double band_ = 0.0;
  std::size_t check_every_;
  MetricSettings settings_;
  bool stopped_ = false;
  double margin_ = 0.0;
  std::optional<double> value_;
};

/// The settling band a settling-time column names ("settling_time@0.01": 0.01).
double settling_band_of(const MetricColumn& column);

}  // namespace ctrlbench
