// The web page of a small suite (tests/data/figures_suite.json: two controllers, three runs in one
// group, two joints) through `ctrlbench html`: its charts, tables and links counted against the
// report, and each chart's peak against the run's CSV read independently here, so the envelope
// is seen to keep it end to end. A missing CSV leaves a page with a note and a warning.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "reports/figures/bound_check_figure.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

/// The data of every chart of the page, in order; the bound-check figure, when there is one,
/// comes first (it is in the bound section).
std::vector<nlohmann::json> chart_data(const std::string& page) {
  // Found by hand: std::regex recurses once per character and overflows on data this long.
  std::vector<nlohmann::json> out;
  const std::string open = "<script type=\"application/json\" class=\"chart-data\">";
  for (auto at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
    const auto start = at + open.size();
    out.push_back(nlohmann::json::parse(page.substr(start, page.find("</script>", start) - start)));
  }
  return out;
}

/// The largest |value| of a column of a CSV, parsed with streams (not the page's reader).
double largest_magnitude(const std::filesystem::path& csv, const std::string& column) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  const auto index =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  double largest = 0.0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; i <= index; ++i) std::getline(cells, cell, ',');
    largest = std::max(largest, std::abs(std::stod(cell)));
  }
  return largest;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("the web page has a chart per joint and quantity that keeps the runs' peaks",
          "[reports][web]") {
  const auto dir = test::scratch_directory("web-page");
  REQUIRE(test::ctrlbench_command({"run", test::data_path("figures_suite.json").string(), "--out",
                                   dir.string(), "--quiet"})
              .code == 0);
  const auto html = test::ctrlbench_command({"html", (dir / "report.json").string()});
  REQUIRE(html.code == 0);
  CHECK(html.err.empty());
  const std::string page = test::file_text(dir / "index.html");

  auto charts = chart_data(page);
  // The bound check, then group "all": e1, e2, u1, u2.
  REQUIRE(charts.size() == 5);
  const nlohmann::json bound = charts.front();
  charts.erase(charts.begin());
  CHECK(bound.at("title") == "settling time against the initial error");
  std::set<std::string> titles;
  for (const auto& chart : charts) titles.insert(chart.at("title").get<std::string>());
  CHECK(titles == std::set<std::string>{"all: tracking error e1", "all: tracking error e2",
                                        "all: applied torque u1", "all: applied torque u2"});
  for (const auto& chart : charts) {
    const std::string title = chart.at("title").get<std::string>();
    const std::string column = title.substr(title.size() - 2);
    REQUIRE(chart.at("series").size() == 3);
    CHECK(chart.at("x").size() == 1400);  // 700 buckets, two points each
    for (const auto& series : chart.at("series")) {
      const std::string run = series.at("label").get<std::string>();
      double largest = 0.0;
      for (const auto& v : series.at("values")) {
        if (v.is_number()) largest = std::max(largest, std::abs(v.get<double>()));
      }
      const double logged = largest_magnitude(dir / "runs" / (run + ".csv"), column);
      // Four significant digits on the page.
      CHECK(largest == Approx(logged).epsilon(5e-4));
    }
    const bool error = column[0] == 'e';
    CHECK(chart.at("log") == error);
    if (error) {
      // The bands of the suite (0.01 by default) drawn, and APTBC's declared bound (Ts = 5 s
      // by default) outside the 2 s horizon but still listed.
      bool band = false;
      for (const auto& guide : chart.at("guides")) {
        band = band || (guide.at("axis") == "y" && guide.at("value").get<double>() == 0.01);
      }
      CHECK(band);
    }
  }

  // Tables: by run (3 rows), by controller (2), the bound summary (aptbc declares one).
  const auto rows_after = [&](const std::string& heading) {
    const auto at = page.find("id=\"" + heading + "\"");
    REQUIRE(at != std::string::npos);
    const auto body = page.find("<tbody>", at);
    const auto end = page.find("</tbody>", body);
    return count(page.substr(body, end - body), "<tr");
  };
  CHECK(rows_after("table-runs") == 3);
  CHECK(rows_after("table-controllers") == 2);
  CHECK(rows_after("bound") == 1);
  CHECK(count(page, "data-controller=\"smc\"") >= 3);  // its rows and its run's section

  // Every sidebar link has its element; every run is linked.
  std::size_t links = 0;
  const std::string link = "<a href=\"#";
  for (auto at = page.find(link); at != std::string::npos; at = page.find(link, at + 1), ++links) {
    const auto start = at + link.size();
    const std::string target = page.substr(start, page.find('"', start) - start);
    CHECK(page.find("id=\"" + target + "\"") != std::string::npos);
  }
  CHECK(links >= 3 + 5);
  for (const char* run : {"aptbc-near", "aptbc-far", "smc-far"}) {
    CHECK(page.find(std::string("<a href=\"#run-") + run + "\">") != std::string::npos);
  }
  // One file that works offline: uPlot is inline, nothing is fetched.
  CHECK(page.find("uPlot") != std::string::npos);
  for (const char* fetch : {"src=\"http", "href=\"http", "src=\"//", "href=\"//"}) {
    CHECK(page.find(fetch) == std::string::npos);
  }
  // Without JavaScript: each chart has its static SVG with alt text.
  CHECK(count(page, "<div class=\"static-figure\"><svg") == 5);
  CHECK(count(page, "role=\"img\" aria-label=\"") == 5);

  // The same report gives the same bytes.
  REQUIRE(test::ctrlbench_command(
              {"html", (dir / "report.json").string(), "--out", (dir / "again").string()})
              .code == 0);
  CHECK(test::file_text(dir / "again/index.html") == page);
}

TEST_CASE("markup in a report edited by hand stays text on the page", "[reports][web]") {
  const auto dir = test::scratch_directory("web-page-markup");
  REQUIRE(test::ctrlbench_command({"run", test::data_path("figures_suite.json").string(), "--out",
                                   dir.string(), "--quiet"})
              .code == 0);
  // The group of every run, and the suite's name, made into markup that would run a script.
  const std::string hostile = "</script><img src=x onerror=alert(1)>\"'";
  auto report = nlohmann::json::parse(test::file_text(dir / "report.json"));
  for (auto& run : report.at("runs")) run["group"] = hostile;
  report["suite"]["name"] = hostile;
  std::ofstream(dir / "report.json") << report.dump(1);
  REQUIRE(test::ctrlbench_command({"html", (dir / "report.json").string()}).code == 0);
  const std::string page = test::file_text(dir / "index.html");
  CHECK(page.find("<img") == std::string::npos);
  // The page's own scripts only: the class set in <head>, 5 charts' data, uPlot, page.js.
  CHECK(count(page, "<script") == 8);
  CHECK(count(page, "</script>") == 8);
  CHECK(page.find("&lt;img src=x onerror=alert(1)&gt;") != std::string::npos);
  // The charts' data still parses, with the group in their titles as it was.
  const auto charts = chart_data(page);
  REQUIRE(charts.size() == 5);
  CHECK(charts.at(1).at("title").get<std::string>().rfind(hostile, 0) == 0);
  // Ids made of it keep to letters, digits and -_.
  CHECK(page.find("id=\"figures-__script__img_src_x_onerror_alert_1____\"") != std::string::npos);
}

TEST_CASE("a run's missing CSV leaves the page with a warning and a note", "[reports][web]") {
  const auto dir = test::scratch_directory("web-page-missing");
  REQUIRE(test::ctrlbench_command({"run", test::data_path("figures_suite.json").string(), "--out",
                                   dir.string(), "--quiet"})
              .code == 0);
  std::filesystem::remove(dir / "runs/smc-far.csv");
  const auto html = test::ctrlbench_command({"html", (dir / "report.json").string()});
  REQUIRE(html.code == 0);
  CHECK_THAT(html.err, Catch::Contains("warning: run smc-far:") && Catch::Contains("smc-far.csv"));
  const std::string page = test::file_text(dir / "index.html");
  CHECK(page.find("No time series: run smc-far") != std::string::npos);
  const auto charts = chart_data(page);
  REQUIRE(charts.size() == 5);
  CHECK(charts.at(1).at("series").size() == 2);
}

TEST_CASE("the bound check figure has each run's settling time at its initial error",
          "[reports][web]") {
  const auto dir = test::scratch_directory("web-page-bound");
  REQUIRE(test::ctrlbench_command({"run", test::data_path("figures_suite.json").string(), "--out",
                                   dir.string(), "--quiet"})
              .code == 0);
  const auto report = nlohmann::json::parse(test::file_text(dir / "report.json"));
  const auto figure = bound_check_figure(report);
  REQUIRE(figure.has_value());
  const Chart& chart = figure->chart;
  CHECK(chart.markers);
  // The suite's initial errors span a decade: the x axis is logarithmic, as plot's figure.
  CHECK(chart.log_x);
  REQUIRE(chart.series.size() == 2);  // aptbc, smc
  CHECK(chart.series[0].label == "aptbc");
  CHECK(chart.series[1].label == "smc");
  REQUIRE(chart.x.size() == 3);
  CHECK(std::is_sorted(chart.x.begin(), chart.x.end()));
  // Every run at its own x, in its controller's series, nowhere else: the (x, value) pairs of
  // each series are those of its controller's settled runs.
  std::vector<std::vector<std::pair<double, double>>> expected(2), drawn(2);
  for (const auto& run : report.at("runs")) {
    const auto& time = run.at("metrics").at("bound_check").at("settling_time");
    if (!time.is_number()) continue;
    const std::size_t s = run.at("controller").at("type") == "aptbc" ? 0 : 1;
    expected[s].emplace_back(run.at("metrics").at("initial_error").at("norm").get<double>(),
                             time.get<double>());
  }
  for (std::size_t i = 0; i < chart.x.size(); ++i) {
    std::size_t values = 0;
    for (std::size_t s = 0; s < 2; ++s) {
      if (std::isnan(chart.series[s].values[i])) continue;
      drawn[s].emplace_back(chart.x[i], chart.series[s].values[i]);
      ++values;
    }
    CHECK(values <= 1);
  }
  CHECK(expected[0].size() == 2);  // both APTBC runs settle; smc-far does not in 2 s
  CHECK(expected[1].empty());
  CHECK_THAT(figure->caption, Catch::Contains("1 run did not settle and has no marker"));
  for (std::size_t s = 0; s < 2; ++s) {
    std::sort(expected[s].begin(), expected[s].end());
    std::sort(drawn[s].begin(), drawn[s].end());
    CHECK(drawn[s] == expected[s]);
  }
  // APTBC's declared bound, Ts = 5 s by default, as a dashed line named after it.
  REQUIRE(chart.guides.size() == 1);
  CHECK(chart.guides[0].value == 5.0);
  CHECK(chart.guides[0].label == "aptbc: bound 5 s");
  CHECK(chart.guides[0].axis == ChartGuide::Axis::kY);
}

TEST_CASE("a controller run at two bounds gets the price of the bound on the page and in plot",
          "[reports][web][figures]") {
  const auto dir = test::scratch_directory("web-page-price");
  const auto suite = dir / "two_bounds.json";
  {
    std::ofstream out(suite);
    out << R"({"name": "two-bounds", "defaults": {"horizon": 1, "log_period": 0.01,
      "initial_state": {"q": [1.0, 0.5], "dq": [0, 0]}},
      "runs": [{"id": "ts-0.5", "controller": {"type": "aptbc", "params": {"Ts": 0.5}}},
               {"id": "ts-1", "controller": {"type": "aptbc", "params": {"Ts": 1.0}}}]})";
  }
  REQUIRE(test::ctrlbench_command({"run", suite.string(), "--out", (dir / "out").string(), "-q"})
              .code == 0);
  REQUIRE(test::ctrlbench_command({"html", (dir / "out" / "report.json").string()}).code == 0);
  const std::string page = test::file_text(dir / "out" / "index.html");
  const auto charts = chart_data(page);
  const auto titled = [&](const std::string& title) {
    return std::count_if(charts.begin(), charts.end(),
                         [&](const nlohmann::json& c) { return c.at("title") == title; });
  };
  CHECK(titled("worst settling time against the declared bound") == 1);
  CHECK(titled("largest peak torque against the declared bound") == 1);
  // plot draws the same two charts into one file.
  REQUIRE(
      test::ctrlbench_command({"plot", (dir / "out" / "report.json").string(), "--formats", "svg"})
          .code == 0);
  const std::string figure = test::file_text(dir / "out" / "figures" / "price-of-bound.svg");
  CHECK(count(figure, "worst settling time against the declared bound") >= 1);
  CHECK(count(figure, "largest peak torque against the declared bound") >= 1);
}
