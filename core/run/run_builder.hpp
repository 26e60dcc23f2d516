// A run specification built in code, for programs that embed ctrlbench (a tuner, a notebook,
// a test): the same run a suite file describes, without writing JSON. build() validates it
// with the suite reader's own checks, so a run from code and a run from a file can never
// differ in what they accept or in what they resolve to.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/suite/run_limits.hpp"
#include "core/suite/suite.hpp"

namespace ctrlbench {

/// Parameters of a component by name, as in a suite's "params": {{"Ts", 5.0}, {"kappa", 0.4}}.
/// Names not given keep their defaults; `{}` keeps them all.
using Parameters = nlohmann::json;

/// \brief Builds one validated RunSpec. Every setter returns the builder, so a run reads as one
/// expression; each mirrors a key of the suite format (docs/suite-format.md), and what is not
/// set takes the suite format's default.
///
///     const RunSpec spec = RunBuilder("paper-ic")
///                              .controller("aptbc", {{"Ts", 5.0}})
///                              .initial_state({1.0, 1.0})
///                              .build();
class RunBuilder {
 public:
  explicit RunBuilder(std::string id);

  /// The plant kind, its true parameters and the nominal ones the controller sees.
  RunBuilder& plant(const std::string& type, const Parameters& truth = {},
                    const Parameters& nominal = {});
  RunBuilder& controller(const std::string& type, const Parameters& params = {});
  RunBuilder& reference(const std::string& type, const Parameters& params = {});
  RunBuilder& disturbance(const std::string& type, const Parameters& params = {});
  /// q(0) [rad] and dq(0) [rad/s]; an empty dq is zero.
  RunBuilder& initial_state(const std::vector<double>& q, const std::vector<double>& dq = {});
  RunBuilder& horizon(double seconds);
  /// The controller every `control_period` seconds under a zero-order hold (sampled-data mode).
  RunBuilder& sampled_data(double control_period);
  /// "rk4" with step `dt`, or "dopri5" with first step `dt` and tolerances.
  RunBuilder& integrator(const std::string& type, double dt);
  RunBuilder& log_period(double seconds);
  /// |u_i| <= limit[i] [N m], applied by the framework to whatever the controller commands.
  RunBuilder& torque_limit(const std::vector<double>& limit);
  RunBuilder& settling_bands(const std::vector<double>& bands);
  /// Any other key of a suite's run ("sensing", "metrics", ...), as its JSON value.
  RunBuilder& set(const std::string& key, const nlohmann::json& value);
  /// Where relative "file" parameters (a URDF) start; the current folder by default.
  RunBuilder& base_directory(std::filesystem::path directory);
  RunBuilder& limits(const RunLimits& limits);

  /// \brief The run, validated and resolved as parse_run does. Throws InputError naming the
  /// key, the problem and what is allowed, as for a suite file ("<code>" in place of its name).
  RunSpec build() const;

  /// The run as a suite file would hold it.
  const nlohmann::json& json() const { return run_; }

 private:
  nlohmann::json run_;
  std::filesystem::path base_directory_;
  RunLimits limits_;
};

}  // namespace ctrlbench
