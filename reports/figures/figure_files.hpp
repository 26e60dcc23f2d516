// The files of a figure: its SVG as drawn (reports/figures/figure_sheet.hpp), and PDF and PNG
// rendered from that SVG by librsvg onto cairo surfaces, so that every format shows the same
// drawing with the same fonts. PDF is for papers (vector, text as text); PNG for slides and
// pages, at twice the SVG's pixel size. The same SVG gives the same bytes on the same machine
// (the PDF carries no creation date); across machines a PNG's pixels may differ with the fonts
// installed. Its own target (ctrlbench_figure_files), linked by the command line only: the
// library and the Python module do not load librsvg and cairo.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ctrlbench {

enum class FigureFormat { kSvg, kPdf, kPng };

/// The formats of a comma-separated list such as "svg,pdf,png", in that list's order;
/// InputError (at `option`) for an empty list, an unknown or a repeated format.
std::vector<FigureFormat> parse_figure_formats(const std::string& list, const std::string& option);

/// The file extension of a format: "svg", "pdf" or "png".
const char* figure_extension(FigureFormat format);

/// The format's bytes of `svg`: the SVG itself, or its rendering. std::runtime_error when
/// librsvg cannot read the SVG (a figure model's defect, never a user's input).
std::string render_figure(const std::string& svg, FigureFormat format);

/// Writes `directory`/`name`.EXT for each format, each atomically; returns the files written.
std::vector<std::filesystem::path> write_figure_files(const std::filesystem::path& directory,
                                                      const std::string& name,
                                                      const std::string& svg,
                                                      const std::vector<FigureFormat>& formats);

}  // namespace ctrlbench
