// The "falsify" section of a suite: which claims to search a counterexample for. A section names
// a sweep of the suite, whose runs give the controllers and the nominal case (each controller's
// run at its grid point, before the sweep's random draws); the requirements each run must meet;
// the search box, axes in the syntax of a sweep's random axes (by default the box of the sweep's
// own random axes, the support of its distribution); and the search's settings. Every
// (controller, requirement) pair is one search (falsification/falsifier.hpp). docs/
// falsification.md documents the section; read_falsify_sections checks it against the suite.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/metric_declarations.hpp"
#include "core/params/name_table.hpp"
#include "core/suite/suite.hpp"
#include "core/sweep/sweep_definition.hpp"

namespace ctrlbench {

/// Which side of its bound a requirement's metric must stay on.
enum class RequirementSense { kAtMost, kAtLeast };

/// One requirement, checked on every run of the search: "metric <= bound" or ">= bound".
struct Requirement {
  MetricColumn column;  ///< the metric; per joint: max_i value_i / limit_i
  RequirementSense sense = RequirementSense::kAtMost;
  double bound = 0.0;  ///< > 0; 1 for a per-joint requirement; unused for a declared bound
  /// The bound is the controller's own declared settling bound [s] ("at_most":
  /// "declared_bound"), read from each run; the metric is then a settling time.
  bool declared_bound = false;
  std::vector<double> per_joint;  ///< "at_most_per_joint": each joint's limit
  std::string json_path;

  /// As the outputs write it: "settling_time@0.01 <= declared_bound", "peak_torque <= 50".
  std::string text() const;
};

/// NLopt's global methods for the search, by the names the suite uses. CRS2 (controlled random
/// search with local mutation) keeps a population spread over the box, so it also explores away
/// from the first decline it finds; ISRES as the tuner uses it; DIRECT-L divides the box
/// deterministically, so it covers small regions that random points miss.
enum class FalsifyGlobal { kCrs2, kIsres, kDirect, kNone };
inline constexpr NameTable<FalsifyGlobal, 4> kFalsifyGlobalNames{{
    {FalsifyGlobal::kCrs2, "crs2"},
    {FalsifyGlobal::kIsres, "isres"},
    {FalsifyGlobal::kDirect, "direct"},
    {FalsifyGlobal::kNone, "none"},
}};
/// The local polish from the global stage's worst case; BOBYQA stays inside the box and models
/// the margin quadratically, COBYLA linearly, Nelder-Mead needs no model.
enum class FalsifyLocal { kBobyqa, kCobyla, kNelderMead, kNone };
inline constexpr NameTable<FalsifyLocal, 4> kFalsifyLocalNames{{
    {FalsifyLocal::kBobyqa, "bobyqa"},
    {FalsifyLocal::kCobyla, "cobyla"},
    {FalsifyLocal::kNelderMead, "nelder-mead"},
    {FalsifyLocal::kNone, "none"},
}};

/// The most runs one search may make, and the most replicates of it: a typo in a count should
/// not start a month of computing.
inline constexpr long long kMaxSearchEvaluations = 100000;
inline constexpr long long kMaxSearchReplicates = 100;

struct SearchSettings {
  FalsifyGlobal global = FalsifyGlobal::kCrs2;
  long long global_evaluations = 0;
  FalsifyLocal local = FalsifyLocal::kBobyqa;
  long long local_evaluations = 0;
  std::uint64_t seed = 1;  ///< NLopt's random numbers and the random baseline's points
  /// Each search is made this many times, from seeds seed, seed + 1, ...: how often it finds a
  /// violation is its success rate.
  long long replicates = 1;
  /// The same number of uniformly random cases from the box, the same seed, searched beside:
  /// what the search adds over sampling.
  bool random_baseline = true;
};

struct FalsifyDefinition {
  std::string id;           ///< names the section in falsified.json; "falsify" for a lone object
  std::string description;  ///< as written ("" for none)
  std::string json_path;    ///< "falsify", or "falsify[1]" in an array
  std::string sweep;        ///< the sweep whose grid points give the nominal runs
  std::vector<std::string> controllers;  ///< the controller types searched, in the sweep's order
  std::vector<Requirement> requirements;
  /// The search box: uniform or log-uniform axes (a log-uniform axis is searched on the log of
  /// its value); an axis over an array value has one coordinate per element.
  std::vector<RandomAxis> axes;
  bool axes_from_sweep = false;  ///< the box is the sweep's random axes'
  SearchSettings search;
  /// A search ends at its first violation, and the run that shows it ends as soon as the
  /// requirement is broken; false: every search spends its evaluations, every run reaches its
  /// horizon, and the worst case found is reported.
  bool early_stopping = true;
};

/// \brief The box of `sweep`'s random axes, the support of its distribution. Throws InputError
/// at an axis whose distribution is neither uniform nor log-uniform, or at `path` for a sweep
/// without random axes; `owner` names what needs the box ("falsify section 'bounds'") and
/// `instead` what the user may give in its place.
std::vector<RandomAxis> sweep_support_axes(const SweepDefinition& sweep, const std::string& owner,
                                           const std::string& path, const std::string& instead);

/// \brief A "search" object (an empty object: every default) resolved against
/// falsify_settings::search() at `path`, with the rules that tie its keys checked.
SearchSettings read_search_settings(const nlohmann::json& search, const std::string& path);

/// \brief Reads and checks every section of `falsify` (the suite's "falsify" value: one section,
/// or an array of sections with distinct ids) against `suite`: the sweep exists, the controllers
/// run in it, the requirements name declared metrics with positive bounds, the axes form a box.
/// What needs a run built (an axis path the run refuses, a controller without a declared bound)
/// is checked by the plan (falsification/falsify_plan.hpp). Throws InputError naming the JSON
/// path.
std::vector<FalsifyDefinition> read_falsify_sections(const nlohmann::json& falsify,
                                                     const Suite& suite);

}  // namespace ctrlbench
