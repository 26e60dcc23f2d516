// Box-plot summaries worked out by hand with quantiles of definition 7 (rank q (n - 1) from 0,
// linear between order statistics) and Tukey's 1.5 IQR fences.
#include <catch2/catch.hpp>

#include <string>

#include "reports/web/box_plot.hpp"

using namespace ctrlbench;

TEST_CASE("the quartiles whiskers and outliers of a box", "[reports][web]") {
  // 1..9: ranks 2, 4, 6 give 3, 5, 7; IQR 4, fences -3 and 13: no outlier.
  const BoxSummary plain = box_summary({9, 1, 8, 2, 7, 3, 6, 4, 5});
  CHECK(plain.count == 9);
  CHECK(plain.q1 == 3.0);
  CHECK(plain.median == 5.0);
  CHECK(plain.q3 == 7.0);
  CHECK(plain.low_whisker == 1.0);
  CHECK(plain.high_whisker == 9.0);
  CHECK(plain.outliers.empty());

  // 1..9 and 100: ranks 2.25, 4.5, 6.75 give 3.25, 5.5, 7.75; IQR 4.5, upper fence 14.5:
  // 100 is beyond, the whisker ends at 9.
  const BoxSummary with_outlier = box_summary({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
  CHECK(with_outlier.q1 == Approx(3.25));
  CHECK(with_outlier.median == Approx(5.5));
  CHECK(with_outlier.q3 == Approx(7.75));
  CHECK(with_outlier.high_whisker == 9.0);
  CHECK(with_outlier.low_whisker == 1.0);
  CHECK(with_outlier.outliers == std::vector<double>{100.0});
}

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
