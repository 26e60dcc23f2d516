#include "reports/web/web_page.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/metrics/metric_columns.hpp"
#include "reports/bound_summary_table.hpp"
#include "reports/comparison_table.hpp"
#include "reports/figures/bound_check_figure.hpp"
#include "reports/figures/price_of_bound_figure.hpp"
#include "reports/figures/run_charts.hpp"
#include "reports/paired_comparison_table.hpp"
#include "reports/table_formats.hpp"
#include "reports/timing_table.hpp"
#include "reports/web/html_document.hpp"
#include "reports/web/key_value_table.hpp"
#include "reports/web/sweep_figures.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

std::string controller_of(const Json& run) { return run.at("controller").value("type", ""); }

/// The attributes page.js filters by, for an element that belongs to a run.
std::string run_attributes(const Json& run, const std::string& group) {
  return fmt::format(" data-controller=\"{}\" data-group=\"{}\"", html_escape(controller_of(run)),
                     html_escape(group));
}

/// The report with the runs that are not in a sweep: a sweep's thousands of runs are shown by
/// their aggregates and distributions, and stay in report.json.
Json without_sweep_runs(const Json& report) {
  Json out = report;
  out["runs"] = Json::array();
  for (const auto& run : report.at("runs")) {
    if (!run.contains("sweep")) out["runs"].push_back(run);
  }
  return out;
}

/// The group of each run that is not in a sweep, by run id.
using GroupOfRun = std::map<std::string, std::string>;

GroupOfRun group_of_runs(const std::vector<RunGroup>& groups) {
  GroupOfRun out;
  for (const auto& group : groups) {
    for (const Json* run : group.runs) out[run->at("id").get<std::string>()] = group.name;
  }
  return out;
}

/// The page under construction: its body and its sidebar.
struct PageParts {
  std::string body;
  std::vector<NavLink> nav;

  void section(const std::string& id, const std::string& title) {
    body += fmt::format("<h2 id=\"{}\">{}</h2>\n", id, html_escape(title));
    nav.push_back({title, id, {}});
  }
  void subsection(const std::string& id, const std::string& title) {
    body += fmt::format("<h3 id=\"{}\">{}</h3>\n", id, html_escape(title));
    nav.back().children.push_back({title, id, {}});
  }
};

/// Each sweep that names a "paired" baseline: its controllers against it, case by case
/// (core/analysis/paired_comparison.hpp), with the default options of `ctrlbench compare`.
void paired_tables(const Json& report, PageParts& page) {
  for (const auto& sweep : report.value("sweeps", Json::array())) {
    if (!sweep.contains("paired")) continue;
    const std::string id = sweep.at("id").get<std::string>();
    Json runs = Json::array();
    for (const auto& run : report.at("runs")) {
      if (run.contains("sweep") && run.at("sweep").value("id", std::string()) == id) {
        runs.push_back(run);
      }
    }
    PairedComparisonOptions options;
    options.baseline = sweep.at("paired").at("baseline").get<std::string>();
    for (const auto& metric : sweep.at("paired").at("metrics")) {
      options.metrics.push_back(metric_column(metric.get<std::string>(), "paired.metrics"));
    }
    page.subsection(element_id("paired-", id),
                    fmt::format("Sweep {}: paired against {}", id, options.baseline));
    page.body += fmt::format(
        "<p>Every controller met the same random cases; each row compares it with {} case by "
        "case (<code>ctrlbench compare</code>). The method is under the table.</p>\n",
        html_escape(options.baseline));
    page.body += render_table(
        paired_comparison_table(paired_comparisons({{"runs", runs}}, options), options),
        TableFormat::kHtml);
  }
}

void comparison_tables(const Json& report, const GroupOfRun& group_of, PageParts& page) {
  const auto metrics = parse_metric_columns(default_metric_list(), "metrics");
  std::set<std::string> controllers;
  for (const auto& run : report.at("runs")) controllers.insert(controller_of(run));
  page.section("tables", "Comparison");
  if (report.contains("aggregates")) {
    page.subsection("table-groups", "Sweeps: by group");
    page.body += render_table(build_comparison_table(report, metrics, TableRows::kGroups),
                              TableFormat::kHtml);
  }
  if (controllers.size() > 1) {
    page.subsection("table-controllers", "By controller");
    const ComparisonTable table = build_comparison_table(report, metrics, TableRows::kControllers);
    std::vector<std::string> attributes;
    for (const auto& row : table.rows) {
      attributes.push_back(fmt::format(" data-controller=\"{}\"", html_escape(row.front().text)));
    }
    page.body += html_table(table, attributes);
  }
  paired_tables(report, page);
  if (const ComparisonTable timing = build_timing_table(report); !timing.rows.empty()) {
    page.subsection("table-timing", "Update timing");
    page.body += render_table(timing, TableFormat::kHtml);
  }
  const Json listed = without_sweep_runs(report);
  if (!listed.at("runs").empty()) {
    page.subsection("table-runs", "By run");
    std::vector<std::string> attributes;
    for (const auto& run : listed.at("runs")) {
      attributes.push_back(run_attributes(run, group_of.at(run.at("id").get<std::string>())));
    }
    page.body += html_table(build_comparison_table(listed, metrics, TableRows::kRuns), attributes);
  }
}

void bound_section(const Json& report, PageParts& page) {
  const ComparisonTable table = bound_summary_table(report);
  if (table.rows.empty()) return;
  page.section("bound", "Settling against the declared bound");
  std::vector<std::string> attributes;
  for (const auto& row : table.rows) {
    attributes.push_back(fmt::format(" data-controller=\"{}\"", html_escape(row.front().text)));
  }
  page.body += html_table(table, attributes);
  if (const auto figure = bound_check_figure(report)) {
    page.body += chart_figure(figure->chart, figure->caption);
  }
  if (const auto figure = price_of_bound_figure(report)) {
    page.body += "<div class=\"charts\">\n" + chart_figure(figure->settling, figure->caption) +
                 chart_figure(figure->torque, figure->caption) + "</div>\n";
  }
}

/// The buckets per series that keep all charts of `groups` within `options.chart_values`:
/// each run of a group draws e_j and u_j per joint (its initial state's q has one per joint).
std::size_t buckets_for(const std::vector<RunGroup>& groups, const WebPageOptions& options) {
  std::size_t series = 0;
  for (const auto& group : groups) {
    for (const Json* run : group.runs) {
      const Json& q = run->value("initial_state", Json::object()).value("q", Json::array());
      if (run->value("timeseries", Json()).is_string())
        series += 2 * std::max<std::size_t>(1, q.size());
    }
  }
  if (series == 0) return options.buckets;
  return std::clamp(options.chart_values / (2 * series), options.min_buckets, options.buckets);
}

void time_series_section(std::vector<RunGroup> groups, const std::filesystem::path& directory,
                         const WebPageOptions& options, PageParts& page,
                         std::vector<std::string>& warnings) {
  const std::size_t all_groups = groups.size();
  if (groups.size() > options.chart_groups) groups.resize(options.chart_groups);
  const std::size_t buckets = buckets_for(groups, options);
  bool any = false;
  for (const auto& group : groups) {
    const GroupCharts charts = group_charts(group, directory, buckets, {"e", "u"});
    for (const auto& problem : charts.problems) warnings.push_back(problem);
    if (charts.charts.empty() && charts.problems.empty()) continue;
    if (!any) {
      page.section("figures", "Time series");
      page.body +=
          "<p class=\"note\">Per group of runs. Drag to zoom, shift + drag to pan, the wheel "
          "zooms too, a double click resets; click a run in a legend to hide it; the log button "
          "shows |e| on a log scale. Dashed: the settling bands and the declared bounds (or the "
          "torque limit). <code>ctrlbench plot</code> draws the same for a paper (PNG, "
          "SVG).</p>\n";
      if (all_groups > groups.size()) {
        page.body += fmt::format(
            "<p class=\"note\">The first {} of {} groups: the page draws at most {}; "
            "<code>ctrlbench plot</code> draws every group, and each run's CSV has every "
            "sample.</p>\n",
            groups.size(), all_groups, options.chart_groups);
      }
      any = true;
    }
    const std::string id = element_id("figures-", group.name);
    page.body +=
        fmt::format("<section id=\"{}\" data-group=\"{}\">\n", id, html_escape(group.name));
    page.subsection(id + "-title", "Group " + group.name);
    for (const auto& problem : charts.problems) {
      page.body += fmt::format("<p class=\"note\">No time series: {}</p>\n", html_escape(problem));
    }
    page.body += "<div class=\"charts\">\n";
    for (std::size_t c = 0; c < charts.charts.size(); ++c) {
      page.body += chart_figure(charts.charts[c], charts.captions[c]);
    }
    page.body += "</div>\n</section>\n";
  }
}

void sweep_section(const Json& report, PageParts& page) {
  if (!report.contains("aggregates") || report.at("aggregates").empty()) return;
  page.section("distributions", "Sweeps: distributions");
  const RunsById runs = runs_by_id(report);
  const auto metrics = parse_metric_columns(default_metric_list(), "metrics");
  for (const auto& grouping : report.at("aggregates")) {
    std::string by;
    for (const auto& path : grouping.at("by")) {
      if (!by.empty()) by += ", ";
      by += path.get<std::string>();
    }
    const std::string sweep = grouping.at("sweep").get<std::string>();
    const std::string id = element_id("distribution-", sweep + "-" + by);
    page.subsection(id, fmt::format("Sweep {} by {}", sweep, by));
    page.body += fmt::format("<p class=\"note\">{} groups; every run of the sweep is in one.</p>\n",
                             grouping.at("groups").size());
    page.body += sweep_distribution_figures(grouping, runs, metrics, id);
  }
}

void run_sections(const Json& report, const GroupOfRun& group_of, PageParts& page) {
  bool any = false;
  for (const auto& run : report.at("runs")) {
    if (run.contains("sweep")) continue;  // in report.json; `--only ID` replays one with its CSV
    if (!any) page.section("runs", "Runs");
    any = true;
    const std::string id = run.at("id").get<std::string>();
    const std::string status = run.at("status").get<std::string>();
    const std::string anchor = element_id("run-", id);
    page.nav.back().children.push_back({id, anchor, {}});
    page.body += fmt::format("<section id=\"{}\"{}><h3>{} <span class=\"{}\">{}</span></h3>\n",
                             anchor, run_attributes(run, group_of.at(id)), html_escape(id),
                             html_escape(status), html_escape(status));
    if (run.contains("diverged") && !run.at("diverged").is_null()) {
      page.body += fmt::format("<p>diverged at t = {} s: {}</p>\n",
                               run.at("diverged").value("time", Json()).dump(),
                               html_escape(run.at("diverged").value("reason", "")));
    }
    if (run.contains("error") && run.at("error").is_string()) {
      page.body += fmt::format("<p class=\"error\">{}</p>\n",
                               html_escape(run.at("error").get<std::string>()));
    }
    if (!run.at("metrics").is_null()) {
      page.body += "<details open><summary>metrics</summary>\n" +
                   key_value_table(run.at("metrics")) + "</details>\n";
    }
    Json resolved = run;
    resolved.erase("metrics");
    resolved.erase("statistics");
    page.body += "<details><summary>resolved parameters</summary>\n" + key_value_table(resolved) +
                 "</details>\n</section>\n";
  }
}

}  // namespace

WebPage render_web_page(const Json& report, const std::filesystem::path& report_directory,
                        const WebPageOptions& options) {
  const Json& suite = report.value("suite", Json::object());
  const std::string name = suite.value("name", "ctrlbench report");
  WebPage page;
  PageParts parts;
  parts.body = fmt::format("<h1>{}</h1>\n<p>{}</p>\n", html_escape(name),
                           html_escape(suite.value("description", "")));
  parts.section("provenance", "Provenance");
  parts.body += key_value_table(report.value("provenance", Json::object()));
  bound_section(report, parts);
  const std::vector<RunGroup> groups = group_runs(report);
  const GroupOfRun group_of = group_of_runs(groups);
  comparison_tables(report, group_of, parts);
  time_series_section(groups, report_directory, options, parts, page.warnings);
  sweep_section(report, parts);
  run_sections(report, group_of, parts);

  std::set<std::string> controllers;
  for (const auto& run : report.at("runs")) controllers.insert(controller_of(run));
  std::vector<std::string> group_names;
  for (const auto& group : groups) group_names.push_back(group.name);
  page.html = html_document(
      name + ": ctrlbench report", parts.nav,
      {{"controller", {controllers.begin(), controllers.end()}}, {"group", group_names}},
      parts.body);
  return page;
}

}  // namespace ctrlbench
