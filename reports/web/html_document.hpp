// The frame of every ctrlbench web page (a report's and a tuning's): one self-contained file
// with the style sheet, uPlot and the page's script inline (nothing fetched, works offline), a
// sidebar that links every section, and the filters by controller and group, which the script
// shows (without it the page has no use for them and they stay hidden).
#pragma once

#include <string>
#include <vector>

namespace ctrlbench {

struct NavLink {
  std::string label;
  std::string anchor;  ///< an element id of the page, without '#'
  std::vector<NavLink> children;
};

/// A <select> of the sidebar: "controller" or "group" (page.js filters the elements with the
/// attribute data-controller or data-group), with the values to choose from.
struct PageFilter {
  std::string kind;
  std::vector<std::string> values;
};

/// The page: `body` (HTML) in <main>, the sidebar from `nav` and `filters` (a filter with fewer
/// than two values is left out).
std::string html_document(const std::string& title, const std::vector<NavLink>& nav,
                          const std::vector<PageFilter>& filters, const std::string& body);

/// An id made of the letters, digits, '-', '_' and '.' of `text` (others become '_'), after
/// `prefix`: "run-ic-0.6".
std::string element_id(const std::string& prefix, const std::string& text);

}  // namespace ctrlbench
