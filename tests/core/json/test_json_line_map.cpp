// JsonLineMap against lines counted by hand in the texts below, and the line an error from the
// suite reader names.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.hpp"
#include "core/json/json_line_map.hpp"
#include "core/suite/suite.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

TEST_CASE("line map: members, elements, nesting and strings that look like syntax",
          "[io][errors]") {
  const std::string text =
      "{\n"                                      // 1
      "  \"a\": 1,\n"                            // 2
      "  \"b\": {\"c\": [10,\n"                  // 3
      "               20,\n"                     // 4
      "               [], {}, [[30],\n"          // 5
      "                40]],\n"                  // 6
      "          \"d\": \"}],{\\\"x\\\": [\"\n"  // 7: a string holding brackets and quotes
      "  },\n"                                   // 8
      "  \"e\\\"q\": true,\n"                    // 9: an escaped quote in a key
      "  \"f\":\n"                               // 10
      "     null,\n"                             // 11
      "  \"g\": [{\"h\": 2}, {\"h\": 3,\n"       // 12
      "  \"i\": -1.5e3}]\n"                      // 13
      "}\n";
  const JsonLineMap map(text);
  CHECK(map.line_of("a") == 2);
  CHECK(map.line_of("b") == 3);
  CHECK(map.line_of("b.c") == 3);
  CHECK(map.line_of("b.c[0]") == 3);
  CHECK(map.line_of("b.c[1]") == 4);
  CHECK(map.line_of("b.c[2]") == 5);
  CHECK(map.line_of("b.c[3]") == 5);
  CHECK(map.line_of("b.c[4]") == 5);
  CHECK(map.line_of("b.c[4][0]") == 5);
  CHECK(map.line_of("b.c[4][0][0]") == 5);
  CHECK(map.line_of("b.c[4][1]") == 6);
  CHECK(map.line_of("b.d") == 7);
  CHECK(map.line_of("e\"q") == 9);
  CHECK(map.line_of("f") == 10);  // a member is found at its key
  CHECK(map.line_of("g[0].h") == 12);
  CHECK(map.line_of("g[1]") == 12);
  CHECK(map.line_of("g[1].i") == 13);
}

TEST_CASE("line map: a path the text does not hold gets its nearest enclosing value",
          "[io][errors]") {
  const std::string text = "{\n \"runs\": [\n  {\n   \"id\": \"a\"\n  },\n  {\n  }\n ]\n}\n";
  const JsonLineMap map(text);
  CHECK(map.line_of("runs[1].controller.params.kappa") == 6);  // a default, not in the text
  CHECK(map.line_of("runs[0].id") == 4);
  CHECK(map.line_of("runs[7]") == 2);    // the array
  CHECK(map.line_of("sweeps[0]") == 0);  // only the document encloses it
  CHECK(map.line_of("") == 0);
}

TEST_CASE("line map: the last of duplicate keys, and text cut short", "[io][errors]") {
  const JsonLineMap duplicates("{\"k\": 1,\n\n\"k\": 2}");
  CHECK(duplicates.line_of("k") == 3);  // nlohmann keeps the last one as well
  const JsonLineMap truncated("{\n\"a\": [1,\n2,\n");
  CHECK(truncated.line_of("a[1]") == 3);
  CHECK(truncated.line_of("a[2]") == 2);
  const JsonLineMap garbage("{\n\"a\" 1, \"b\": 2}");  // no colon: nothing after it is read
  CHECK(garbage.line_of("a") == 2);
  CHECK(garbage.line_of("b") == 0);
}

TEST_CASE("suite errors after parsing name FILE:LINE", "[io][errors]") {
  const auto directory = test::scratch_directory("line_map");
  const auto file = directory / "suite.json";
  std::ofstream(file) << "{\n"
                         " \"runs\": [{\n"
                         "  \"id\": \"a\",\n"
                         "  \"controller\": {\"type\": \"pd\",\n"
                         "                 \"params\": {\"kp\": -5}},\n"
                         "  \"initial_state\": {\"q\": [1, 1]},\n"
                         "  \"horizon\": 1, \"log_period\": 0.01, \"integrator\": {\"dt\": 0.001}\n"
                         " }]\n"
                         "}\n";
  try {
    load_suite(file);
    FAIL("the suite was accepted");
  } catch (const InputError& error) {
    CHECK(error.line() == 5);
    CHECK(error.json_path() == "runs[0].controller.params.kp");
    CHECK_THAT(std::string(error.what()),
               Catch::StartsWith(file.string() + ":5: runs[0].controller.params.kp: "));
  }
}
