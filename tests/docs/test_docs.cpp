// The documentation lists every registered controller and every one of its parameters, and
// every run setting with its default, so that nothing ships undocumented or documented wrong.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/control/controller.hpp"
#include "core/suite/run_settings.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

TEST_CASE("docs/controllers.md documents every controller and parameter", "[docs]") {
  const std::string doc = test::file_text(test::source_path("docs/controllers.md"));
  REQUIRE(!doc.empty());
  for (const auto& name : ControllerRegistry::instance().names()) {
    const auto heading = doc.find("## `" + name + "`");
    INFO("docs/controllers.md needs a section headed \"## `" + name +
         "`\": what the law is, its source, its declared bound, and a table of its parameters");
    REQUIRE(heading != std::string::npos);
    const auto next = doc.find("\n## ", heading + 1);
    const std::string section = doc.substr(heading, next - heading);
    for (const auto& parameter : ControllerRegistry::instance().create(name)->schema().names()) {
      INFO("the section \"## `" + name +
           "`\" of docs/controllers.md needs a table row starting \"| `" + parameter +
           "` |\" (its default, range and meaning, as `ctrlbench describe " + name +
           "` prints them)");
      CHECK(section.find("| `" + parameter + "` |") != std::string::npos);
    }
  }
}

namespace {

/// The default column of the table row for `key` in `section`, without backticks ("" if none).
std::optional<std::string> default_cell(const std::string& section, const std::string& key) {
  const auto row = section.find("| `" + key + "` |");
  if (row == std::string::npos) return std::nullopt;
  const std::string line = section.substr(row, section.find('\n', row) - row);
  std::vector<std::string> cells;
  std::size_t start = 1;
  for (std::size_t bar = line.find('|', start); bar != std::string::npos;
       start = bar + 1, bar = line.find('|', start)) {
    cells.push_back(line.substr(start, bar - start));
  }
  if (cells.size() < 3) return std::string();
  std::string cell = cells[2];
  const auto tick = cell.find('`');
  if (tick != std::string::npos) cell = cell.substr(tick + 1, cell.find('`', tick + 1) - tick - 1);
  const auto first = cell.find_first_not_of(' ');
  return first == std::string::npos ? ""
                                    : cell.substr(first, cell.find_last_not_of(' ') - first + 1);
}

/// The documented default means the declared one: numbers compare as numbers, so that "1e-3"
/// documents 0.001, and a name may be written with or without its quotes.
bool documents(const std::string& cell, const nlohmann::json& declared) {
  const nlohmann::json written = nlohmann::json::parse(cell, nullptr, false);
  if (declared.is_string()) return cell == declared.get<std::string>() || written == declared;
  if (written.is_discarded()) return false;
  if (declared.is_number() && written.is_number()) {
    return std::abs(written.get<double>() - declared.get<double>()) <=
           1e-12 * std::abs(declared.get<double>());
  }
  return written == declared;
}

void check_documented(const std::string& section, const std::string& table,
                      const std::string& prefix, const ParameterSchema& schema) {
  for (const ParameterSpec& spec : schema.parameters()) {
    const std::string key = prefix + spec.name;
    INFO("the table \"" + table + "\" of docs/suite-format.md needs a row starting \"| `" + key +
         "` |\" with its type, default " + spec.default_value.dump() + ", range and meaning");
    const auto cell = default_cell(section, key);
    REQUIRE(cell.has_value());
    if (spec.default_value.is_null()) continue;  // optional: "none", or a rule in words
    INFO("documented default: " << *cell);
    CHECK(documents(*cell, spec.default_value));
  }
}

std::string section_of(const std::string& doc, const std::string& heading) {
  const auto start = doc.find(heading);
  if (start == std::string::npos) return "";
  return doc.substr(start, doc.find("\n## ", start + 1) - start);
}

}  // namespace

TEST_CASE("docs/suite-format.md documents every run setting with its declared default", "[docs]") {
  const std::string doc = test::file_text(test::source_path("docs/suite-format.md"));
  const std::string run = section_of(doc, "\n## Run\n");
  REQUIRE(!run.empty());
  check_documented(run, "Run", "", run_settings::timing().schema());
  check_documented(run, "Run", "integrator.", run_settings::integrator().schema());
  check_documented(run, "Run", "divergence.", run_settings::divergence().schema());
  check_documented(run, "Run", "actuator.", run_settings::actuator().schema());
  check_documented(run, "Run", "metrics.", run_settings::metrics().schema());
  const std::string sensing = section_of(doc, "\n## Sensing");
  REQUIRE(!sensing.empty());
  check_documented(sensing, "Sensing", "", run_settings::sensing().schema());
}

TEST_CASE("docs/plugins.md lists the example controller whole, as the file is", "[docs]") {
  const std::string doc = test::file_text(test::source_path("docs/plugins.md"));
  const std::string code =
      test::file_text(test::source_path("examples/super_twisting/super_twisting.cpp"));
  const std::string heading = "## 2. Write the controller: one .cpp file";
  const auto section = doc.find(heading);
  REQUIRE(section != std::string::npos);
  const auto open = doc.find("```cpp\n", section);
  REQUIRE(open != std::string::npos);
  const auto begin = open + std::string("```cpp\n").size();
  const auto close = doc.find("```\n", begin);
  REQUIRE(close != std::string::npos);
  CHECK(doc.substr(begin, close - begin) == code);
  CHECK(code.find("...") == std::string::npos);
}
