// One search for a counterexample: a requirement, a nominal run and a box of cases around it.
// An NLopt global method, then a local one from its worst case, minimise the requirement's
// margin (falsification/requirement_margin.hpp) over the box; a negative margin is a case that
// breaks the requirement. Beside it, the same number of uniformly random cases of the box from
// the same seed: what the search adds over sampling. With early stopping, a search ends at its
// first violation and the run that shows it ends as soon as it breaks; the counterexample is then
// run again to its horizon, so that its margin and value are the whole run's.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/run_spec.hpp"
#include "falsification/falsify_definition.hpp"
#include "falsification/requirement_margin.hpp"
#include "falsification/search_box.hpp"

namespace ctrlbench {

/// What a search runs: its requirement, the nominal run as the suite writes it, the box, and how
/// a case's run JSON becomes a run (the suite's reader, defaults and limits).
struct FalsifyTarget {
  const Requirement* requirement = nullptr;
  const SearchSettings* search = nullptr;
  bool early_stopping = true;
  nlohmann::json nominal;
  SearchBox box;
  std::function<RunSpec(const nlohmann::json& run)> read_run;
};

/// One case the search (or the sampling) ran.
struct FalsifyCase {
  /// "global", "local" or "random"; "replay" for the worst case's run again to its horizon
  std::string stage;
  std::vector<double> unit;    ///< the point of the unit cube
  std::vector<double> values;  ///< each coordinate's value (SearchBox::values_at)
  RequirementCheck check;

  /// {"stage", "unit", "values", "check": {"margin", "violated", "value", "bound", "outcome"}};
  /// every number round-trips exactly, so that a replayed case steers a search as the run did.
  nlohmann::json to_json() const;
  /// Throws nlohmann::json::exception for a JSON of another shape.
  static FalsifyCase from_json(const nlohmann::json& json);
};

/// What a search (or a sampling) writes down as it goes, and what an interrupted one of the
/// same seed wrote: a history to continue from (`ctrlbench falsify --resume`).
struct CaseLog {
  /// The cases of an earlier run of this search, in the order they ran: each is taken in place
  /// of running the case again where the search asks for the same point, so that the search
  /// follows the same path to the same result. A case at another point is an error (the history
  /// is of another suite, seed or build).
  std::vector<FalsifyCase> recorded;
  /// Called with each case this process runs (the recorded ones are not), the worst case's run
  /// to its horizon (stage "replay") included.
  std::function<void(const FalsifyCase&)> on_case;
  /// Once set, the search throws before its next case (a signal: --resume continues).
  const std::atomic<bool>* stop_requested = nullptr;
};

struct SearchOutcome {
  std::uint64_t seed = 0;
  std::vector<FalsifyCase> cases;            ///< in the order they ran
  std::optional<std::size_t> worst;          ///< the case of the lowest margin
  std::optional<long long> first_violation;  ///< runs made up to the first violation (1-based)
  std::vector<double> convergence;           ///< the lowest margin after each run
  std::string stopped;  ///< "violation" (early stopping), "evaluations", or the local stage's end
  /// The local stage's starts: from the global stage's worst case, then, each time it converges
  /// with runs left, from the next lowest margin the global stage saw.
  long long local_starts = 0;
  /// The worst case run again to its horizon (early stopping cut it short); unset otherwise.
  std::optional<RequirementCheck> replayed;
  /// The cases taken from a CaseLog's record rather than run; not part of the result.
  long long from_history = 0;

  bool violated() const { return first_violation.has_value(); }
  /// The worst case's check: its full run's when it was replayed.
  const RequirementCheck& worst_check() const;

  /// Every member, numbers exact: an outcome as an MPI rank or a shard hands it on.
  nlohmann::json to_json() const;
  /// Throws nlohmann::json::exception for a JSON of another shape.
  static SearchOutcome from_json(const nlohmann::json& json);
};

/// \brief Searches the box from `seed`, one case at a time. NLopt draws its random numbers from
/// a state of its own per thread (libnlopt keeps it thread-local), seeded here, so searches may
/// run on several threads at once and each gives what it gives alone.
SearchOutcome search_counterexample(const FalsifyTarget& target, std::uint64_t seed,
                                    const CaseLog& log = {});

/// \brief `count` cases drawn uniformly from the box (each coordinate from the stream of `seed`
/// and its name), early stopping as in the search.
SearchOutcome sample_counterexample(const FalsifyTarget& target, std::uint64_t seed,
                                    long long count, const CaseLog& log = {});

/// The check of one case at `unit` (the unit cube), its run to the horizon when `watched` is
/// false.
FalsifyCase evaluate_case(const FalsifyTarget& target, const std::vector<double>& unit,
                          const std::string& stage, bool watched);

}  // namespace ctrlbench
