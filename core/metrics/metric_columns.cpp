#include "core/metrics/metric_columns.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/support/printable_text.hpp"

namespace ctrlbench {

std::string default_metric_list() {
  std::string list;
  for (const auto& name : default_metric_column_names()) list += (list.empty() ? "" : ",") + name;
  return list;
}

std::vector<MetricColumn> parse_metric_columns(const std::string& list, const std::string& option) {
  std::vector<MetricColumn> out;
  std::stringstream in(list);
  std::vector<std::string> names;
  for (std::string name; std::getline(in, name, ',');) {
    if (name.empty()) continue;
    // A metric twice would be two rows, and a multiple-test correction over twice the tests.
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw InputError(
          "", option,
          fmt::format("'{}' is named twice; allowed: each metric once", printable_excerpt(name)));
    }
    out.push_back(metric_column(name, option));
    names.push_back(name);
  }
  if (out.empty()) throw InputError("", option, "no metric named");
  return out;
}

}  // namespace ctrlbench
