// The search box of a falsify section: its axes (a sweep's random axes, uniform or log-uniform)
// as coordinates of the unit cube the optimizers search, one per axis, or one per element of an
// axis whose value in the run is an array (each mass of "plant.true.masses"). A point of the
// cube is a case: the nominal run with each axis's value set, added or scaled as the axis says
// (core/sweep/sweep_definition.hpp). A log-uniform axis is searched on the log of its value.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sweep/sweep_definition.hpp"

namespace ctrlbench {

struct BoxCoordinate {
  std::size_t axis = 0;                ///< index into the section's axes
  std::optional<std::size_t> element;  ///< the array element, for an axis over an array
  std::string name;                    ///< "initial_state.q[0]", "plant.true.masses[1]"
  double low = 0.0;
  double high = 0.0;
  bool log = false;
};

class SearchBox {
 public:
  /// \param resolved the nominal run with its defaults filled in: an axis over an array gets a
  /// coordinate per element, and add or scale apply to its values. Throws InputError at the
  /// axis for add or scale on a value that is not a number (or numbers).
  SearchBox(const std::vector<RandomAxis>& axes, const nlohmann::json& resolved);

  std::size_t dimension() const { return coordinates_.size(); }
  const std::vector<BoxCoordinate>& coordinates() const { return coordinates_; }
  const std::vector<RandomAxis>& axes() const { return axes_; }

  /// The drawn value of each coordinate at `unit` (in [0, 1] each): low + u (high - low), or
  /// its log-uniform counterpart.
  std::vector<double> values_at(const std::vector<double>& unit) const;

  /// What the case sets, by axis path: {"initial_state.q[0]": 0.3, "plant.true.masses": [1.1,
  /// 0.9]}, the values the run gets after add or scale.
  nlohmann::json inputs(const std::vector<double>& values) const;

  /// `nominal` (the run as the suite writes it) with each axis's value in place.
  nlohmann::json run_at(const nlohmann::json& nominal, const std::vector<double>& values) const;

  /// \brief Each coordinate at its low and at its high, the others at the centre, as a case of
  /// `nominal` (run `run_id`) that `read` must accept: a value some run refuses (a mass scaled
  /// below zero) is refused here, before anything runs. Throws InputError at the axis, naming the
  /// coordinate, the value and the run's own complaint.
  void check_extremes(const nlohmann::json& nominal, const std::string& run_id,
                      const std::function<void(const nlohmann::json& run)>& read) const;

  /// The box as falsified.json records it: per axis {path, distribution, low, high, apply}.
  nlohmann::json to_json() const;

 private:
  std::vector<RandomAxis> axes_;
  nlohmann::json resolved_;
  std::vector<BoxCoordinate> coordinates_;
};

}  // namespace ctrlbench
