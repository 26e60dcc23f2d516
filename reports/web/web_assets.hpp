// The files a web page embeds, compiled into the library from reports/web by
// cmake/embed_web_assets.cmake: uPlot (vendored from npm, reports/web/vendor/uplot/README.md),
// the page's own script and its style sheet.
#pragma once

#include <string_view>

namespace ctrlbench {

extern const std::string_view uplot_script;  ///< uPlot.iife.min.js: defines the global uPlot
extern const std::string_view uplot_style;   ///< uPlot.min.css
extern const std::string_view page_script;   ///< reports/web/page.js
extern const std::string_view page_style;    ///< reports/web/page.css

}  // namespace ctrlbench
