// The bad-input corpus of tests/bad_inputs: every file with the exit code and the message
// fragments that the case lists tests/bad_inputs/expected*.json give for it (one list per theme).
// Each must be refused before any run, with a message that names the file, the JSON path and what
// is allowed, and leave no output directory behind. Where the file gives a line, the message names
// "FILE:LINE:".
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

std::filesystem::path corpus() { return test::source_path("tests/bad_inputs"); }

std::string substitute(std::string text, const std::string& key, const std::string& value) {
  for (auto at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

}  // namespace

TEST_CASE("bad-input corpus: each file gets its exit code and message", "[errors][cli][corpus]") {
  nlohmann::json cases = nlohmann::json::array();
  std::vector<std::filesystem::path> lists;
  for (const auto& entry : std::filesystem::directory_iterator(corpus())) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("expected", 0) == 0 && entry.path().extension() == ".json") {
      lists.push_back(entry.path());
    }
  }
  std::sort(lists.begin(), lists.end());
  for (const auto& list : lists) {
    const nlohmann::json document = nlohmann::json::parse(test::file_text(list));
    for (const auto& c : document.at("cases")) cases.push_back(c);
  }
  REQUIRE(cases.size() >= 100);
  // One section per file: Catch2 runs the case once per section, entering one each time.
  for (const auto& c : cases) {
    const std::string file = c.at("file").get<std::string>();
    const auto out_dir = test::scratch_directory("corpus") / "out";
    std::vector<std::string> args = {"run", (corpus() / file).string(), "--out", out_dir.string()};
    if (c.contains("args")) {
      args.clear();
      for (const auto& a : c.at("args")) {
        args.push_back(
            substitute(substitute(a.get<std::string>(), "{file}", (corpus() / file).string()),
                       "{out}", out_dir.string()));
      }
    }
    std::vector<std::string> fragments = c.at("messages").get<std::vector<std::string>>();
    // The line of the value at fault, counted by hand in the file.
    if (c.contains("line"))
      fragments.push_back(fmt::format("{}:{}:", file, c.at("line").get<int>()));
    if (c.value("requires", "") == "mujoco" && !CTRLBENCH_HAS_MUJOCO) {
      fragments = {"built without MuJoCo"};
    }
    DYNAMIC_SECTION(file) {
      std::ostringstream out, err;
      const int code = cli::run_cli(args, out, err);
      INFO(file << ": " << err.str());
      CHECK(code == c.at("exit").get<int>());
      CHECK(err.str().rfind("error: ", 0) == 0);
      for (const auto& fragment : fragments) CHECK_THAT(err.str(), Catch::Contains(fragment));
      // What the message must not quote (the contents of a file that is not a ctrlbench one).
      for (const auto& fragment : c.value("never", std::vector<std::string>{})) {
        CHECK_THAT(err.str(), !Catch::Contains(fragment));
      }
      // Every echo of input is cut: no message grows with the file.
      CHECK(err.str().size() < 2000);
      CHECK_FALSE(std::filesystem::exists(out_dir));
    }
  }
}
