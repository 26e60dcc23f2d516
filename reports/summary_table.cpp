#include "reports/summary_table.hpp"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/params/range.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

// The run table reads the entries of records that core/report/report_shape.hpp checked: members
// may be absent or null, so every value is looked up, never assumed.

std::string seconds_or_unsettled(const Json& value) {
  return value.is_number() ? fmt::format("{:.3f}", value.get<double>()) : std::string("unsettled");
}

/// metrics[key][field], or null.
Json field_of(const Json& metrics, const char* key, const char* field) {
  const auto found = metrics.find(key);
  if (found == metrics.end() || !found->is_object()) return nullptr;
  return found->value(field, Json());
}

std::string number_text(const Json& value, const char* format) {
  return value.is_number() ? fmt::format(fmt::runtime(format), value.get<double>())
                           : std::string("-");
}

std::string max_of(const Json& per_joint) {
  if (!per_joint.is_array() || per_joint.empty()) return "-";
  double worst = 0.0;
  for (const auto& v : per_joint) {
    if (!v.is_number()) return "-";
    worst = std::max(worst, v.get<double>());
  }
  return fmt::format("{:.3e}", worst);
}

/// The settling entries of a run's metrics (an empty array when it has none).
Json settling_entries(const Json& metrics) {
  const Json entries = metrics.value("settling_time", Json::array());
  return entries.is_array() ? entries : Json::array();
}

/// Fixed-width columns: the first `left_aligned` columns flush left, the others right.
void print_text_table(const std::vector<std::string>& header,
                      std::vector<std::vector<std::string>> rows, std::size_t left_aligned,
                      std::ostream& out) {
  // Ids and labels come from files: control characters are shown escaped, never sent.
  for (auto& row : rows) {
    for (auto& cell : row) cell = printable(cell);
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t c = 0; c < header.size(); ++c) {
    width[c] = header[c].size();
    for (const auto& row : rows) width[c] = std::max(width[c], row[c].size());
  }
  const auto print_row = [&](const std::vector<std::string>& cells) {
    std::string line;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      line += c < left_aligned ? fmt::format("{:<{}}", cells[c], width[c])
                               : fmt::format("{:>{}}", cells[c], width[c]);
      if (c + 1 < cells.size()) line += "  ";
    }
    fmt::print(out, "{}\n", line);
  };
  print_row(header);
  std::size_t total = 0;
  for (auto w : width) total += w + 2;
  fmt::print(out, "{}\n", std::string(total - 2, '-'));
  for (const auto& row : rows) print_row(row);
}

}  // namespace

void print_summary_table(const Json& report, std::ostream& out) {
  // A sweep's runs are summed up by print_aggregate_table.
  std::vector<Json> runs;
  for (const auto& run : report.at("runs")) {
    if (!run.contains("sweep")) runs.push_back(run);
  }
  if (runs.empty()) return;
  std::vector<double> bands;
  for (const auto& run : runs) {
    if (!run.at("metrics").is_object()) continue;
    for (const auto& entry : settling_entries(run.at("metrics"))) {
      bands.push_back(entry.at("band").get<double>());
    }
    break;
  }

  std::vector<std::string> header{"run", "status"};
  for (double band : bands) header.push_back(fmt::format("Ts@{:g} [s]", band));
  header.insert(header.end(),
                {"steady RMS e, worst joint [rad]", "peak |u| [N m]", "energy [N^2 m^2 s]"});

  std::vector<std::vector<std::string>> rows;
  for (const auto& run : runs) {
    std::vector<std::string> row{run.at("id").get<std::string>(),
                                 run.at("status").get<std::string>()};
    const Json& m = run.at("metrics");
    if (m.is_null()) {
      for (std::size_t i = 0; i < bands.size() + 3; ++i) row.push_back("-");
      for (const char* stop : {"diverged", "timeout"}) {
        const Json time = run.contains(stop) && run.at(stop).is_object()
                              ? run.at(stop).value("time", Json())
                              : Json();
        if (time.is_number()) {
          row.back() = fmt::format("{} at t = {:.4g} s", stop, time.get<double>());
        }
      }
    } else {
      // A run may list other bands than the first: each column shows the band it names.
      const Json entries = settling_entries(m);
      for (const double band : bands) {
        const auto entry = std::find_if(entries.begin(), entries.end(),
                                        [&](const Json& e) { return e.at("band") == band; });
        row.push_back(entry == entries.end() ? std::string("-")
                                             : seconds_or_unsettled(entry->at("max")));
      }
      row.push_back(max_of(field_of(m, "rms_error_steady", "per_joint")));
      row.push_back(number_text(field_of(m, "peak_torque", "max"), "{:.2f}"));
      row.push_back(number_text(field_of(m, "torque_energy", "total"), "{:.1f}"));
    }
    rows.push_back(std::move(row));
  }

  print_text_table(header, rows, 2, out);
}

void print_aggregate_table(const Json& report, std::ostream& out) {
  if (!report.contains("aggregates")) return;
  const auto cell = [](const Json& statistics, const char* key, const char* format) {
    const Json& v = statistics.at(key);
    return v.is_null() ? std::string("-") : fmt::format(fmt::runtime(format), v.get<double>());
  };
  for (const auto& grouping : report.at("aggregates")) {
    const auto& groups = grouping.at("groups");
    if (groups.empty()) continue;
    std::string by;
    for (const auto& path : grouping.at("by"))
      by += (by.empty() ? "" : ", ") + path.get<std::string>();
    fmt::print(out,
               "\nsweep {} by {}: median / p95 / max over the runs that finished "
               "(Ts over those that settled)\n",
               printable(grouping.at("sweep").get<std::string>()),
               by.empty() ? "nothing (all runs)" : printable(by));
    // The first settling band the sweep's runs list, and the error and effort columns of the
    // run table.
    std::string ts_name;
    for (const auto& run : report.at("runs")) {
      if (!run.contains("sweep") || run.at("sweep").at("id") != grouping.at("sweep")) continue;
      const Json& metrics = run.at("metrics");
      if (!metrics.is_object() || settling_entries(metrics).empty()) continue;
      const std::string name =
          "settling_time@" + format_number(settling_entries(metrics)[0].at("band").get<double>());
      if (groups.front().at("metrics").contains(name)) ts_name = name;
      break;
    }
    std::vector<std::string> header{"group", "runs", "stopped"};
    if (!ts_name.empty()) {
      header.insert(header.end(), {"settled", "Ts@" + ts_name.substr(14) + " [s]"});
    }
    header.insert(header.end(), {"steady RMS e [rad]", "peak |u| [N m]", "worst peak |u| run"});
    std::vector<std::vector<std::string>> rows;
    for (const auto& group : groups) {
      const Json& m = group.at("metrics");
      std::vector<std::string> row{
          group.at("label").get<std::string>(),
          fmt::format("{}", group.at("runs").get<long long>()),
          fmt::format("{}", group.at("diverged").get<long long>() + group.value("timeouts", 0LL) +
                                group.at("errors").get<long long>())};
      const auto triple = [&](const Json& s, const char* format) {
        return cell(s, "median", format) + " / " + cell(s, "p95", format) + " / " +
               cell(s, "max", format);
      };
      if (!ts_name.empty()) {
        const Json& ts = m.at(ts_name);
        const auto settled = ts.at("settled").get<long long>();
        const auto finished = group.at("finished").get<long long>();
        row.push_back(fmt::format("{}/{}", settled, finished));
        // A group with a run that never settled has no worst settling time: say so.
        row.push_back(settled < finished ? cell(ts, "median", "{:.3f}") + " / " +
                                               cell(ts, "p95", "{:.3f}") + " / unsettled"
                                         : triple(ts, "{:.3f}"));
      }
      row.push_back(triple(m.at("rms_error_steady"), "{:.2e}"));
      row.push_back(triple(m.at("peak_torque"), "{:.1f}"));
      const Json& worst = m.at("peak_torque").at("worst");
      row.push_back(worst.is_null() ? "-" : worst.at("run").get<std::string>());
      rows.push_back(std::move(row));
    }
    print_text_table(header, rows, 1, out);
  }
}

void print_bound_summary(const Json& report, std::ostream& out) {
  if (!report.contains("bound_summary")) return;
  std::vector<std::vector<std::string>> rows;
  for (const auto& [controller, entry] : report.at("bound_summary").items()) {
    if (entry.at("declared_bound").is_null()) continue;
    const Json& worst = entry.at("worst_ratio");
    rows.push_back({controller, entry.at("bound_kind").get<std::string>(),
                    fmt::format("{:.3f}", entry.at("declared_bound").get<double>()),
                    fmt::format("{}", entry.at("runs").get<int>()),
                    fmt::format("{}", entry.at("violations").get<int>()),
                    fmt::format("{}", entry.at("unsettled").get<int>()),
                    fmt::format("{}", entry.value("undecided", 0)),
                    worst.is_null() ? std::string("-") : fmt::format("{:.3f}", worst.get<double>()),
                    entry.at("worst_run").is_null() ? std::string("-")
                                                    : entry.at("worst_run").get<std::string>()});
  }
  if (rows.empty()) return;
  fmt::print(out, "\nsettling (first band) against the declared bound:\n");
  print_text_table({"controller", "bound", "bound [s]", "runs", "violations", "unsettled",
                    "undecided", "worst ratio", "worst run"},
                   rows, 2, out);
  for (const auto& [controller, entry] : report.at("bound_summary").items()) {
    const int undecided = entry.value("undecided", 0);
    if (undecided == 0) continue;
    fmt::print(out,
               "warning: {} run{} of {} had not settled when {} horizon ended, before the declared "
               "bound of {} s: undecided, neither respected nor a violation (a horizon of at "
               "least the bound decides)\n",
               undecided, undecided == 1 ? "" : "s", controller, undecided == 1 ? "its" : "their",
               entry.at("declared_bound").get<double>());
  }
}

}  // namespace ctrlbench
