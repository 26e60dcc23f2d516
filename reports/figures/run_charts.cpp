#include "reports/figures/run_charts.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "reports/figures/min_max_envelope.hpp"
#include "reports/run_time_series.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// One quantity drawn per joint: the CSV's column prefix and how it is named.
struct Quantity {
  std::string_view prefix;
  const char* name;
  const char* unit;  ///< "" for none
  bool error;        ///< a tracking error: settling bands and declared bounds
  bool offers_log;   ///< it converges to 0, so log10 |y| shows how
};

constexpr Quantity kQuantities[] = {{"e", "tracking error", "rad", true, true},
                                    {"z", "virtual error", "", false, true},
                                    {"s", "sliding variable", "", false, true},
                                    {"u", "applied torque", "N m", false, false}};

const Quantity& quantity_of(std::string_view prefix) {
  for (const Quantity& quantity : kQuantities) {
    if (quantity.prefix == prefix) return quantity;
  }
  throw std::logic_error(fmt::format("no run chart of CSV columns {}1, {}2, ...", prefix, prefix));
}

/// A run whose CSV was read: the envelope of each column drawn, on the group's bucket grid (the
/// samples themselves are dropped as soon as the envelope is taken: one CSV in memory at a time).
struct LoadedRun {
  const Json* entry;
  std::map<std::string, std::vector<double>> envelopes;
  std::map<std::string, std::size_t> joints;  ///< per quantity prefix
};

/// "z1", "" -> "z1"; "e1", "rad" -> "e1 [rad]".
std::string unit_suffixed(const std::string& name, const char* unit) {
  return *unit == '\0' ? name : fmt::format("{} [{}]", name, unit);
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " and " : ", ";
    out += parts[i];
  }
  return out;
}

/// The settling bands of the group's runs, the first first, and their declared bounds [s].
std::pair<std::vector<double>, std::vector<double>> bands_and_bounds(
    const std::vector<const Json*>& runs) {
  std::vector<double> bands;
  std::set<double> bounds;
  for (const auto& run : runs) {
    const Json& metrics = run->at("metrics");
    if (!metrics.is_object()) continue;
    for (const auto& settling : metrics.value("settling_time", Json::array())) {
      const double band = settling.at("band").get<double>();
      if (std::find(bands.begin(), bands.end(), band) == bands.end()) bands.push_back(band);
    }
    const Json& check = metrics.value("bound_check", Json());
    if (check.is_object() && check.value("declared_bound", Json()).is_number()) {
      bounds.insert(check.at("declared_bound").get<double>());
    }
  }
  return {bands, {bounds.begin(), bounds.end()}};
}

/// The largest torque limit of a joint over the group's runs, when every run has one.
std::optional<double> torque_limit(const std::vector<const Json*>& runs, std::size_t joint) {
  std::optional<double> limit;
  for (const Json* run : runs) {
    const Json& actuator = run->value("actuator", Json());
    const Json& limits = actuator.is_object() ? actuator.value("torque_limit", Json()) : Json();
    if (!limits.is_array() || joint >= limits.size() || !limits[joint].is_number()) return {};
    limit = std::max(limit.value_or(0.0), limits[joint].get<double>());
  }
  return limit;
}

}  // namespace

std::vector<RunGroup> group_runs(const Json& report) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Json*>> groups;
  std::map<std::string, bool> named;
  for (const auto& run : report.at("runs")) {
    if (run.contains("sweep")) continue;
    const Json& group = run.value("group", Json());
    std::string key;
    if (group.is_string() && !group.get<std::string>().empty()) {
      key = "group:" + group.get<std::string>();
    } else {
      Json scenario = Json::object();
      for (const char* member : {"plant", "reference", "disturbance", "initial_state"}) {
        scenario[member] = run.value(member, Json());
      }
      key = "scenario:" + scenario.dump();
    }
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&run);
  }
  std::vector<RunGroup> out;
  std::size_t index = 0;
  for (const auto& key : order) {
    ++index;
    const auto& members = groups.at(key);
    std::string name;
    if (key.rfind("group:", 0) == 0) {
      name = key.substr(6);
    } else if (members.size() == 1) {
      name = members.front()->at("id").get<std::string>();
    } else {
      name = fmt::format("scenario-{}", index);
    }
    out.push_back({name, members});
  }
  return out;
}

GroupCharts group_charts(const RunGroup& group, const std::filesystem::path& report_directory,
                         std::size_t buckets, const std::vector<std::string>& quantities) {
  std::vector<const Quantity*> drawn;
  for (const auto& prefix : quantities) drawn.push_back(&quantity_of(prefix));
  GroupCharts out;
  // The span: from 0 to the longest horizon, so that each run's envelope is taken on the same
  // grid as it is read (a run that diverged early has no samples in the later buckets).
  double end = 0.0;
  for (const Json* run : group.runs) {
    const Json& horizon = run->value("horizon", Json());
    if (horizon.is_number()) end = std::max(end, horizon.get<double>());
  }
  if (!(end > 0.0)) return out;
  std::vector<LoadedRun> runs;
  std::vector<double> grid;
  for (const Json* run : group.runs) {
    const Json& file = run->value("timeseries", Json());
    if (!file.is_string()) continue;
    RunTimeSeries series;
    try {
      series = read_run_time_series(report_directory, file.get<std::string>());
    } catch (const InputError& e) {
      out.problems.push_back(fmt::format("run {}: {}", run->at("id").get<std::string>(), e.what()));
      continue;
    }
    LoadedRun loaded{run, {}, {}};
    for (const Quantity* quantity : drawn) {
      const std::size_t joints = series.joint_count(std::string(quantity->prefix));
      loaded.joints[std::string(quantity->prefix)] = joints;
      for (std::size_t j = 0; j < joints; ++j) {
        const std::string column = fmt::format("{}{}", quantity->prefix, j + 1);
        Envelope envelope =
            min_max_envelope({{series.column("t"), series.column(column)}}, 0.0, end, buckets);
        loaded.envelopes[column] = std::move(envelope.values.front());
        if (grid.empty()) grid = std::move(envelope.x);
      }
    }
    runs.push_back(std::move(loaded));
  }
  if (runs.empty() || grid.empty()) return out;
  std::vector<const Json*> entries;
  std::vector<std::string> ids;
  for (const auto& run : runs) {
    entries.push_back(run.entry);
    ids.push_back(run.entry->at("id").get<std::string>());
  }
  const auto [bands, bounds] = bands_and_bounds(entries);

  for (const Quantity* drawn_quantity : drawn) {
    const Quantity& quantity = *drawn_quantity;
    std::size_t joints = 0;
    for (const auto& run : runs) {
      joints = std::max(joints, run.joints.at(std::string(quantity.prefix)));
    }
    for (std::size_t j = 0; j < joints; ++j) {
      const std::string column = fmt::format("{}{}", quantity.prefix, j + 1);
      Chart chart;
      chart.title = fmt::format("{}: {} {}", group.name, quantity.name, column);
      chart.x_label = "t [s]";
      chart.y_label = unit_suffixed(column, quantity.unit);
      chart.offers_log = quantity.offers_log;
      chart.x = grid;
      for (auto& run : runs) {
        const auto found = run.envelopes.find(column);
        if (found == run.envelopes.end()) continue;
        chart.series.push_back({run.entry->at("id").get<std::string>(),
                                run.entry->at("controller").value("type", ""),
                                std::move(found->second)});
      }
      std::vector<std::string> lines;
      if (quantity.error) {
        for (const double band : bands) {
          chart.guides.push_back(
              {ChartGuide::Axis::kY, band, "band " + axis_tick_text(band), true});
          lines.push_back("the settling band +-" + axis_tick_text(band));
        }
        for (const double bound : bounds) {
          chart.guides.push_back({ChartGuide::Axis::kX, bound,
                                  fmt::format("declared bound {} s", axis_tick_text(bound))});
          lines.push_back(fmt::format("the declared bound {} s", axis_tick_text(bound)));
        }
      } else if (const auto limit = torque_limit(entries, j)) {
        chart.guides.push_back({ChartGuide::Axis::kY, *limit,
                                fmt::format("limit {} N m", axis_tick_text(*limit)), true});
        lines.push_back(fmt::format("the torque limit +-{} N m", axis_tick_text(*limit)));
      }
      chart.alt =
          fmt::format("{} {} against time t [s] of run{} {}{}", quantity.name,
                      unit_suffixed(column, quantity.unit), chart.series.size() == 1 ? "" : "s",
                      joined(ids), lines.empty() ? "" : "; dashed: " + joined(lines));
      out.captions.push_back(
          fmt::format("Group {}: {} of joint {} ({} min/max buckets over 0 to {} s, so every peak "
                      "shows).",
                      group.name, quantity.name, j + 1, buckets, axis_tick_text(end)));
      out.charts.push_back(std::move(chart));
      out.quantities.emplace_back(quantity.prefix);
    }
  }
  return out;
}

}  // namespace ctrlbench
