#include "reports/web_page.hpp"

#include <set>

#include <fmt/format.h>

#include "core/io/text_file.hpp"
#include "reports/comparison_table.hpp"
#include "reports/metric_columns.hpp"
#include "reports/page_style.hpp"
#include "reports/paired_comparison.hpp"
#include "reports/table_formats.hpp"
#include "reports/timing_table.hpp"

namespace ctrlbench {
namespace {

using Json = nlohmann::json;

/// The <svg> element of an SVG file, without its XML prolog and doctype.
std::string inline_svg(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  const auto start = text.find("<svg");
  return start == std::string::npos ? std::string() : text.substr(start);
}

std::string key_value_table(const Json& object) {
  std::string out = "<table>\n";
  for (const auto& [key, value] : object.items()) {
    out += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escape(key),
                       html_escape(value.is_string() ? value.get<std::string>() : value.dump()));
  }
  return out + "</table>\n";
}

/// The report with the runs that are not in a sweep: a sweep's thousands of runs are shown by
/// their aggregates, and stay in report.json.
Json without_sweep_runs(const Json& report) {
  Json out = report;
  out["runs"] = Json::array();
  for (const auto& run : report.at("runs")) {
    if (!run.contains("sweep")) out["runs"].push_back(run);
  }
  return out;
}

/// Each sweep that names a "paired" baseline: its controllers against it, case by case
/// (reports/paired_comparison.hpp), with the default options of `ctrlbench compare`.
std::string paired_tables(const Json& report) {
  std::string out;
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
    out += fmt::format(
        "<h3>Sweep {}: paired against {}</h3>\n<p>Every controller met the same random cases; "
        "each row compares it with {} case by case (<code>ctrlbench compare</code>). The method "
        "is under the table.</p>\n",
        html_escape(id), html_escape(options.baseline), html_escape(options.baseline));
    out += render_table(
        paired_comparison_table(paired_comparisons({{"runs", runs}}, options), options),
        TableFormat::kHtml);
  }
  return out;
}

std::string tables(const Json& report) {
  const auto metrics = parse_metric_columns(default_metric_list(), "metrics");
  std::set<std::string> controllers;
  for (const auto& run : report.at("runs"))
    controllers.insert(run.at("controller").value("type", ""));
  std::string out;
  if (report.contains("aggregates")) {
    out += "<h3>Sweeps: by group</h3>\n" +
           render_table(build_comparison_table(report, metrics, TableRows::kGroups),
                        TableFormat::kHtml);
  }
  if (controllers.size() > 1) {
    out += "<h3>By controller</h3>\n" +
           render_table(build_comparison_table(report, metrics, TableRows::kControllers),
                        TableFormat::kHtml);
  }
  out += paired_tables(report);
  if (const ComparisonTable timing = build_timing_table(report); !timing.rows.empty()) {
    out += "<h3>Update timing</h3>\n" + render_table(timing, TableFormat::kHtml);
  }
  const Json listed = without_sweep_runs(report);
  if (!listed.at("runs").empty()) {
    out +=
        "<h3>By run</h3>\n" +
        render_table(build_comparison_table(listed, metrics, TableRows::kRuns), TableFormat::kHtml);
  }
  return out;
}

std::string run_sections(const Json& report) {
  std::string out;
  for (const auto& run : report.at("runs")) {
    if (run.contains("sweep")) continue;  // in report.json; `--only ID` replays one with its CSV
    const std::string id = run.at("id").get<std::string>();
    const std::string status = run.at("status").get<std::string>();
    Json resolved = run;
    resolved.erase("metrics");
    resolved.erase("statistics");
    out += fmt::format("<section id=\"run-{0}\"><h3>{0} <span class=\"{1}\">{1}</span></h3>\n",
                       html_escape(id), html_escape(status));
    if (run.contains("diverged") && !run.at("diverged").is_null()) {
      out += fmt::format("<p>diverged at t = {} s: {}</p>\n",
                         run.at("diverged").value("time", Json()).dump(),
                         html_escape(run.at("diverged").value("reason", "")));
    }
    out += fmt::format("<details><summary>resolved parameters</summary><pre>{}</pre></details>\n",
                       html_escape(resolved.dump(2)));
    if (!run.at("metrics").is_null()) {
      out += fmt::format("<details><summary>metrics</summary><pre>{}</pre></details>\n",
                         html_escape(run.at("metrics").dump(2)));
    }
    out += "</section>\n";
  }
  return out;
}

}  // namespace

std::string render_web_page(const Json& report, const std::vector<std::filesystem::path>& figures,
                            const std::string& figure_note) {
  const Json& suite = report.value("suite", Json::object());
  const std::string name = suite.value("name", "ctrlbench report");
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>{0}: ctrlbench report</title>\n<style>{1}</style>\n</head>\n<body>\n"
      "<h1>{0}</h1>\n<p>{2}</p>\n",
      html_escape(name), kPageStyle, html_escape(suite.value("description", "")));
  out += "<h2>Provenance</h2>\n" + key_value_table(report.value("provenance", Json::object()));
  out += "<h2>Tables</h2>\n" + tables(report);
  if (report.contains("bound_summary") && !report.at("bound_summary").empty()) {
    out += "<h2>Settling against the declared bound</h2>\n<pre>" +
           html_escape(report.at("bound_summary").dump(2)) + "</pre>\n";
  }
  out += "<h2>Figures</h2>\n";
  if (figures.empty()) out += fmt::format("<p>{}</p>\n", html_escape(figure_note));
  for (const auto& figure : figures) {
    out += fmt::format("<figure>{}<figcaption>{}</figcaption></figure>\n", inline_svg(figure),
                       html_escape(figure.stem().string()));
  }
  out += "<h2>Runs</h2>\n" + run_sections(report);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace ctrlbench
