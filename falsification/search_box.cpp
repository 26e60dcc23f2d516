#include "falsification/search_box.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_reader.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// The value a coordinate's draw `x` puts in the run: x, base + x or base * x.
double axis_applied(const RandomAxis& axis, double x, const Json& base) {
  switch (axis.application) {
    case DrawApplication::kAdd:
      return base.get<double>() + x;
    case DrawApplication::kScale:
      return base.get<double>() * x;
    case DrawApplication::kSet:
      break;
  }
  return x;
}

}  // namespace

SearchBox::SearchBox(const std::vector<RandomAxis>& axes, const Json& resolved)
    : axes_(axes), resolved_(resolved) {
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const RandomAxis& axis = axes_[a];
    const Json* base = axis.path.find(resolved_);
    const bool log = axis.distribution == Distribution::kLogUniform;
    const auto require_number = [&](const Json& value) {
      if (axis.application != DrawApplication::kSet && !value.is_number()) {
        throw InputError("", axis.json_path,
                         fmt::format("'{}' is {} in the run, so a value cannot be added to it or "
                                     "scale it; allowed: \"apply\": \"set\", or a path to a number",
                                     axis.path.text(), json_type_name(value)));
      }
    };
    if (base == nullptr) {
      if (axis.application != DrawApplication::kSet) {
        throw InputError("", axis.json_path,
                         fmt::format("the run has no value at '{}' to add to or scale; allowed: "
                                     "\"apply\": \"set\", or a path the run has",
                                     axis.path.text()));
      }
      coordinates_.push_back({a, std::nullopt, axis.path.text(), axis.first, axis.second, log});
    } else if (base->is_array()) {
      for (std::size_t i = 0; i < base->size(); ++i) {
        require_number((*base)[i]);
        coordinates_.push_back(
            {a, i, fmt::format("{}[{}]", axis.path.text(), i), axis.first, axis.second, log});
      }
    } else {
      require_number(*base);
      coordinates_.push_back({a, std::nullopt, axis.path.text(), axis.first, axis.second, log});
    }
  }
}

std::vector<double> SearchBox::values_at(const std::vector<double>& unit) const {
  std::vector<double> values(coordinates_.size());
  for (std::size_t k = 0; k < coordinates_.size(); ++k) {
    const BoxCoordinate& c = coordinates_[k];
    const double u = std::clamp(unit[k], 0.0, 1.0);
    values[k] = c.log ? std::exp(std::log(c.low) + u * (std::log(c.high) - std::log(c.low)))
                      : c.low + u * (c.high - c.low);
  }
  return values;
}

Json SearchBox::inputs(const std::vector<double>& values) const {
  Json out = Json::object();
  for (std::size_t k = 0; k < coordinates_.size(); ++k) {
    const BoxCoordinate& c = coordinates_[k];
    const RandomAxis& axis = axes_[c.axis];
    const Json* base = axis.path.find(resolved_);
    if (c.element) {
      Json& list = out[axis.path.text()];
      if (list.is_null()) list = Json::array();
      list.push_back(axis_applied(axis, values[k], (*base)[*c.element]));
    } else {
      out[axis.path.text()] = axis_applied(axis, values[k], base != nullptr ? *base : Json(0.0));
    }
  }
  return out;
}

Json SearchBox::run_at(const Json& nominal, const std::vector<double>& values) const {
  Json run = nominal;
  const Json set = inputs(values);
  for (const RandomAxis& axis : axes_) {
    axis.path.assign(run, set.at(axis.path.text()), resolved_, axis.json_path);
  }
  return run;
}

void SearchBox::check_extremes(const Json& nominal, const std::string& run_id,
                               const std::function<void(const Json& run)>& read) const {
  for (std::size_t k = 0; k < dimension(); ++k) {
    for (const double end : {0.0, 1.0}) {
      std::vector<double> unit(dimension(), 0.5);
      unit[k] = end;
      const std::vector<double> values = values_at(unit);
      try {
        read(run_at(nominal, values));
      } catch (const InputError& error) {
        const BoxCoordinate& c = coordinates_[k];
        throw InputError(
            "", axes_[c.axis].json_path,
            fmt::format("at {} = {} (its {}), run {} is refused: {}: {}", c.name, values[k],
                        end == 0.0 ? "low" : "high", run_id, error.json_path(), error.detail()));
      }
    }
  }
}

Json SearchBox::to_json() const {
  Json out = Json::array();
  for (const RandomAxis& axis : axes_) {
    out.push_back({{"path", axis.path.text()},
                   {"distribution", name_of(kDistributionNames, axis.distribution)},
                   {"low", axis.first},
                   {"high", axis.second},
                   {"apply", name_of(kDrawApplicationNames, axis.application)}});
  }
  return out;
}

}  // namespace ctrlbench
