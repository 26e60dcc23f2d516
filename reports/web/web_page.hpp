// The web page of a report (`ctrlbench html`): one self-contained HTML file. A sidebar links
// every section and run and filters by controller and group; every section is a table sorted by
// a click on a header (provenance, the bound summary, the comparison by group, by controller
// and by run, paired statistics, update timing, each run's metrics and resolved parameters);
// each group of runs has interactive time-series charts (uPlot: zoom, pan, values under the
// cursor, runs toggled, log |e|) with the settling bands and declared bounds drawn, each with a
// static SVG that shows when JavaScript is off; each sweep has box plots and distributions per
// group. Series are reduced to min/max envelopes, so the page stays small whatever the run's
// log rate.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

struct WebPageOptions {
  /// Min/max buckets per time series (two points each): about one per pixel of a chart's
  /// width, so the whole span loses no peak; zoomed in, the run's CSV has every sample.
  std::size_t buckets = 700;
  /// The most values all time-series charts of a page hold together; more series than fit at
  /// `buckets` each get fewer buckets (never under `min_buckets`). This bounds the page's size
  /// for any number of runs.
  std::size_t chart_values = 250'000;
  std::size_t min_buckets = 50;
  /// The most groups of runs drawn; the page names the others, which `ctrlbench plot` draws.
  std::size_t chart_groups = 24;
};

struct WebPage {
  std::string html;
  std::vector<std::string> warnings;  ///< time series that could not be read, and why
};

/// The page of `report`, whose CSV time series are read from `report_directory`.
WebPage render_web_page(const nlohmann::json& report, const std::filesystem::path& report_directory,
                        const WebPageOptions& options = {});

}  // namespace ctrlbench
