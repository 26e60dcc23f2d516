#include "reports/summary_table.hpp"

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/metrics/metric_columns.hpp"
#include "core/params/range.hpp"
#include "core/support/printable_text.hpp"
#include "reports/comparison_table.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

// The run table reads the entries of records that core/report/report_shape.hpp checked: members
// may be absent or null, so every value is read through its column (core/metrics/), never
// assumed.

/// The columns the tables show by default (core/metrics/metric_declarations.cpp, each with
/// shown_by_default), the settling time apart: its bands come from the runs.
std::vector<MetricColumn> default_columns_but_settling() {
  std::vector<MetricColumn> columns;
  for (const auto& name : default_metric_column_names()) {
    MetricColumn column = metric_column(name, "metrics");
    if (!column.is_settling_time) columns.push_back(std::move(column));
  }
  return columns;
}

std::string titled(const MetricColumn& column, const std::string& what = "") {
  std::string title = column.label + what;
  if (!column.unit.empty()) title += " [" + column.unit + "]";
  return title;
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
  // A settling-time column per band of the first run that has metrics, then the other default
  // columns.
  std::vector<MetricColumn> columns;
  for (const auto& run : runs) {
    if (!run.at("metrics").is_object()) continue;
    for (const auto& entry : settling_entries(run.at("metrics"))) {
      columns.push_back(metric_column(
          "settling_time@" + format_number(entry.at("band").get<double>()), "metrics"));
    }
    break;
  }
  for (auto& column : default_columns_but_settling()) columns.push_back(std::move(column));

  std::vector<std::string> header{"run", "status"};
  for (const auto& column : columns) header.push_back(titled(column));

  std::vector<std::vector<std::string>> rows;
  for (const auto& run : runs) {
    std::vector<std::string> row{run.at("id").get<std::string>(),
                                 run.at("status").get<std::string>()};
    const Json& metrics = run.at("metrics");
    // A run may list other bands than the first: each column shows the band it names.
    for (const auto& column : columns) row.push_back(metric_value_text(column.read(metrics)));
    if (metrics.is_null()) {
      for (const char* stop : {"diverged", "timeout"}) {
        const Json time = run.contains(stop) && run.at(stop).is_object()
                              ? run.at(stop).value("time", Json())
                              : Json();
        if (time.is_number()) {
          row.back() = fmt::format("{} at t = {:.4g} s", stop, time.get<double>());
        }
      }
    }
    rows.push_back(std::move(row));
  }

  print_text_table(header, rows, 2, out);
}

void print_aggregate_table(const Json& report, std::ostream& out) {
  if (!report.contains("aggregates")) return;
  const auto cell = [](const Json& statistics, const char* key) {
    const Json& v = statistics.at(key);
    return v.is_null() ? std::string("-") : round_for_table(v.get<double>());
  };
  const auto triple = [&](const Json& s) {
    return cell(s, "median") + " / " + cell(s, "p95") + " / " + cell(s, "max");
  };
  for (const auto& grouping : report.at("aggregates")) {
    const auto& groups = grouping.at("groups");
    if (groups.empty()) continue;
    std::string by;
    for (const auto& path : grouping.at("by"))
      by += (by.empty() ? "" : ", ") + path.get<std::string>();
    fmt::print(out,
               "\nsweep {} by {}: median / p95 / max over the runs that finished "
               "(Ts over those that settled), and the run of the max\n",
               printable(grouping.at("sweep").get<std::string>()),
               by.empty() ? "nothing (all runs)" : printable(by));
    // The first settling band the sweep's runs list, then the other default columns that the
    // sweep aggregated.
    const Json& aggregated = groups.front().at("metrics");
    std::optional<MetricColumn> settling;
    for (const auto& run : report.at("runs")) {
      if (!run.contains("sweep") || run.at("sweep").at("id") != grouping.at("sweep")) continue;
      const Json& metrics = run.at("metrics");
      if (!metrics.is_object() || settling_entries(metrics).empty()) continue;
      const std::string name =
          "settling_time@" + format_number(settling_entries(metrics)[0].at("band").get<double>());
      if (aggregated.contains(name)) settling = metric_column(name, "metrics");
      break;
    }
    std::vector<MetricColumn> columns;
    for (auto& column : default_columns_but_settling()) {
      if (aggregated.contains(column.name)) columns.push_back(std::move(column));
    }
    std::vector<std::string> header{"group", "runs", "stopped"};
    if (settling) header.insert(header.end(), {"settled", titled(*settling)});
    for (const auto& column : columns) header.push_back(titled(column));
    std::vector<std::vector<std::string>> rows;
    for (const auto& group : groups) {
      const Json& m = group.at("metrics");
      std::vector<std::string> row{
          group.at("label").get<std::string>(),
          fmt::format("{}", group.at("runs").get<long long>()),
          fmt::format("{}", group.at("diverged").get<long long>() + group.value("timeouts", 0LL) +
                                group.at("errors").get<long long>())};
      if (settling) {
        const Json& ts = m.at(settling->name);
        const auto settled = ts.at("settled").get<long long>();
        const auto finished = group.at("finished").get<long long>();
        row.push_back(fmt::format("{}/{}", settled, finished));
        // A group with a run that never settled has no worst settling time: say so.
        row.push_back(settled < finished
                          ? cell(ts, "median") + " / " + cell(ts, "p95") + " / unsettled"
                          : triple(ts));
      }
      for (const auto& column : columns) {
        const Json& statistics = m.at(column.name);
        const Json& worst = statistics.at("worst");
        row.push_back(triple(statistics) +
                      (worst.is_null() ? std::string()
                                       : fmt::format(" ({})", worst.at("run").get<std::string>())));
      }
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
