// The gains of a tuned.json applied to a suite's runs: `ctrlbench run SUITE --params tuned.json`
// runs every controller the file tuned with its tuned free parameters (docs/tuning.md), so the
// held-out comparison can be reproduced, and extended, without tuning again. A section's gains
// go to the runs of its training and test sweeps; a file of one section whose sweeps the suite
// does not have (another suite) applies to every run of its controllers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/suite.hpp"
#include "tuning/free_parameter_name.hpp"
#include "tuning/tuned_file.hpp"

namespace ctrlbench {

/// A tuned.json read for its gains: the file typed (tuning/tuned_file.hpp), with what the
/// messages of applying it name.
struct TunedParameters {
  std::string file;
  std::string sha256;           ///< of the file's bytes
  TunedFile tuned;              ///< the file, read once
  int suite_run_hash_line = 0;  ///< lines in the file, for messages
  int sections_line = 0;
};

/// What `run` applies of a tuned file.
struct TunedChoice {
  /// The one section to apply, by id (a point of a budget front); "" for all of them.
  std::string section;
  /// Apply a tuning of other runs (another suite, or this one since changed).
  bool from_other_suite = false;
};

/// Where the gains of a command's runs come from (`run`, `timing`, Python's load_suite): a tuned
/// file named on the command line, else the suite's own "tuned" file unless the default gains
/// are asked for.
struct TunedGainsSource {
  std::string params_file;     ///< --params FILE; "" for none
  bool default_gains = false;  ///< --default-gains: ignore the suite's "tuned" file
  TunedChoice choice;          ///< --section, --params-from-other-suite
};

/// \brief Reads a tuned.json (a regular file under the size limit, of the schema version and
/// shape of tuning/tuned_document.hpp). Every tuned value must be named as a free parameter
/// ("kd", "kp[1]") of its section's search and lie within its range (the file was edited
/// otherwise). Throws InputError naming the file, line and JSON path.
TunedParameters read_tuned_parameters(const std::filesystem::path& file);

/// \brief Sets the tuned values in the runs of `suite` a section applies to (above), checks each
/// against the controller's schema, and updates the suite's run hash. Throws InputError naming
/// the tuned file for a tuning of other runs (unless `choice` allows it), a parameter the
/// controller does not have, a value outside its range, a file of several sections none of
/// whose sweeps the suite has, or several sections for the same runs (the points of a budget
/// front) without `choice.section`.
void apply_tuned_parameters(Suite& suite, const TunedParameters& tuned,
                            const TunedChoice& choice = {});

/// \brief Applies the gains `source` names to the runs of `suite` (read_tuned_parameters and
/// apply_tuned_parameters), or leaves the suite's gains. Throws InputError as those do, and for
/// a choice of section or suite when there is no tuned file to apply it to.
void apply_tuned_gains(Suite& suite, const TunedGainsSource& source);

}  // namespace ctrlbench
