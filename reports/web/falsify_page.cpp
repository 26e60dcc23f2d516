#include "reports/web/falsify_page.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/format.h>

#include "reports/falsify_table.hpp"
#include "reports/figures/chart.hpp"
#include "reports/figures/min_max_envelope.hpp"
#include "reports/table_formats.hpp"
#include "reports/web/html_document.hpp"
#include "reports/web/key_value_table.hpp"

namespace ctrlbench {

namespace {

using Json = nlohmann::json;

/// Buckets of a worst case's envelope: two points each, enough for a figure 700 px wide.
constexpr std::size_t kWorstCaseBuckets = 400;

std::string number_text(const Json& value) {
  return value.is_number() ? fmt::format("{:.4g}", value.get<double>()) : std::string("-");
}

/// The metric a requirement's text names ("settling_time@0.01 <= declared_bound").
std::string requirement_metric(const Json& job) {
  const std::string text = job.value("requirement", std::string());
  return text.substr(0, text.find(' '));
}

/// The band of a settling-time metric ("settling_time@0.01": 0.01); none for another metric.
std::optional<double> settling_band(const std::string& metric) {
  const std::string prefix = "settling_time@";
  if (metric.rfind(prefix, 0) != 0) return std::nullopt;
  try {
    return std::stod(metric.substr(prefix.size()));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

Chart per_joint_chart(const WorstCaseSeries& series, const std::vector<std::vector<double>>& joints,
                      const std::string& name, const std::string& unit) {
  Chart chart;
  chart.x_label = "t [s]";
  chart.y_label = fmt::format("{} [{}]", name, unit);
  chart.x = series.t;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    chart.series.push_back({fmt::format("{}{}", name, j + 1), "", joints[j]});
  }
  return chart;
}

/// The lowest margin after each run, per replicate of the search and of the random baseline.
Chart convergence_chart(const Json& job, const std::string& title) {
  Chart chart;
  chart.title = title;
  chart.x_label = "runs";
  chart.y_label = "lowest margin so far";
  chart.alt = "the lowest margin after each run of every search and random replicate";
  std::vector<std::pair<std::string, std::vector<double>>> lines;
  for (const auto& replicate : job.value("replicates", Json::array())) {
    lines.emplace_back(fmt::format("search, seed {}", replicate.value("seed", 0)),
                       replicate.value("convergence", std::vector<double>()));
  }
  if (job.contains("random")) {
    for (const auto& replicate : job.at("random").value("replicates", Json::array())) {
      lines.emplace_back(fmt::format("random, seed {}", replicate.value("seed", 0)),
                         replicate.value("convergence", std::vector<double>()));
    }
  }
  std::size_t longest = 0;
  for (const auto& [label, values] : lines) longest = std::max(longest, values.size());
  for (std::size_t k = 1; k <= longest; ++k) chart.x.push_back(static_cast<double>(k));
  for (auto& [label, values] : lines) {
    values.resize(longest, std::numeric_limits<double>::quiet_NaN());
    chart.series.push_back({label, "", std::move(values)});
  }
  chart.guides.push_back({ChartGuide::Axis::kY, 0.0, "margin 0: the bound", false});
  return chart;
}

std::string job_section(const Json& job, const std::optional<WorstCaseSeries>& series,
                        const std::string& section_id, NavLink& nav) {
  const std::string run = job.value("run", std::string());
  const std::string name = run + ": " + job.value("requirement", std::string());
  const std::string anchor = element_id("job-", section_id + "-" + name);
  nav.children.push_back({name, anchor, {}});
  const std::string controller = job.value("controller", std::string());
  std::string out = fmt::format("<section id=\"{}\" data-controller=\"{}\"><h3>{}</h3>\n", anchor,
                                html_escape(controller), html_escape(name));
  const Json worst = job.value("worst", Json::object());
  if (worst.empty()) return out + "<p>No case ran.</p>\n</section>\n";
  const Json counterexample = worst.value("counterexample", Json());
  out += fmt::format(
      "<p>{}. Worst case: margin {}, value {} against the bound {} ({}), found by the {} at run "
      "{} of seed {}.{}</p>\n",
      job.value("violated", false) ? "Violated" : "No violation found",
      number_text(worst["margin"]), number_text(worst.value("value", Json())),
      number_text(worst.value("bound", Json())), html_escape(worst.value("outcome", std::string())),
      worst.value("found_by", std::string()) == "random" ? "random baseline" : "search",
      worst.value("evaluation", 0), worst.value("seed", 0),
      counterexample.is_string()
          ? fmt::format(" Replay it: <code>ctrlbench run counterexamples.json --only {}</code>.",
                        html_escape(counterexample.get<std::string>()))
          : std::string());
  out += key_value_table(worst.value("inputs", Json::object()), "the values the worst case set");
  const std::string metric = requirement_metric(job);
  const std::optional<double> band = settling_band(metric);
  if (series) {
    Chart error = per_joint_chart(*series, series->error, "e", "rad");
    error.title = name + ": tracking error of the worst case";
    error.alt = "the worst case's tracking error per joint over time";
    error.offers_log = true;
    if (band) {
      error.guides.push_back({ChartGuide::Axis::kY, *band, "settling band", true});
      if (worst.value("bound", Json()).is_number()) {
        error.guides.push_back(
            {ChartGuide::Axis::kX, worst["bound"].get<double>(), "bound", false});
      }
    }
    out += chart_figure(error, fmt::format("{}: e_j of the worst case (run {}), the band and the "
                                           "bound dashed",
                                           name, series->status));
    Chart torque = per_joint_chart(*series, series->torque, "u", "N m");
    torque.title = name + ": applied torque of the worst case";
    torque.alt = "the worst case's applied torque per joint over time";
    if (metric == "peak_torque" && worst.value("bound", Json()).is_number()) {
      torque.guides.push_back({ChartGuide::Axis::kY, worst["bound"].get<double>(), "bound", true});
    }
    out += chart_figure(torque, name + ": u_j of the worst case");
  }
  out += chart_figure(convergence_chart(job, name + ": convergence"),
                      name +
                          ": the lowest margin after each run, per search and random replicate; "
                          "below 0 the requirement is broken");
  return out + "</section>\n";
}

}  // namespace

WorstCaseSeries worst_case_series_of(const TrajectoryLog& log, RunStatus status) {
  WorstCaseSeries out;
  out.status = status_name(status);
  if (log.size() == 0) return out;
  const auto error = log.error();
  const auto torque = log.torque();
  const auto dof = static_cast<std::size_t>(log.dof());
  std::vector<std::vector<double>> columns;
  for (std::size_t j = 0; j < dof; ++j) {
    std::vector<double> e(log.size()), u(log.size());
    for (std::size_t i = 0; i < log.size(); ++i) {
      e[i] = error(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      u[i] = torque(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
    columns.push_back(std::move(e));
    columns.push_back(std::move(u));
  }
  std::vector<SampledSeries> sampled;
  for (const auto& column : columns) sampled.push_back({&log.time(), &column});
  Envelope envelope =
      min_max_envelope(sampled, log.time().front(), log.time().back(), kWorstCaseBuckets);
  out.t = std::move(envelope.x);
  for (std::size_t j = 0; j < dof; ++j) {
    out.error.push_back(std::move(envelope.values[2 * j]));
    out.torque.push_back(std::move(envelope.values[2 * j + 1]));
  }
  return out;
}

std::string render_falsify_page(const Json& falsified,
                                const std::vector<std::optional<WorstCaseSeries>>& worst) {
  const std::string suite = falsified.at("suite").value("name", std::string());
  std::vector<NavLink> nav;
  std::set<std::string> controllers;
  std::string out = fmt::format(
      "<h1>{}: the cases that break each requirement</h1>\n<p>Each requirement's margin is "
      "signed and normalised: negative when a run breaks it (docs/falsification.md). A search "
      "minimised it over the box below; as many uniformly random cases from the same box ran "
      "beside it. \"No violation found\" is evidence, not a proof: it says how hard the search "
      "looked.</p>\n",
      html_escape(suite));
  std::size_t k = 0;
  for (const auto& section : falsified.at("sections")) {
    const std::string id = section.value("id", std::string());
    const std::string anchor = element_id("section-", id);
    nav.push_back({"Section " + id, anchor, {}});
    out += fmt::format("<h2 id=\"{}\">Section {}</h2>\n", anchor, html_escape(id));
    const std::string description = section.value("description", std::string());
    if (!description.empty()) out += "<p>" + html_escape(description) + "</p>\n";
    out += key_value_table(section.value("search", Json::object()), "the search");
    Json box = Json::object();
    for (const auto& coordinate : section.value("box", Json::array())) {
      box[coordinate.value("path", std::string())] =
          fmt::format("{} to {} ({}, {})", number_text(coordinate.value("low", Json())),
                      number_text(coordinate.value("high", Json())),
                      coordinate.value("distribution", std::string("uniform")),
                      coordinate.value("apply", std::string("set")));
    }
    out += key_value_table(box, "the box searched");
    out += render_table(falsify_table(section), TableFormat::kHtml);
    for (const auto& job : section.at("jobs")) {
      controllers.insert(job.value("controller", std::string()));
      out += job_section(job, k < worst.size() ? worst[k] : std::nullopt, id, nav.back());
      ++k;
    }
  }
  return html_document(suite + ": ctrlbench falsification", nav,
                       {{"controller", {controllers.begin(), controllers.end()}}}, out);
}

}  // namespace ctrlbench
