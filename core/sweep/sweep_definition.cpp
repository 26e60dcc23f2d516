#include "core/sweep/sweep_definition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json/json_path.hpp"
#include "core/json/json_reader.hpp"
#include "core/metrics/metric_declarations.hpp"
#include "core/params/identifier.hpp"
#include "core/params/range.hpp"
#include "core/params/value_reader.hpp"
#include "core/sweep/random_stream.hpp"
#include "core/sweep/sweep_keys.hpp"

namespace ctrlbench {

namespace {
using Json = nlohmann::json;
}  // namespace

namespace {

std::string default_label(const Json& value, std::size_t index) {
  if (value.is_number()) return name_safe(format_number(value.get<double>()));
  if (value.is_string()) return name_safe(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_object() && value.contains("type") && value.at("type").is_string()) {
    return name_safe(value.at("type").get<std::string>());
  }
  return fmt::format("v{}", index);
}

GridAxis read_grid_axis(const std::string& path_text, const Json& values, const Json& labels,
                        const std::string& path, const std::string& values_path) {
  GridAxis axis;
  axis.json_path = path;
  axis.path = ParameterPath::parse(path_text, path);
  if (!values.is_array() || values.empty()) {
    throw InputError(
        "", values_path,
        "expected a non-empty array of the values to run, got " +
            (values.is_array() ? std::string("an empty array") : json_type_name(values)));
  }
  axis.values.assign(values.begin(), values.end());
  if (!labels.is_null()) {
    const std::string labels_path = member_path(path, "labels");
    if (!labels.is_array() || labels.size() != values.size()) {
      throw InputError("", labels_path,
                       fmt::format("expected an array of {} labels, one per value", values.size()));
    }
    for (std::size_t k = 0; k < labels.size(); ++k) {
      const std::string label = read_string(labels[k], element_path(labels_path, k));
      require_name(label, element_path(labels_path, k), "label (a part of a run id)",
                   NameKind::kLabel);
      axis.labels.push_back(label);
    }
  } else {
    for (std::size_t k = 0; k < values.size(); ++k) {
      axis.labels.push_back(default_label(values[k], k));
      if (const std::string problem = name_problem(axis.labels.back(), NameKind::kLabel);
          !problem.empty()) {
        throw InputError("", element_path(values_path, k),
                         fmt::format("this value cannot label its runs' ids ({}); give the axis "
                                     "\"labels\"",
                                     problem));
      }
    }
  }
  std::set<std::string> seen;
  for (const auto& label : axis.labels) {
    if (!seen.insert(label).second) {
      throw InputError("", path,
                       fmt::format("two values of '{}' have the label '{}', so their runs would "
                                   "share an id; give the axis \"labels\"",
                                   path_text, label));
    }
  }
  return axis;
}

std::vector<GridAxis> read_grid(const Json& grid, const std::string& path) {
  std::vector<GridAxis> axes;
  if (grid.is_null()) return axes;
  if (grid.is_object()) {
    // {"controller.params.kappa": [0.3, 0.6]}: axes in the order of their paths.
    for (const auto& [key, values] : grid.items()) {
      axes.push_back(
          read_grid_axis(key, values, Json(), member_path(path, key), member_path(path, key)));
    }
    return axes;
  }
  if (!grid.is_array()) {
    throw InputError("", path,
                     "expected an array of axes {\"path\", \"values\", \"labels\"} or an object "
                     "{path: [values]}, got " +
                         json_type_name(grid));
  }
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::string axis_path = element_path(path, k);
    require_object(grid[k], axis_path);
    reject_unknown_keys(grid[k], axis_path, sweep_keys::kGridAxis);
    const std::string text =
        read_string(require_member(grid[k], axis_path, "path"), member_path(axis_path, "path"));
    axes.push_back(read_grid_axis(text, require_member(grid[k], axis_path, "values"),
                                  grid[k].value("labels", Json()), axis_path,
                                  member_path(axis_path, "values")));
  }
  return axes;
}

double draw(const RandomAxis& axis, RandomStream& stream) {
  switch (axis.distribution) {
    case Distribution::kUniform:
      return stream.uniform(axis.first, axis.second);
    case Distribution::kNormal:
      return stream.normal(axis.first, axis.second);
    case Distribution::kLogUniform:
      return stream.log_uniform(axis.first, axis.second);
    case Distribution::kSeed:
      return static_cast<double>(stream.seed31());
  }
  return 0.0;
}

Json drawn_number(const RandomAxis& axis, RandomStream& stream, const Json& base,
                  const std::string& run_id) {
  if (axis.distribution == Distribution::kSeed) return stream.seed31();
  const double x = draw(axis, stream);
  if (axis.application == DrawApplication::kSet) return x;
  if (!base.is_number()) {
    throw InputError("", axis.json_path,
                     fmt::format("run {}: '{}' is {}, so a draw cannot be added to it or scale it",
                                 run_id, axis.path.text(), json_type_name(base)));
  }
  const double b = base.get<double>();
  return axis.application == DrawApplication::kAdd ? b + x : b * x;
}

/// The value an axis sets: one draw, or one per element when the run's value is an array.
Json drawn_value(const RandomAxis& axis, std::uint64_t sample_seed_value, const Json* base,
                 const std::string& run_id) {
  RandomStream stream = RandomStream::for_axis(sample_seed_value, axis.path.text());
  if (base == nullptr) {
    if (axis.application != DrawApplication::kSet) {
      throw InputError("", axis.json_path,
                       fmt::format("run {}: the run has no value at '{}' to add to or scale",
                                   run_id, axis.path.text()));
    }
    return drawn_number(axis, stream, Json(), run_id);
  }
  if (base->is_array()) {
    Json out = Json::array();
    for (const auto& element : *base) out.push_back(drawn_number(axis, stream, element, run_id));
    return out;
  }
  return drawn_number(axis, stream, *base, run_id);
}

std::string sample_suffix(std::size_t sample, std::size_t count) {
  const auto width = std::to_string(count - 1).size();
  return fmt::format("s{:0{}}", sample, width);
}

}  // namespace

double SweepDefinition::run_count_estimate() const {
  // In floating point: 16 axes of 16 values are 1.8e19 runs, more than a size_t holds, and the
  // refusal must name the true size.
  double runs = std::max(1.0, static_cast<double>(sample_count));
  for (const auto& axis : grid) runs *= static_cast<double>(axis.values.size());
  return runs;
}

std::size_t SweepDefinition::point_count() const {
  std::size_t points = 1;
  for (const auto& axis : grid) {
    if (__builtin_mul_overflow(points, axis.values.size(), &points)) {
      return std::numeric_limits<std::size_t>::max();
    }
  }
  return points;
}

std::size_t SweepDefinition::run_count() const {
  std::size_t runs = 0;
  if (__builtin_mul_overflow(point_count(), std::max<std::size_t>(1, sample_count), &runs)) {
    return std::numeric_limits<std::size_t>::max();
  }
  return runs;
}

Json SweepDefinition::summary_json() const {
  Json axes = Json::array();
  for (const auto& axis : grid) {
    axes.push_back({{"path", axis.path.text()}, {"values", axis.values}, {"labels", axis.labels}});
  }
  Json random_axes = Json::array();
  for (const auto& axis : random) {
    Json entry = {{"path", axis.path.text()},
                  {"distribution", name_of(kDistributionNames, axis.distribution)},
                  {"apply", name_of(kDrawApplicationNames, axis.application)}};
    if (axis.distribution == Distribution::kNormal) {
      entry["mean"] = axis.first;
      entry["std"] = axis.second;
    } else if (axis.distribution != Distribution::kSeed) {
      entry["low"] = axis.first;
      entry["high"] = axis.second;
    }
    random_axes.push_back(std::move(entry));
  }
  Json out = {{"id", id},
              {"description", description},
              {"grid", axes},
              {"samples", sample_count},
              {"seed", master_seed},
              {"random", random_axes},
              {"group_by", group_by},
              {"run_count", run_count()}};
  if (!paired_baseline.empty()) {
    out["paired"] = {{"baseline", paired_baseline}, {"metrics", paired_metrics}};
  }
  return out;
}

namespace {

/// "paired": {"baseline": a controller type of the sweep's controller.type axis, "metrics":
/// [metric names]}.
void read_paired(const Json& paired, const std::string& path, SweepDefinition& sweep) {
  require_object(paired, path);
  reject_unknown_keys(paired, path, sweep_keys::kPaired);
  const std::string baseline_path = member_path(path, "baseline");
  sweep.paired_baseline = read_string(require_member(paired, path, "baseline"), baseline_path);
  const auto axis = std::find_if(sweep.grid.begin(), sweep.grid.end(), [](const GridAxis& a) {
    return a.path.text() == "controller.type";
  });
  if (axis == sweep.grid.end()) {
    throw InputError("", baseline_path,
                     "a paired comparison needs the controllers as a grid axis; allowed: a sweep "
                     "with a \"controller.type\" axis");
  }
  if (std::find(axis->values.begin(), axis->values.end(), Json(sweep.paired_baseline)) ==
      axis->values.end()) {
    std::vector<std::string> types;
    for (const auto& value : axis->values) types.push_back(value.dump());
    throw InputError("", baseline_path,
                     fmt::format("'{}' is not a controller of the sweep; allowed: {}",
                                 sweep.paired_baseline, fmt::join(types, ", ")));
  }
  const std::string metrics_path = member_path(path, "metrics");
  const Json& metrics = require_member(paired, path, "metrics");
  if (!metrics.is_array() || metrics.empty()) {
    throw InputError("", metrics_path, "expected a non-empty array of metric names");
  }
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    const std::string name = read_string(metrics[k], element_path(metrics_path, k));
    metric_column(name, element_path(metrics_path, k));  // a declared metric, or InputError
    if (std::find(sweep.paired_metrics.begin(), sweep.paired_metrics.end(), name) !=
        sweep.paired_metrics.end()) {
      throw InputError("", element_path(metrics_path, k),
                       fmt::format("'{}' is named twice; allowed: each metric once (a second "
                                   "row would double the tests the Holm correction adjusts for)",
                                   name));
    }
    sweep.paired_metrics.push_back(name);
  }
}

}  // namespace

RandomAxis read_random_axis(const Json& object, const std::string& path) {
  require_object(object, path);
  reject_unknown_keys(object, path, sweep_keys::kRandomAxis);
  RandomAxis axis;
  axis.json_path = path;
  axis.path = ParameterPath::parse(
      read_string(require_member(object, path, "path"), member_path(path, "path")), path);
  axis.distribution = read_enum(require_member(object, path, "distribution"),
                                member_path(path, "distribution"), kDistributionNames);
  axis.application =
      read_enum(object.value("apply", Json(name_of(kDrawApplicationNames, DrawApplication::kSet))),
                member_path(path, "apply"), kDrawApplicationNames);
  const auto number = [&](const char* key, const Range& range) {
    return read_number(require_member(object, path, key), member_path(path, key), range, key);
  };
  const auto forbid = [&](std::initializer_list<const char*> keys, const char* distribution) {
    for (const char* key : keys) {
      if (object.contains(key)) {
        throw InputError("", member_path(path, key),
                         fmt::format("distribution \"{}\" takes no '{}'", distribution, key));
      }
    }
  };
  switch (axis.distribution) {
    case Distribution::kUniform:
    case Distribution::kLogUniform: {
      const bool log = axis.distribution == Distribution::kLogUniform;
      forbid({"mean", "std"}, log ? "log-uniform" : "uniform");
      axis.first = number("low", log ? Range::greater_than(0.0) : Range::any());
      axis.second = number("high", Range::greater_than(axis.first));
      break;
    }
    case Distribution::kNormal:
      forbid({"low", "high"}, "normal");
      axis.first = number("mean", Range::any());
      axis.second = number("std", Range::greater_than(0.0));
      break;
    case Distribution::kSeed:
      forbid({"low", "high", "mean", "std"}, "seed");
      if (axis.application != DrawApplication::kSet) {
        throw InputError("", member_path(path, "apply"),
                         "a drawn seed can only be set (\"apply\": \"set\")");
      }
      break;
  }
  return axis;
}

SweepDefinition read_sweep_definition(const Json& object, const std::string& path) {
  require_object(object, path);
  reject_unknown_keys(object, path, sweep_keys::kSweep);
  SweepDefinition sweep;
  sweep.json_path = path;
  sweep.id = read_string(require_member(object, path, "id"), member_path(path, "id"));
  require_name(sweep.id, member_path(path, "id"), "sweep id");
  sweep.description =
      read_string(object.value("description", Json("")), member_path(path, "description"));
  sweep.group = read_string(object.value("group", Json(sweep.id)), member_path(path, "group"));
  const std::string run_path = member_path(path, "run");
  sweep.run_template = object.value("run", Json::object());
  require_object(sweep.run_template, run_path);
  if (sweep.run_template.contains("id")) {
    throw InputError("", member_path(run_path, "id"),
                     "a sweep's runs take their ids from the sweep; remove \"id\"");
  }
  sweep.grid = read_grid(object.value("grid", Json()), member_path(path, "grid"));

  const std::string random_path = member_path(path, "random");
  const Json random = object.value("random", Json());
  if (!random.is_null()) {
    require_object(random, random_path);
    reject_unknown_keys(random, random_path, sweep_keys::kRandom);
    // At most 2^53, the largest count a double still holds exactly: the run count is compared
    // with --max-runs in floating point.
    sweep.sample_count = static_cast<std::size_t>(read_integer(
        require_member(random, random_path, "count"), member_path(random_path, "count"),
        Range::closed(1.0, 9007199254740992.0), "count"));
    const Json& seed = require_member(random, random_path, "seed");
    if (!seed.is_number_integer() || seed.is_number_float() ||
        (seed.is_number_integer() && !seed.is_number_unsigned() && seed.get<long long>() < 0)) {
      throw InputError("", member_path(random_path, "seed"),
                       "the master seed must be a whole number >= 0, got " + seed.dump());
    }
    sweep.master_seed = seed.get<std::uint64_t>();
    const std::string axes_path = member_path(random_path, "axes");
    const Json& axes = require_member(random, random_path, "axes");
    if (!axes.is_array() || axes.empty()) {
      throw InputError("", axes_path, "expected a non-empty array of random axes");
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      sweep.random.push_back(read_random_axis(axes[k], element_path(axes_path, k)));
    }
  }
  if (sweep.grid.empty() && sweep.sample_count == 0) {
    throw InputError("", path, "a sweep needs a \"grid\", a \"random\" part, or both");
  }
  // The longest id the sweep composes: "<id>.<label>..." and ".s<sample>".
  std::size_t longest_id = sweep.id.size();
  for (const auto& axis : sweep.grid) {
    std::size_t longest_label = 0;
    for (const auto& label : axis.labels) longest_label = std::max(longest_label, label.size());
    longest_id += 1 + longest_label;
  }
  if (sweep.sample_count > 0) {
    longest_id += 2 + std::to_string(sweep.sample_count - 1).size();
  }
  if (longest_id > kMaxRunIdLength) {
    throw InputError("", member_path(path, "id"),
                     fmt::format("the sweep makes run ids of up to {} bytes, more than the limit "
                                 "of {}; allowed: a shorter sweep id or shorter labels",
                                 longest_id, kMaxRunIdLength));
  }

  const std::string group_path = member_path(path, "group_by");
  const Json group_by = object.value("group_by", Json());
  if (group_by.is_null()) {
    for (const auto& axis : sweep.grid) sweep.group_by.push_back(axis.path.text());
  } else {
    if (!group_by.is_array()) {
      throw InputError("", group_path,
                       "expected an array of parameter paths, got " + json_type_name(group_by));
    }
    for (std::size_t k = 0; k < group_by.size(); ++k) {
      const std::string text = read_string(group_by[k], element_path(group_path, k));
      sweep.group_by.push_back(ParameterPath::parse(text, element_path(group_path, k)).text());
    }
  }
  sweep.timeseries =
      read_boolean(object.value("timeseries", Json(false)), member_path(path, "timeseries"));
  if (object.contains("paired"))
    read_paired(object.at("paired"), member_path(path, "paired"), sweep);
  return sweep;
}

void expand_sweep(const SweepDefinition& sweep, const Json& defaults, const ResolveRun& resolve,
                  const std::function<void(SweepRun&&)>& emit) {
  Json base = defaults;
  base.merge_patch(sweep.run_template);
  const std::size_t points = sweep.point_count();
  std::vector<std::size_t> digit(sweep.grid.size(), 0);
  for (std::size_t point = 0; point < points; ++point) {
    // Mixed-radix digits of the point, the last axis fastest.
    std::size_t rest = point;
    for (std::size_t a = sweep.grid.size(); a-- > 0;) {
      digit[a] = rest % sweep.grid[a].values.size();
      rest /= sweep.grid[a].values.size();
    }
    Json run = base;
    std::string id = sweep.id;
    Json labels = Json::object();
    for (std::size_t a = 0; a < sweep.grid.size(); ++a) {
      const GridAxis& axis = sweep.grid[a];
      axis.path.assign(run, axis.values[digit[a]], Json(), axis.json_path);
      id += "." + axis.labels[digit[a]];
      labels[axis.path.text()] = axis.labels[digit[a]];
    }
    run["id"] = id;
    // What the report keeps of how the sweep made the run.
    const auto made = [&](Json sample, Json seed, Json values) {
      return Json{{"id", sweep.id},
                  {"point", labels},
                  {"sample", std::move(sample)},
                  {"seed", std::move(seed)},
                  {"values", std::move(values)}};
    };
    if (sweep.sample_count == 0) {
      emit({id, std::move(run), made(nullptr, nullptr, Json::object())});
      continue;
    }
    // The values random axes add to or scale are those of the point's run with defaults filled.
    const Json resolved = resolve(run);
    for (std::size_t s = 0; s < sweep.sample_count; ++s) {
      const std::string run_id = id + "." + sample_suffix(s, sweep.sample_count);
      const std::uint64_t seed = sample_seed(sweep.master_seed, s);
      Json sample_run = run;
      sample_run["id"] = run_id;
      Json values = Json::object();
      for (const RandomAxis& axis : sweep.random) {
        Json value = drawn_value(axis, seed, axis.path.find(resolved), run_id);
        values[axis.path.text()] = value;
        axis.path.assign(sample_run, std::move(value), resolved, axis.json_path);
      }
      emit({run_id, std::move(sample_run), made(s, seed, std::move(values))});
    }
  }
}

}  // namespace ctrlbench
