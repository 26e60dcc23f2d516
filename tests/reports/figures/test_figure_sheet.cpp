// A figure file's sheet: its panels in a grid under a title, each at the offset its row and
// column give, the sheet as large as its panels.
#include <catch2/catch.hpp>

#include <string>

#include "reports/figures/figure_sheet.hpp"

using namespace ctrlbench;

namespace {

std::string panel(int width, int height, const std::string& name) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\"><title>" + name + "</title></svg>";
}

}  // namespace

TEST_CASE("a sheet sets its panels row by row under its title", "[reports][figures]") {
  const std::vector<std::string> panels = {panel(640, 300, "a"), panel(640, 200, "b"),
                                           panel(400, 250, "c")};
  // Two columns: rows of 300 (a, b) and 250 (c) under the 28-pixel title; cells 640 wide.
  const std::string two = figure_sheet_svg("e & u", panels, 2);
  CHECK(two.find("width=\"1280\" height=\"578\"") != std::string::npos);
  CHECK(two.find("<title>e &amp; u</title>") != std::string::npos);
  CHECK(two.find("<g transform=\"translate(0 28)\">\n" + panels[0]) != std::string::npos);
  CHECK(two.find("<g transform=\"translate(640 28)\">\n" + panels[1]) != std::string::npos);
  CHECK(two.find("<g transform=\"translate(0 328)\">\n" + panels[2]) != std::string::npos);
  // One column: stacked, 28 + 300 + 200 + 250 tall.
  const std::string one = figure_sheet_svg("t", panels, 1);
  CHECK(one.find("width=\"640\" height=\"778\"") != std::string::npos);
  CHECK(one.find("<g transform=\"translate(0 528)\">\n" + panels[2]) != std::string::npos);
  // More columns than panels: one row.
  CHECK(figure_sheet_svg("t", {panels[0]}, 3).find("width=\"640\" height=\"328\"") !=
        std::string::npos);
  // A panel without a size is a defect of the figure model, not a user's error.
  CHECK_THROWS_AS(figure_sheet_svg("t", {"<svg><g/></svg>"}, 1), std::logic_error);
}
