#include "reports/figure_script.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') {
      out += "'\\''";
    } else {
      out += ch;
    }
  }
  out += '\'';
  return out;
}

std::string python() {
  if (const char* given = std::getenv("CTRLBENCH_PYTHON")) return given;
  std::error_code ec;
  if (std::filesystem::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}

std::filesystem::path script() {
  if (const char* given = std::getenv("CTRLBENCH_PLOT_SCRIPT")) return given;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto installed = exe.parent_path().parent_path() / "share/ctrlbench/plot_report.py";
    if (std::filesystem::exists(installed, ec)) return installed;
  }
  return std::filesystem::path(CTRLBENCH_SOURCE_DIR) / "reports/plot_report.py";
}

/// Runs a shell command; returns its exit status and standard output.
std::pair<int, std::string> capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {-1, {}};
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get()) != nullptr) {
    output += buffer.data();
  }
  const int status = pclose(pipe.release());
  return {status, output};
}

}  // namespace

FigureRun draw_figures(const std::filesystem::path& report, const std::filesystem::path& out_dir,
                       const nlohmann::json& sweeps) {
  FigureRun run;
  const std::string py = python();
  if (capture(shell_quote(py) + " -c 'import matplotlib' 2>/dev/null").first != 0) {
    run.problem = fmt::format(
        "matplotlib is not available to {}: install it with `sudo apt-get install "
        "python3-matplotlib` (or run bash .ci/bootstrap), or point CTRLBENCH_PYTHON at a Python "
        "that has it",
        py);
    return run;
  }
  const auto plot = script();
  std::error_code ec;
  if (!std::filesystem::exists(plot, ec)) {
    run.problem = fmt::format("the plotting script {} is missing", plot.string());
    return run;
  }
  // The box plots' numbers (reports/sweep_figure_data.hpp) reach the script through a private
  // temporary file, removed when the script ends.
  std::string sweeps_file =
      (std::filesystem::temp_directory_path() / "ctrlbench-sweeps-XXXXXX").string();
  const int descriptor = mkstemp(sweeps_file.data());
  if (descriptor < 0) {
    run.problem =
        fmt::format("cannot make a temporary file in {}: {}",
                    std::filesystem::temp_directory_path().string(), std::strerror(errno));
    return run;
  }
  const std::string text = sweeps.dump();
  bool written = true;
  for (std::size_t done = 0; written && done < text.size();) {
    const ssize_t n = ::write(descriptor, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    written = n > 0;
    if (written) done += static_cast<std::size_t>(n);
  }
  written = ::close(descriptor) == 0 && written;
  if (!written) {
    std::filesystem::remove(sweeps_file, ec);
    run.problem = fmt::format("cannot write the temporary file {}", sweeps_file);
    return run;
  }
  const auto [status, output] = capture(fmt::format(
      "{} {} {} --out {} --sweeps {} 2>&1", shell_quote(py), shell_quote(plot.string()),
      shell_quote(report.string()), shell_quote(out_dir.string()), shell_quote(sweeps_file)));
  std::filesystem::remove(sweeps_file, ec);
  if (status != 0) {
    run.problem = fmt::format("{} failed:\n{}", plot.string(), output);
    return run;
  }
  std::stringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) run.files.emplace_back(line);
  }
  run.ok = true;
  return run;
}

}  // namespace ctrlbench
