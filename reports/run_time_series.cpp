#include "reports/run_time_series.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/files/text_file.hpp"

namespace ctrlbench {
namespace {

/// The file of `relative` inside `directory`, or InputError when it would lie elsewhere.
std::filesystem::path inside_folder(const std::filesystem::path& report_directory,
                                    const std::string& relative) {
  const std::filesystem::path directory =
      report_directory.empty() ? std::filesystem::path(".") : report_directory;
  const std::filesystem::path path(relative);
  const auto refuse = [&](const std::string& why) {
    return InputError((directory / path).string(), "timeseries",
                      fmt::format("{}; allowed: a path inside the report's folder", why));
  };
  if (path.empty() || path.is_absolute()) throw refuse("not a relative path");
  for (const auto& part : path) {
    if (part == "..") throw refuse("the path leaves the folder through \"..\"");
  }
  std::error_code ec;
  const auto folder = std::filesystem::weakly_canonical(directory, ec);
  const auto file = std::filesystem::weakly_canonical(directory / path, ec);
  if (ec) throw refuse("cannot resolve the path: " + ec.message());
  const auto [end, at] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  if (end != folder.end()) throw refuse("a symbolic link leads out of the folder");
  (void)at;
  return directory / path;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

}  // namespace

const std::vector<double>* RunTimeSeries::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &columns[i];
  }
  return nullptr;
}

std::size_t RunTimeSeries::joint_count(const std::string& prefix) const {
  std::size_t count = 0;
  while (column(prefix + std::to_string(count + 1)) != nullptr) ++count;
  return count;
}

RunTimeSeries read_run_time_series(const std::filesystem::path& report_directory,
                                   const std::string& relative) {
  const auto file = inside_folder(report_directory, relative);
  const std::string text = read_text_file(file);
  RunTimeSeries out;
  std::string_view rest(text);
  int line_number = 0;
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest = newline == std::string_view::npos ? std::string_view() : rest.substr(newline + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    const auto cells = split(line);
    if (line_number == 1) {
      for (const auto cell : cells) out.names.emplace_back(cell);
      out.columns.resize(cells.size());
      continue;
    }
    if (cells.size() != out.names.size()) {
      throw InputError(file.string(), "",
                       fmt::format("{} cells in a row; allowed: {}, one per column of the header",
                                   cells.size(), out.names.size()),
                       line_number);
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double value = 0.0;
      const auto [end, error] =
          std::from_chars(cells[c].data(), cells[c].data() + cells[c].size(), value);
      if (error != std::errc() || end != cells[c].data() + cells[c].size()) {
        throw InputError(
            file.string(), "",
            fmt::format("column {}: \"{}\" is not a number; allowed: a decimal number, inf, nan",
                        out.names[c], std::string(cells[c].substr(0, 40))),
            line_number);
      }
      out.columns[c].push_back(value);
    }
  }
  if (out.names.empty() || out.column("t") == nullptr) {
    throw InputError(file.string(), "", "no column t; allowed: a run's CSV as ctrlbench writes it",
                     1);
  }
  return out;
}

}  // namespace ctrlbench
