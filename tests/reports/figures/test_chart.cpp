// A chart's two forms: the data page.js reads (parsed back here as JSON) and the static SVG,
// whose pixel coordinates are checked against the axis mapping worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "reports/axis_ticks.hpp"
#include "reports/figures/chart.hpp"

using namespace ctrlbench;

namespace {

Chart spike_chart() {
  Chart chart;
  chart.title = "e1";
  chart.x_label = "t [s]";
  chart.y_label = "e1 [rad]";
  chart.alt = "tracking error";
  chart.offers_log = true;
  for (int i = 0; i <= 2000; ++i) chart.x.push_back(i * 0.005);
  ChartSeries series{"run </script><b>", "aptbc", {}};
  for (int i = 0; i <= 2000; ++i) series.values.push_back(i == 777 ? 1.0 : 0.0);
  series.values[5] = std::numeric_limits<double>::quiet_NaN();
  chart.series.push_back(series);
  chart.guides.push_back({ChartGuide::Axis::kY, 0.01, "band 0.01", true});
  chart.guides.push_back({ChartGuide::Axis::kX, 5.0, "declared bound 5 s"});
  return chart;
}

std::vector<std::pair<double, double>> polyline(const std::string& svg) {
  const auto at = svg.find("points=\"", svg.find("<polyline"));
  REQUIRE(at != std::string::npos);
  const auto start = at + 8;
  std::vector<std::pair<double, double>> out;
  std::stringstream stream(svg.substr(start, svg.find('"', start) - start));
  for (std::string point; stream >> point;) {
    const auto comma = point.find(',');
    out.emplace_back(std::stod(point.substr(0, comma)), std::stod(point.substr(comma + 1)));
  }
  return out;
}

}  // namespace

TEST_CASE("the chart's data parses back as JSON and a label never closes its script",
          "[reports][web]") {
  const std::string text = chart_data_json(spike_chart());
  CHECK(text.find('<') == std::string::npos);
  const auto data = nlohmann::json::parse(text);
  CHECK(data.at("series").at(0).at("label") == "run </script><b>");
  CHECK(data.at("series").at(0).at("color") == std::string(kSeriesColors[0]));
  CHECK(data.at("series").at(0).at("controller") == "aptbc");
  CHECK(data.at("log") == true);
  CHECK(data.at("x").size() == 2001);
  CHECK(data.at("x").at(1).get<double>() == 0.005);
  CHECK(data.at("series").at(0).at("values").at(5).is_null());
  CHECK(data.at("series").at(0).at("values").at(777).get<double>() == 1.0);
  CHECK(data.at("guides").at(0).at("symmetric") == true);
  CHECK(data.at("guides").at(1).at("axis") == "x");
}

TEST_CASE("the static figure keeps the peak at its pixel and bounds the points by its width",
          "[reports][web]") {
  const std::string svg = chart_svg(spike_chart());
  const auto points = polyline(svg);
  // The plot is 558 px wide (640 - 68 - 14): at most two points per 2 px.
  CHECK(points.size() <= 2 * (558 / 2 + 1));
  CHECK(points.size() >= 279);
  // y from -0.01 to 1 (the band included), padded 5 % of 1.01 each side, so -0.0605 to 1.0505;
  // 230 px tall from 30: y(1) = 30 + (1.0505 - 1) / 1.111 * 230 = 40.45.
  double top = INFINITY;
  for (const auto& [x, y] : points) top = std::min(top, y);
  CHECK(top == Approx(40.45).margin(0.06));
  // The declared bound at x = 5 of 0..10: 68 + 558 / 2 = 347.
  CHECK(svg.find("x1=\"347.0\" x2=\"347.0\"") != std::string::npos);
  CHECK(svg.find("role=\"img\" aria-label=\"tracking error\"") != std::string::npos);
  CHECK(svg.find("run &lt;/script&gt;&lt;b&gt;") != std::string::npos);
}

TEST_CASE("series colours are Okabe-Ito's and dashed when they repeat", "[reports][web]") {
  CHECK(series_color(0) == "#0072B2");
  CHECK(series_color(8) == series_color(0));
  CHECK_FALSE(series_dashed(7));
  CHECK(series_dashed(8));
  CHECK(round_step(10.0, 5) == 2.0);
  CHECK(round_step(0.7, 5) == Approx(0.2));
  CHECK(axis_tick_text(5.0) == "5");
  CHECK(axis_tick_text(0.001) == "0.001");
}

TEST_CASE("markers on a log x axis sit at their decades", "[reports][web]") {
  Chart chart;
  chart.title = "bound";
  chart.x_label = "||e(0)||";
  chart.y_label = "Ts [s]";
  chart.alt = "settling times";
  chart.markers = true;
  chart.log_x = true;
  chart.x = {0.01, 0.1, 1.0, 100.0};
  chart.series.push_back({"a", "a", {1.0, 2.0, std::numeric_limits<double>::quiet_NaN(), 3.0}});
  const std::string svg = chart_svg(chart);
  // Four decades padded by 4 % of them each side (0.16 decade), so 10^-2.16 to 10^2.16 over
  // 558 px from 68: 10^k at 68 + (k + 2.16) / 4.32 * 558; 0.1 at 217.8, 10 at 476.2, 100 at
  // 605.3.
  CHECK(svg.find("<text x=\"217.8\" y=\"274.0\" text-anchor=\"middle\">0.1</text>") !=
        std::string::npos);
  CHECK(svg.find("<text x=\"476.2\" y=\"274.0\" text-anchor=\"middle\">10</text>") !=
        std::string::npos);
  // A marker per value, none for the NaN, the last clear of the right edge.
  std::size_t circles = 0;
  for (auto at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) {
    ++circles;
  }
  CHECK(circles == 3);
  CHECK(svg.find("<circle cx=\"605.3\"") != std::string::npos);
  CHECK(svg.find("<polyline") == std::string::npos);
}

TEST_CASE("a log y axis draws |y| at its decades and leaves out zeros", "[reports][figures]") {
  Chart chart;
  chart.title = "z1, log scale";
  chart.x_label = "t [s]";
  chart.y_label = "|z1|";
  chart.alt = "virtual error";
  chart.markers = true;
  chart.log_y = true;
  chart.x = {0.0, 1.0, 2.0, 3.0};
  chart.series.push_back({"a", "a", {1e-3, -0.1, 0.0, 10.0}});
  chart.guides.push_back({ChartGuide::Axis::kY, 0.01, "band 0.01", true});
  const std::string svg = chart_svg(chart);
  // log10 |y| spans -3 to 1, padded by 5 % of its 4 decades each side: -3.2 to 1.2 over the
  // 230 px from 30, so |y| = 10^k sits at 30 + (1.2 - k) / 4.4 * 230.
  CHECK(svg.find("cy=\"40.5\"") != std::string::npos);   // 10
  CHECK(svg.find("cy=\"145.0\"") != std::string::npos);  // -0.1, as 0.1
  CHECK(svg.find("cy=\"249.5\"") != std::string::npos);  // 0.001
  std::size_t circles = 0;
  for (auto at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) {
    ++circles;
  }
  CHECK(circles == 3);  // 0 has no place on a log axis
  // Ticks at the powers of ten only (the axis spans more than three decades), labelled by value.
  CHECK(svg.find("y=\"253.5\" text-anchor=\"end\">0.001</text>") != std::string::npos);
  CHECK(svg.find("y=\"44.5\" text-anchor=\"end\">10</text>") != std::string::npos);
  CHECK(svg.find(">0.002</text>") == std::string::npos);
  // The band +-0.01 is one dashed line at |y| = 0.01: 30 + 3.2 / 4.4 * 230.
  std::size_t dashed = 0;
  for (auto at = svg.find("stroke-dasharray=\"6 4\""); at != std::string::npos;
       at = svg.find("stroke-dasharray=\"6 4\"", at + 1)) {
    ++dashed;
  }
  CHECK(dashed == 1);
  CHECK(svg.find("y1=\"197.3\" y2=\"197.3\" stroke=\"#555\"") != std::string::npos);
}
