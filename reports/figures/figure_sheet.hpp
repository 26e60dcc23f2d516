// A figure file of `ctrlbench plot`: the panels (SVG documents drawn by the figure model:
// charts, box plots, fronts) set in a grid under a title, on a white ground, as one
// self-contained SVG document. PDF and PNG are rendered from it (reports/figures/figure_files),
// so every format shows the same drawing.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ctrlbench {

/// The sheet: `panels` row by row, `columns` to a row, each row as tall as its tallest panel.
/// Each panel must be an <svg> element whose root has numeric width and height attributes.
std::string figure_sheet_svg(const std::string& title, const std::vector<std::string>& panels,
                             std::size_t columns);

}  // namespace ctrlbench
