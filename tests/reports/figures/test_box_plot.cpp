// The web page's box plots drawn from their summaries (tests/core/analysis/test_box_summary.cpp
// checks the summaries by hand).
#include <catch2/catch.hpp>

#include <string>

#include "reports/figures/box_plot.hpp"

using namespace ctrlbench;

TEST_CASE("the box plot has a box per group with values and says its numbers", "[reports][web]") {
  const std::string svg = box_plot_svg("box plot of x", "x [s]",
                                       {{"a", {1, 2, 3, 4, 5, 6, 7, 8, 9}, ""},
                                        {"b <&>", {}, "3 unsettled"},
                                        {"c", {2, 2, 2, 50}, ""}},
                                       "Box plots of x for 3 groups");
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  CHECK(count("<rect") == 2);    // group b has no values
  CHECK(count("<circle") == 1);  // 50 is beyond c's fences (IQR 0)
  CHECK(svg.find("a: 9 values, median 5.000, quartiles 3.000 to 7.000") != std::string::npos);
  CHECK(svg.find("b &lt;&amp;&gt;: no values") != std::string::npos);
  CHECK(svg.find("3 unsettled") != std::string::npos);
  CHECK(svg.find("aria-label=\"Box plots of x for 3 groups\"") != std::string::npos);
}
