// What ctrlbench reads and writes, against hostile files and processes: only regular files under
// the limit of their kind are read (a FIFO, a device, a directory or an oversized file is refused
// before it is read), write failures say why, an output folder has one process at a time, a
// suite's plugins load only with consent, a stop request ends a run at a log instant, and the
// progress line counts timeouts apart from errors.
#include <catch2/catch.hpp>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "app/progress_meter.hpp"
#include "core/error.hpp"
#include "core/execute/run_executor.hpp"
#include "core/files/output_lock.hpp"
#include "core/files/text_file.hpp"
#include "core/plugin/plugin_loader.hpp"
#include "core/suite/suite.hpp"
#include "plants/physical_link_check.hpp"
#include "plants/urdf_chain.hpp"
#include "support/test_paths.hpp"

using namespace ctrlbench;

namespace {

constexpr const char* kNotRegular = "not a regular file (it is ";

nlohmann::json pd_suite() {
  return nlohmann::json::parse(R"({"runs": [{"id": "a", "controller": {"type": "pd"},
    "initial_state": {"q": [1, 1]}, "horizon": 1, "log_period": 0.01,
    "integrator": {"dt": 0.001}}]})");
}

}  // namespace

TEST_CASE("input files: a FIFO, a device and a directory are refused before they are read",
          "[errors][input_files]") {
  const auto dir = test::scratch_directory("input-fifo");
  const auto fifo = dir / "pipe.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Were the FIFO opened for reading, the call would block: no writer ever comes.
  CHECK_THROWS_WITH(read_text_file(fifo, FileKind::kSuite),
                    Catch::Contains(std::string(kNotRegular) + "a FIFO)") &&
                        Catch::Contains("allowed: a regular file of at most 16777216 bytes"));
  CHECK_THROWS_WITH(load_suite(fifo), Catch::Contains("a FIFO"));
  CHECK_THROWS_WITH(read_text_file("/dev/zero", FileKind::kModel),
                    Catch::StartsWith("/dev/zero: ") &&
                        Catch::Contains(std::string(kNotRegular) + "a character device)"));
  CHECK_THROWS_WITH(read_text_file(dir, FileKind::kReport),
                    Catch::Contains(std::string(kNotRegular) + "a directory)"));
  CHECK_THROWS_WITH(read_text_file(dir / "absent.json"),
                    Catch::Contains("cannot read: No such file or directory"));
  CHECK_THROWS_WITH(require_regular_file(fifo, FileKind::kPlugin),
                    Catch::Contains("a FIFO") && Catch::Contains("1073741824 bytes (1 GiB)"));
}

TEST_CASE("input files: a file over its kind's limit is refused, a link to a file is read",
          "[errors][input_files]") {
  const auto dir = test::scratch_directory("input-size");
  const auto big = dir / "big.json";
  { std::ofstream(big) << "{}"; }
  // A sparse file: 16 MiB + 1 byte long, no disk used.
  std::filesystem::resize_file(big, (std::uintmax_t{16} << 20U) + 1);
  CHECK_THROWS_WITH(load_suite(big), Catch::Contains("16777217 bytes, more than the limit") &&
                                         Catch::Contains("at most 16777216 bytes (16 MiB)"));
  // The same file is within the limit of a report.
  CHECK(read_text_file(big, FileKind::kReport).size() == (std::size_t{16} << 20U) + 1);

  const auto small = dir / "small.txt";
  { std::ofstream(small) << "three\nlines\nhere\n"; }
  std::filesystem::create_symlink(small, dir / "link.txt");
  CHECK(read_text_file(dir / "link.txt", FileKind::kSuite) == "three\nlines\nhere\n");
  CHECK(max_file_size(FileKind::kResults) > max_file_size(FileKind::kSuite));
}

TEST_CASE("input files: a write never replaces what is not a regular file",
          "[errors][input_files]") {
  const auto dir = test::scratch_directory("write-not-regular");
  const auto fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const auto write = [](const std::filesystem::path& file) {
    write_file_atomically(file, [](std::ostream& out) { out << "{}"; });
  };
  CHECK_THROWS_AS(write(fifo), InputError);
  CHECK_THROWS_WITH(write(fifo),
                    Catch::Contains("exists and is not a regular file (it is a FIFO)"));
  CHECK(std::filesystem::is_fifo(fifo));
  CHECK_THROWS_WITH(write(dir), Catch::Contains("(it is a directory)"));
  const auto target = dir / "target.json";
  write(target);
  std::filesystem::create_symlink(target, dir / "link.json");
  CHECK_THROWS_WITH(write(dir / "link.json"), Catch::Contains("(it is a symbolic link)"));
  CHECK(std::filesystem::is_symlink(dir / "link.json"));
  // A regular file is replaced; a new one is made; a missing folder is named, not created.
  CHECK_NOTHROW(write(target));
  CHECK_NOTHROW(require_output_file(dir / "new.json"));
  CHECK_THROWS_WITH(require_output_file(dir / "missing" / "new.json"),
                    Catch::Contains("does not exist") && Catch::Contains("not created"));
  CHECK_FALSE(std::filesystem::exists(dir / "missing"));
}

TEST_CASE("input files: a write that fails gives the system's reason", "[errors][input_files]") {
  const auto dir = test::scratch_directory("write-fails");
  const auto target = dir / "no_such_folder" / "report.json";
  CHECK_THROWS_WITH(write_file_atomically(target, [](std::ostream& out) { out << "{}"; }),
                    Catch::Contains("cannot create") && Catch::Contains(std::strerror(ENOENT)));
  const auto fine = dir / "report.json";
  write_file_atomically(fine, [](std::ostream& out) { out << "{\"a\": 1}\n"; });
  CHECK(test::file_text(fine) == "{\"a\": 1}\n");
  // No temporary file is left behind.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  CHECK(entries == 1);
}

TEST_CASE("output folder lock: a second holder is refused with the first one's PID",
          "[errors][lock]") {
  const auto dir = test::scratch_directory("lock") / "out";
  {
    const OutputFolderLock first(dir);
    CHECK(std::filesystem::is_directory(dir));
    // flock locks belong to an open file: a second open in this same process conflicts too.
    CHECK_THROWS_WITH(OutputFolderLock(dir),
                      Catch::Contains(dir.string() + " is in use by ctrlbench process " +
                                      std::to_string(::getpid())));
    // Shards share the folder, but not with a whole run.
    CHECK_THROWS_AS(OutputFolderLock(dir, "results-1-of-2"), InputError);
  }
  {
    const OutputFolderLock shard_one(dir, "results-1-of-2");
    const OutputFolderLock shard_two(dir, "results-2-of-2");
    CHECK_THROWS_WITH(OutputFolderLock(dir, "results-1-of-2"), Catch::Contains("is in use"));
    CHECK_THROWS_AS(OutputFolderLock(dir), InputError);
  }
  // Released: free again.
  CHECK_NOTHROW(OutputFolderLock(dir));
}

TEST_CASE("output folder: a dangling symbolic link is named as such", "[errors][lock]") {
  const auto dir = test::scratch_directory("dangling");
  std::filesystem::create_symlink(dir / "nowhere", dir / "out");
  CHECK_THROWS_WITH(OutputFolderLock(dir / "out"),
                    Catch::Contains("a dangling symbolic link") && Catch::Contains("nowhere"));
  CHECK_FALSE(std::filesystem::exists(dir / "nowhere"));
  { std::ofstream(dir / "file") << "x"; }
  CHECK_THROWS_WITH(OutputFolderLock(dir / "file"), Catch::Contains("not a directory"));
}

TEST_CASE("suite plugins: loaded only with consent, never when loading is off",
          "[errors][plugin]") {
  nlohmann::json document = pd_suite();
  document["plugins"] = {CTRLBENCH_TEST_PLUGIN};
  SuiteOptions options;
  CHECK_THROWS_WITH(parse_suite(document, "s.json", options),
                    Catch::StartsWith("s.json: plugins[0]: loading a plugin named by a suite "
                                      "file runs its code") &&
                        Catch::Contains("allowed: pass --allow-suite-plugins"));
  options.load_plugins = false;
  CHECK_THROWS_WITH(parse_suite(document, "s.json", options), Catch::Contains("runs its code"));
  options.allow_suite_plugins = true;
  const std::size_t loaded_before = loaded_plugins().size();
  const Suite suite = parse_suite(document, "s.json", options);
  CHECK(suite.runs.size() == 1);
  CHECK(loaded_plugins().size() == loaded_before);
  REQUIRE_FALSE(suite_plugins_not_loaded().empty());
  CHECK(suite_plugins_not_loaded().back() == CTRLBENCH_TEST_PLUGIN);

  document["plugins"] = {"/dev/zero"};
  CHECK_THROWS_WITH(parse_suite(document, "s.json", options),
                    Catch::Contains("plugins[0]: /dev/zero: not a regular file (it is a character "
                                    "device)"));
}

TEST_CASE("stop request: a run ends at its first log instant and is no result", "[signal]") {
  const Suite suite = parse_suite(pd_suite(), "s.json");
  const std::atomic<bool> stop{true};
  const RunResult stopped = execute_run(suite.runs.front(), &stop);
  CHECK(stopped.status == RunStatus::kInterrupted);
  CHECK(stopped.outcome.end_time == Approx(0.01));  // the log period: the first instant after 0
  CHECK(stopped.metrics.is_null());
  const RunResult whole = execute_run(suite.runs.front());
  CHECK(whole.outcome.end_time == Approx(1.0));
  CHECK(whole.status == RunStatus::kOk);
}

TEST_CASE("progress line: timeouts are counted apart from errors", "[cli][progress]") {
  cli::ProgressCounts counts;
  counts.total = 4;
  counts.done = 4;
  counts.diverged = 1;
  counts.timeouts = 2;
  CHECK(cli::progress_line(counts, 0) == "4/4 runs 100.0 %  diverged 1  timeouts 2");
  counts.errors = 1;
  CHECK(cli::progress_line(counts, 0) == "4/4 runs 100.0 %  diverged 1  timeouts 2  errors 1");
}

TEST_CASE("link physics: real bodies pass, impossible ones are refused with the condition",
          "[urdf][errors]") {
  // A solid box of 2 kg, 0.1 x 0.2 x 0.3 m: I = m/12 (b^2 + c^2), ... about its centre.
  const double m = 2.0, a = 0.1, b = 0.2, c = 0.3;
  const Eigen::Matrix3d box =
      Eigen::Vector3d(m / 12 * (b * b + c * c), m / 12 * (a * a + c * c), m / 12 * (a * a + b * b))
          .asDiagonal();
  CHECK_NOTHROW(require_physical_inertia("f.urdf", "box", m, box));
  // A thin rod (I = m L^2 / 12 about two axes, 0 about its own) meets the triangle inequality
  // with equality.
  const Eigen::Matrix3d rod = Eigen::Vector3d(0.5, 0.5, 0.0).asDiagonal();
  CHECK_NOTHROW(require_physical_inertia("f.urdf", "rod", 6.0, rod));
  // The same box turned 30 degrees about z: off-diagonal terms, the same principal moments.
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.5235987755982988, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CHECK_NOTHROW(require_physical_inertia("f.urdf", "box", m, turn * box * turn.transpose()));

  const Eigen::Matrix3d negative = Eigen::Vector3d(-3, -3, -1).asDiagonal();
  CHECK_THROWS_WITH(require_physical_inertia("f.urdf", "l2", 1.0, negative),
                    Catch::Contains("f.urdf: link 'l2': the inertia tensor is not positive "
                                    "semi-definite"));
  const Eigen::Matrix3d flat = Eigen::Vector3d(1, 1, 3).asDiagonal();
  CHECK_THROWS_WITH(require_physical_inertia("f.urdf", "l2", 1.0, flat),
                    Catch::Contains("triangle inequality"));
  CHECK_THROWS_WITH(require_physical_inertia("f.urdf", "l2", std::nan(""), box),
                    Catch::Contains("mass = nan"));
  CHECK_THROWS_WITH(require_physical_inertia("f.urdf", "l2", 1e308, box),
                    Catch::Contains("mass = 1e+308"));
  CHECK_THROWS_WITH(require_usable_axis("f.urdf", "j2", Eigen::Vector3d::Zero()),
                    Catch::Contains("joint 'j2'") && Catch::Contains("cannot be normalised"));
  CHECK_NOTHROW(require_usable_axis("f.urdf", "j2", Eigen::Vector3d(0, 0, 2)));
}

TEST_CASE("URDF: an impossible link is named, and urdfdom prints nothing of its own",
          "[urdf][errors]") {
  const auto corpus = test::source_path("tests/bad_inputs");
  CHECK_THROWS_WITH(load_urdf_chain(corpus / "urdf_inertia_negative.urdf"),
                    Catch::Contains("link 'l2'") && Catch::Contains("not positive semi-definite"));
  CHECK_THROWS_WITH(load_urdf_chain(corpus / "urdf_axis_zero.urdf"),
                    Catch::Contains("joint 'j2'") && Catch::Contains("cannot be normalised"));
  // urdfdom's own complaint, which console_bridge would print to stderr, is caught: stderr stays
  // empty, and the reason is in the message.
  const auto captured = test::scratch_directory("urdfdom-stderr") / "stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  REQUIRE(file >= 0);
  ::dup2(file, STDERR_FILENO);
  std::string message;
  try {
    load_urdf_chain(corpus / "missing_limit.urdf");
  } catch (const InputError& error) {
    message = error.what();
  }
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  ::close(file);
  CHECK_THAT(message, Catch::Contains("not a valid URDF") && Catch::Contains("limit"));
  CHECK(test::file_text(captured).empty());
}

TEST_CASE("URDF: no '%' reaches urdfdom, as a byte or as a character reference", "[urdf][errors]") {
  // urdfdom 3.0 passes some attribute text to printf as a format; "%n" there would write through
  // a pointer nobody passed. The same arm without the directive loads.
  const auto corpus = test::source_path("tests/bad_inputs");
  const std::string directive = test::file_text(corpus / "urdf_printf_directive.urdf");
  CHECK_THROWS_WITH(
      parse_urdf_chain(directive, "p.urdf"),
      Catch::StartsWith("p.urdf:13: '%' at byte") && Catch::Contains("may not hold '%'"));
  CHECK_THROWS_WITH(load_urdf_chain(corpus / "urdf_character_reference.urdf"),
                    Catch::Contains("urdf_character_reference.urdf:13: a numeric character "
                                    "reference at byte"));
  std::string clean = directive;
  clean.replace(clean.find("%s%s%s%s%s%s%n"), 14, "1");
  const UrdfChain loaded = parse_urdf_chain(clean, "p.urdf");
  CHECK(loaded.chain.getNrOfJoints() == 2);
  CHECK(loaded.chain.getSegment(1).getFrameToTip().p.x() == Approx(1.0));
}
