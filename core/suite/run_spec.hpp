// One run, resolved: every component's type and complete parameters, the plant's true and
// nominal parameters, the initial state and the simulation settings, as read from a suite's run
// object (core/suite/run_reader.hpp) or built in code (core/run/run_builder.hpp). A RunSpec is
// plain data: executing it (core/execute/run_executor.hpp) builds the objects it names.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/rigid_body_model.hpp"
#include "core/sim/simulation_settings.hpp"
#include "core/suite/run_limits.hpp"
#include "core/types.hpp"

namespace ctrlbench {

struct ComponentSpec {
  std::string type;
  nlohmann::json params;  ///< resolved: every parameter present, defaults filled in
};

struct PlantSpec {
  std::string type;
  std::string nominal_type;  ///< plant kind of the nominal model; the same as type by default
  nlohmann::json truth;      ///< resolved parameters of the true plant
  nlohmann::json nominal;    ///< resolved parameters of the nominal model the controller sees
  Eigen::Index dof = 0;
  nlohmann::json friction;  ///< resolved joint friction of the true plant, null for none
  nlohmann::json payload;   ///< resolved payload step of the true plant, null for none
  std::filesystem::path
      base_directory;  ///< the suite file's folder: relative "file" paths start here
  /// The models as reading the run built them (to learn the DOF and check the run against
  /// them), shared by the runs of a suite that have the same plant; null when reading kept
  /// none (core/suite/run_reader.hpp says when).
  std::shared_ptr<const PlantModels> built;

  /// Builds both models, with relative "file" parameters taken from base_directory.
  PlantModels build() const;
  /// Models of its own for one run: copies of `built` (no file is read again), or build().
  PlantModels instantiate() const;
};

struct RunSpec {
  std::string id;
  std::string description;
  std::string group;  ///< runs drawn in the same figures; "" groups runs by scenario
  PlantSpec plant;
  ComponentSpec controller;
  ComponentSpec reference;
  ComponentSpec disturbance;
  Vector q0;
  Vector dq0;
  SimulationSettings settings;
  std::vector<double> settling_bands;
  double steady_window_start = 5.0;  ///< used when the controller declares no bound
  std::string path;                  ///< JSON path of the run in the suite ("runs[2]")
  nlohmann::json sweep;              ///< for a sweep's run: what the sweep set; null otherwise
  bool write_timeseries = true;      ///< write the CSV (sweep runs: when the sweep asks for it)
  RunCostEstimate cost;              ///< its steps and log size, checked against the limits

  /// The run with every default filled in, as the report records it: each settings object is
  /// written from its declaration (core/suite/run_settings.hpp), without the keys that do not apply
  /// to the run (control_period in continuous mode, tolerances of a fixed step, ideal sensing).
  nlohmann::json resolved_json() const;
};

}  // namespace ctrlbench
