// Reads one run object of a suite (docs/suite-format.md, "Run") in three steps:
//   1. parse: every object is resolved against its declaration (a component's ParameterSchema,
//      core/suite/run_settings.hpp for the settings): keys, types, ranges, defaults;
//   2. build: the plant's models are built once, to learn the DOF that joint vectors expand
//      to, and kept for the run (PlantSpec::built), shared by the runs with the same plant;
//   3. validate: the rules that tie keys together (steps that divide periods, modes that a key
//      needs, the engine's timestep), and each component configured once on the built models,
//      so that an error in any of them is an input error before anything runs.
// Errors are InputError with the JSON path of the offending key.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/suite/run_spec.hpp"

namespace ctrlbench {

/// \brief Reads runs relative to one folder (a suite file's), building each distinct plant
/// once. It keeps the models of up to kMaxKeptPlants distinct plants for the runs to copy; a
/// run with another plant beyond that is still checked on its models, and builds them again
/// when it executes, so that a suite of many different plants holds no more than that many.
class RunReader {
 public:
  static constexpr std::size_t kMaxKeptPlants = 64;

  explicit RunReader(std::filesystem::path base_directory = {});

  /// \param path the run's JSON path in messages ("runs[2]"; "" for a lone run).
  /// \param is_sweep_run its id was composed by a sweep, which checked its parts.
  RunSpec read(const nlohmann::json& run, const std::string& path, bool is_sweep_run = false);

 private:
  /// The built models of `plant`: from the cache, or built now.
  std::shared_ptr<const PlantModels> models_of(const PlantSpec& plant, const std::string& path);

  std::filesystem::path base_directory_;
  std::map<std::string, std::shared_ptr<const PlantModels>> kept_;
};

}  // namespace ctrlbench
