// A sweep of a suite file: one run template expanded into many runs, over grid axes (every
// combination of listed values) and random axes (a number of samples drawn from distributions).
// The format is in docs/suite-format.md, section "Sweeps".
//
// Runs are numbered grid point by grid point (the last grid axis fastest), and within a point
// sample 0 to count-1. A run's id is "<sweep id>.<label of each grid value>.s<sample>", so it does
// not depend on other sweeps or on the run's position in the file. Sample k's seed is
// sample_seed(master seed, k), the same at every grid point: every controller of a grid meets the
// same initial states and the same plants (common random numbers), which is what a comparison
// needs. Each random axis draws from its own stream of that seed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params/name_table.hpp"
#include "core/sweep/parameter_path.hpp"

namespace ctrlbench {

struct GridAxis {
  ParameterPath path;
  std::vector<nlohmann::json> values;
  std::vector<std::string> labels;  ///< one per value, used in run ids and group names
  std::string json_path;            ///< where the axis is in the suite ("sweeps[0].grid[1]")
};

enum class Distribution { kUniform, kNormal, kLogUniform, kSeed };
inline constexpr NameTable<Distribution, 4> kDistributionNames{
    {{Distribution::kUniform, "uniform"},
     {Distribution::kNormal, "normal"},
     {Distribution::kLogUniform, "log-uniform"},
     {Distribution::kSeed, "seed"}}};

enum class DrawApplication { kSet, kAdd, kScale };
inline constexpr NameTable<DrawApplication, 3> kDrawApplicationNames{
    {{DrawApplication::kSet, "set"},
     {DrawApplication::kAdd, "add"},
     {DrawApplication::kScale, "scale"}}};

struct RandomAxis {
  ParameterPath path;
  Distribution distribution = Distribution::kUniform;
  double first = 0.0;   ///< low (uniform, log-uniform) or mean (normal)
  double second = 1.0;  ///< high (uniform, log-uniform) or standard deviation (normal)
  DrawApplication application = DrawApplication::kSet;
  std::string json_path;
};

struct SweepDefinition {
  std::string id;
  std::string description;
  std::string group;            ///< figure group of the runs; the sweep id by default
  nlohmann::json run_template;  ///< a run without id, merged over the suite's defaults
  std::vector<GridAxis> grid;
  std::size_t sample_count = 0;  ///< 0: no random axes, one run per grid point
  std::uint64_t master_seed = 0;
  std::vector<RandomAxis> random;
  std::vector<std::string> group_by;  ///< paths the aggregates group by; default: the grid axes
  bool timeseries = false;            ///< write every run's CSV (replays with --only always do)
  /// "paired": the controller every other one of the sweep is compared with, case by case, on
  /// the web page (docs/statistics.md), and on which metrics; "" for none.
  std::string paired_baseline;
  std::vector<std::string> paired_metrics;
  std::string json_path;  ///< "sweeps[0]"

  /// Grid points and runs; SIZE_MAX when the product overflows (run_count_estimate() is then
  /// the true size).
  std::size_t point_count() const;
  std::size_t run_count() const;
  /// The run count in floating point, exact up to 2^53 and never wrapped.
  double run_count_estimate() const;

  /// What the report keeps of the definition: id, axes, count, seed and grouping.
  nlohmann::json summary_json() const;
};

/// \brief Reads one random axis at `path` (its keys: sweep_keys::kRandomAxis); throws
/// InputError naming the key. A falsify section's search box is written in the same syntax.
RandomAxis read_random_axis(const nlohmann::json& object, const std::string& path);

/// \brief Reads `sweeps[i]`; throws InputError naming the JSON path and the allowed values.
SweepDefinition read_sweep_definition(const nlohmann::json& object, const std::string& path);

/// One expanded run: its id, its JSON (a run object as in "runs") and what the sweep set in it.
struct SweepRun {
  std::string id;
  nlohmann::json run;
  nlohmann::json sweep;  ///< {id, point: {path: label}, sample, seed, values: {path: value}}
};

/// Resolves a run's JSON (defaults filled in) so that random axes can add to or scale its values.
using ResolveRun = std::function<nlohmann::json(const nlohmann::json& run)>;

/// \brief Expands the sweep over `defaults` and calls `emit` once per run, in run order.
void expand_sweep(const SweepDefinition& sweep, const nlohmann::json& defaults,
                  const ResolveRun& resolve, const std::function<void(SweepRun&&)>& emit);

}  // namespace ctrlbench
