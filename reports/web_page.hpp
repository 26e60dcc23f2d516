// One self-contained HTML page for a report: provenance, the comparison tables, the figures
// (their SVG inlined, so the page works offline and alone), the bound summary, and a section per
// run with its status and resolved parameters.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ctrlbench {

/// \param figures  SVG files to inline, in order; `figure_note` is shown instead when empty
std::string render_web_page(const nlohmann::json& report,
                            const std::vector<std::filesystem::path>& figures,
                            const std::string& figure_note);

}  // namespace ctrlbench
