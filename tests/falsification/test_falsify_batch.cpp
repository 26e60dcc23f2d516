// A falsification as a batch, through the command: the result is the same bytes on one thread
// or several, in shards joined by --merge, or resumed from a history cut by a kill; a history or
// shard edited, foreign or missing is refused with its file; the web page and the table show
// what falsified.json says. The independent check throughout is the uninterrupted falsification
// on one thread, whose outcome the other tests in this folder check against known answers.
#include <catch2/catch.hpp>

#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "app/app.hpp"
#include "core/batch/shard_files.hpp"
#include "falsification/falsification_api.hpp"
#include "reports/table_formats.hpp"
#include "support/cli_command.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;
using Json = nlohmann::json;

namespace {

/// Three nominal runs (computed torque at three stiffnesses) and two requirements: six jobs,
/// each a CRS2 search with two replicates and its random baseline, so that threads run
/// searches at the same time.
std::string batch_suite(const std::filesystem::path& dir) {
  const Json suite = {
      {"name", "falsify-batch"},
      {"sweeps",
       {{{"id", "cases"},
         {"run",
          {{"controller", {{"type", "computed-torque"}, {"params", {{"kp", 100}, {"kd", 20}}}}},
           {"reference",
            {{"type", "sinusoid"},
             {"params", {{"offset", {0.5, 0.5}}, {"amplitude", 0.0}, {"frequency", 0.0}}}}},
           {"disturbance", {{"type", "none"}}},
           {"initial_state", {{"q", {0.5, 0.5}}, {"dq", {0, 0}}}},
           {"horizon", 1.0},
           {"log_period", 0.002},
           {"integrator", {{"dt", 0.002}}}}},
         {"grid", {{{"path", "controller.params.kp"}, {"values", {64, 100, 144}}}}}}}},
      {"falsify",
       {{"sweep", "cases"},
        {"requirements",
         {{{"metric", "settling_time@0.01"}, {"at_most", 0.6}},
          {{"metric", "peak_torque"}, {"at_most", 150}}}},
        {"axes",
         {{{"path", "initial_state.q"}, {"low", -1}, {"high", 1}, {"apply", "add"}},
          {{"path", "initial_state.dq[0]"}, {"low", -1}, {"high", 1}, {"apply", "add"}}}},
        {"search", {{"global_evaluations", 30}, {"local_evaluations", 10}, {"replicates", 2}}}}}};
  const auto file = dir / "suite.json";
  std::ofstream(file) << suite.dump(1);
  return file.string();
}

test::CommandResult falsify(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"falsify"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::ctrlbench_command(args);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t end = text.find('\n', from);
    lines.push_back(text.substr(from, end - from));
    if (end == std::string::npos) break;
    from = end + 1;
  }
  return lines;
}

}  // namespace

TEST_CASE("falsify batch: NLopt's random numbers are per thread, so concurrent searches agree",
          "[falsification]") {
  // What --jobs rests on: two CRS2 runs from two seeds, on two threads at once, ask for the same
  // points as each alone. A state shared between threads would interleave the draws.
  const auto points_of = [](unsigned seed) {
    std::vector<double> asked;
    nlopt::opt optimizer(nlopt::GN_CRS2_LM, 3);
    optimizer.set_lower_bounds(std::vector<double>(3, -2.0));
    optimizer.set_upper_bounds(std::vector<double>(3, 2.0));
    optimizer.set_maxeval(3000);
    optimizer.set_min_objective(
        [](unsigned n, const double* x, double*, void* data) {
          auto& out = *static_cast<std::vector<double>*>(data);
          double f = 0.0;
          for (unsigned i = 0; i < n; ++i) {
            out.push_back(x[i]);
            f += (x[i] - 0.3) * (x[i] - 0.3) + 0.1 * std::sin(7.0 * x[i]);
          }
          return f;
        },
        &asked);
    nlopt::srand(seed);
    std::vector<double> x(3, 0.0);
    double value = 0.0;
    optimizer.optimize(x, value);
    return asked;
  };
  const std::vector<double> alone_1 = points_of(1), alone_2 = points_of(2);
  REQUIRE(alone_1 != alone_2);
  std::vector<double> together_1, together_2;
  std::thread first([&] { together_1 = points_of(1); });
  std::thread second([&] { together_2 = points_of(2); });
  first.join();
  second.join();
  CHECK(together_1 == alone_1);
  CHECK(together_2 == alone_2);
}

TEST_CASE("falsify batch: threads, shards and a resumed history give the same bytes",
          "[falsification][cli][batch]") {
  const auto dir = test::scratch_directory("falsify-batch");
  const std::string suite = batch_suite(dir);
  const auto whole = dir / "whole";
  const auto first = falsify({suite, "--out", whole.string(), "-j", "1"});
  INFO(first.err);
  REQUIRE(first.code == cli::kSuccess);
  const std::string falsified = test::file_text(whole / "falsified.json");
  const Json document = Json::parse(falsified);
  REQUIRE(document.at("sections")[0].at("jobs").size() == 6);
  // Computed torque at kp = 100, kd = 20 settles from 1 rad into 0.01 rad in 0.66 s: the bound
  // 0.6 s breaks, so the counterexamples and the page have something to show.
  REQUIRE(std::filesystem::exists(whole / "counterexamples.json"));
  const std::string history = test::file_text(whole / "history.jsonl");

  SECTION("four threads") {
    const auto threads = dir / "threads";
    REQUIRE(falsify({suite, "--out", threads.string(), "-j", "4", "-q"}).code == cli::kSuccess);
    CHECK(test::file_text(threads / "falsified.json") == falsified);
    CHECK(test::file_text(threads / "index.html") == test::file_text(whole / "index.html"));
    // The cases are the same; only their order between jobs depends on the threads.
    std::vector<std::string> a = lines_of(test::file_text(threads / "history.jsonl"));
    std::vector<std::string> b = lines_of(history);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    CHECK(a == b);
  }

  SECTION("three shards, merged") {
    const auto shards = dir / "shards";
    for (const char* shard : {"1/3", "3/3", "2/3"}) {
      const auto part = falsify({suite, "--out", shards.string(), "--shard", shard, "-q"});
      INFO(part.err);
      REQUIRE(part.code == cli::kSuccess);
    }
    CHECK_FALSE(std::filesystem::exists(shards / "falsified.json"));
    const auto merged = falsify({suite, "--out", shards.string(), "--merge"});
    INFO(merged.err);
    REQUIRE(merged.code == cli::kSuccess);
    CHECK(test::file_text(shards / "falsified.json") == falsified);
    CHECK(test::file_text(shards / "counterexamples.json") ==
          test::file_text(whole / "counterexamples.json"));
    CHECK(test::file_text(shards / "falsified.md") == test::file_text(whole / "falsified.md"));
    // Job by job in the plan's order: the history one thread writes.
    CHECK(test::file_text(shards / "history.jsonl") == history);
  }

  SECTION("a history cut by a kill, resumed") {
    const auto resumed = dir / "resumed";
    std::filesystem::create_directories(resumed);
    const std::vector<std::string> lines = lines_of(history);
    REQUIRE(lines.size() > 200);
    {
      // The header and 150 cases, then half a line: what a SIGKILL mid-write leaves.
      std::ofstream cut(resumed / "history.jsonl");
      for (std::size_t k = 0; k <= 150; ++k) cut << lines[k] << '\n';
      cut << lines[151].substr(0, lines[151].size() / 2);
    }
    const auto refused = falsify({suite, "--out", resumed.string(), "-q"});
    CHECK(refused.code == cli::kInvalidInput);
    CHECK_THAT(refused.err, Catch::Contains("holds the history of an interrupted falsification") &&
                                Catch::Contains("--resume"));
    const auto again = falsify({suite, "--out", resumed.string(), "--resume", "-j", "1"});
    INFO(again.err);
    REQUIRE(again.code == cli::kSuccess);
    CHECK_THAT(again.out, Catch::Contains("cases from the history"));
    CHECK(test::file_text(resumed / "falsified.json") == falsified);
    CHECK(test::file_text(resumed / "history.jsonl") == history);
  }

  SECTION("an edited or foreign history is refused, and nothing runs") {
    const auto edited = dir / "edited";
    std::filesystem::create_directories(edited);
    std::vector<std::string> lines = lines_of(history);
    Json record = Json::parse(lines[5]);
    record["case"]["check"]["margin"] = -1.0;  // a forged violation
    lines[5] = record.dump();
    {
      std::ofstream out(edited / "history.jsonl");
      for (std::size_t k = 0; k < 40; ++k) out << lines[k] << '\n';
    }
    const auto refused = falsify({suite, "--out", edited.string(), "--resume", "-q"});
    CHECK(refused.code == cli::kInvalidInput);
    CHECK_THAT(refused.err, Catch::Contains("history.jsonl:6: sha256: the record does not match "
                                            "its checksum"));
    CHECK_FALSE(std::filesystem::exists(edited / "falsified.json"));
    // A history of the header alone resumes from nothing; the same selection spelled out is
    // the same falsification.
    const auto foreign = dir / "foreign";
    std::filesystem::create_directories(foreign);
    std::ofstream(foreign / "history.jsonl") << lines[0] << '\n';
    const auto spelled = falsify({suite, "--out", foreign.string(), "--resume", "--controllers",
                                  "computed-torque", "--sections", "falsify", "-q", "-j", "1"});
    CHECK(spelled.code == cli::kSuccess);
    CHECK(test::file_text(foreign / "falsified.json") == falsified);
    // A history of other runs: its header is not this falsification's.
    const Json header = Json::parse(lines[0]);
    Json changed = header;
    changed["run_hash"] = std::string(64, '0');
    std::ofstream(foreign / "history.jsonl") << changed.dump() << '\n';
    std::filesystem::remove(foreign / "falsified.json");
    const auto mismatched = falsify({suite, "--out", foreign.string(), "--resume", "-q"});
    CHECK(mismatched.code == cli::kInvalidInput);
    CHECK_THAT(mismatched.err, Catch::Contains("history.jsonl:1: it is not the history of this "
                                               "falsification"));
  }

  SECTION("--merge refuses a missing, edited or foreign shard") {
    const auto shards = dir / "bad-shards";
    REQUIRE(falsify({suite, "--out", shards.string(), "--shard", "1/2", "-q"}).code ==
            cli::kSuccess);
    const auto missing = falsify({suite, "--out", shards.string(), "--merge", "-q"});
    CHECK(missing.code == cli::kInvalidInput);
    CHECK_THAT(missing.err, Catch::Contains("shards 2/2 have not finished"));
    REQUIRE(falsify({suite, "--out", shards.string(), "--shard", "2/2", "-q"}).code ==
            cli::kSuccess);
    const auto shard_file = shards / "falsified-1-of-2.json";
    const Json written = Json::parse(test::file_text(shard_file));
    const auto merge_refused = [&](const Json& shard, const std::string& expected) {
      std::ofstream(shard_file) << shard.dump(1) << '\n';
      const auto merged = falsify({suite, "--out", shards.string(), "--merge", "-q"});
      CHECK(merged.code == cli::kInvalidInput);
      CHECK_THAT(merged.err, Catch::Contains("falsified-1-of-2.json") && Catch::Contains(expected));
      CHECK_FALSE(std::filesystem::exists(shards / "falsified.json"));
    };
    Json forged = written;
    forged["jobs"][0]["result"]["searches"][0]["cases"][0]["check"]["margin"] = -5.0;
    merge_refused(forged, "sha256: the shard does not match its checksum");
    // A worst case beyond the cases, under a recomputed checksum: refused before it is read.
    Json reshaped = written;
    reshaped["jobs"][0]["result"]["searches"][0]["worst"] = 100000;
    reshaped["sha256"] = shard_document_checksum(reshaped);
    merge_refused(reshaped, "an outcome whose indices are not of its cases");
    Json moved = written;
    moved["falsification"]["suite_sha256"] = std::string(64, '0');
    moved["sha256"] = shard_document_checksum(moved);
    merge_refused(moved, "it is not a shard of this falsification");
    const auto together = falsify({suite, "--out", shards.string(), "--merge", "--resume", "-q"});
    CHECK(together.code == cli::kInvalidInput);
    CHECK_THAT(together.err, Catch::Contains("--merge: not together with --resume"));
  }
}

TEST_CASE("falsify batch: the page and the table show each job's worst case",
          "[falsification][cli][web]") {
  const auto dir = test::scratch_directory("falsify-page");
  const std::string suite = batch_suite(dir);
  const auto out = dir / "out";
  REQUIRE(falsify({suite, "--out", out.string(), "-q"}).code == cli::kSuccess);
  const Json falsified = Json::parse(test::file_text(out / "falsified.json"));
  const std::string page = test::file_text(out / "index.html");
  const std::string table = test::file_text(out / "falsified.md");
  for (const auto& job : falsified.at("sections")[0].at("jobs")) {
    const std::string name =
        job.at("run").get<std::string>() + ": " + job.at("requirement").get<std::string>();
    // Per job: its tracking error with the band and the bound, its torque, its convergence.
    CHECK_THAT(page, Catch::Contains(html_escape(name) + ": e_j of the worst case") &&
                         Catch::Contains(html_escape(name) + ": u_j of the worst case") &&
                         Catch::Contains(html_escape(name) + ": the lowest margin after each run"));
    const Json& counterexample = job.at("worst").at("counterexample");
    if (counterexample.is_string()) {
      CHECK_THAT(page, Catch::Contains("--only " + counterexample.get<std::string>()));
      CHECK_THAT(table, Catch::Contains("| " + counterexample.get<std::string>() + " |"));
    }
    // Each random replicate's convergence, as the search's: one margin per run.
    for (const auto& replicate : job.at("random").at("replicates")) {
      CHECK(replicate.at("convergence").size() == replicate.at("evaluations").get<std::size_t>());
    }
  }
  CHECK_THAT(table, Catch::Contains("| cases.64 | settling_time@0.01 <= 0.6 |"));
}
