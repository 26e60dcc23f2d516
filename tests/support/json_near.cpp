#include "support/json_near.hpp"

#include <algorithm>
#include <cmath>

namespace ctrlbench::test {

namespace {

void collect(const nlohmann::json& a, const nlohmann::json& b, double relative,
             const std::string& path, std::size_t limit, std::vector<std::string>& out) {
  if (out.size() >= limit) return;
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (std::abs(x - y) > relative * std::max(std::abs(x), std::abs(y))) {
      out.push_back(path + ": " + a.dump() + " against " + b.dump());
    }
    return;
  }
  if (a.type() != b.type() || a.size() != b.size()) {
    out.push_back(path + ": " + a.dump().substr(0, 80) + " against " + b.dump().substr(0, 80));
    return;
  }
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) {
        out.push_back(path + "." + it.key() + ": missing in the second");
        continue;
      }
      collect(it.value(), b.at(it.key()), relative, path + "." + it.key(), limit, out);
    }
  } else if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      collect(a[i], b[i], relative, path + "[" + std::to_string(i) + "]", limit, out);
    }
  } else if (a != b) {
    out.push_back(path + ": " + a.dump() + " against " + b.dump());
  }
}

}  // namespace

std::vector<std::string> json_differences(const nlohmann::json& a, const nlohmann::json& b,
                                          double relative, std::size_t limit) {
  std::vector<std::string> out;
  collect(a, b, relative, "", limit, out);
  return out;
}

}  // namespace ctrlbench::test
