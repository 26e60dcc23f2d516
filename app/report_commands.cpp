// `ctrlbench table` (and `ctrlbench compare`, its paired statistics) and `ctrlbench diff`: a
// report turned into a comparison table, and two reports compared metric by metric.
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/app.hpp"
#include "app/command_line.hpp"
#include "app/commands.hpp"
#include "core/run/file_output.hpp"
#include "core/run/run_api.hpp"
#include "core/support/nearest_name.hpp"
#include "core/support/printable_text.hpp"
#include "reports/budget_front.hpp"
#include "reports/comparison_table.hpp"
#include "reports/convergence_figure.hpp"
#include "reports/figures/figure_files.hpp"
#include "reports/figures/report_figures.hpp"
#include "reports/paired_comparison_table.hpp"
#include "reports/report_diff.hpp"
#include "reports/report_file.hpp"
#include "reports/table_formats.hpp"
#include "reports/tuning_table.hpp"
#include "reports/web/tuning_page.hpp"
#include "reports/web/web_page.hpp"

namespace ctrlbench::cli {

namespace {

/// Runs `body`, turning bad input into exit 2. load_report checks every member these commands
/// read, so a JSON exception here is a gap in that check: it is still an error about the input,
/// never an abort.
template <typename Body>
int refusing_bad_input(std::ostream& err, const Body& body) {
  try {
    return body();
  } catch (const InputError& error) {
    fmt::print(err, "error: {}\n", error.what());
  } catch (const nlohmann::json::exception& error) {
    fmt::print(err, "error: the report has a value of an unexpected type or shape: {}\n",
               printable(error.what()));
  }
  return kInvalidInput;
}

}  // namespace

int table_command(const TableOptions& options, std::ostream& out, std::ostream& err) {
  return refusing_bad_input(err, [&] {
    // Before the table is made: a --out that names a FIFO, a device or a missing folder.
    if (!options.output_file.empty()) require_output_file(options.output_file);
    // The format option's check (app.cpp) admits only the table's names.
    const TableFormat format = *value_named(kTableFormatNames, options.format);
    const auto emit = [&](std::string table_text) {
      if (options.format == "latex" && options.latex_document) {
        table_text = latex_document(table_text);
      }
      if (options.output_file.empty()) {
        fmt::print(out, "{}", table_text);
      } else {
        write_file_atomically(options.output_file, [&](std::ostream& file) { file << table_text; });
        fmt::print(err, "table: {}\n", options.output_file);
      }
      return kSuccess;
    };
    // A tuned.json gives the held-out comparison of `ctrlbench tune` (docs/tuning.md).
    if (const auto tuned = load_tuning_result(options.report_file)) {
      // A tuned.json holds each controller's aggregates, not the per-case values a paired
      // comparison pairs: --baseline cannot be honoured, so it is not ignored either.
      if (!options.baseline.empty()) {
        throw InputError(options.report_file, "",
                         "a tuned.json has no per-case values to pair with a baseline; allowed: "
                         "the report.json of `ctrlbench run SUITE --params` this file, compared "
                         "with --baseline, or `ctrlbench table` of this file without it");
      }
      return emit(render_tuning_tables(*tuned, format, options.section));
    }
    const nlohmann::json report = load_report(options.report_file);
    const auto metrics = parse_metric_columns(options.metrics, options.metrics_option);
    if (!options.baseline.empty()) {
      PairedComparisonOptions paired;
      paired.baseline = options.baseline;
      paired.metrics = metrics;
      paired.alpha = options.alpha;
      paired.level = options.level;
      paired.resamples = options.resamples;
      paired.seed = options.seed;
      try {
        return emit(render_table(
            paired_comparison_table(paired_comparisons(report, paired), paired), format));
      } catch (const InputError& error) {
        throw error.in_file(options.report_file);
      }
    }
    // The option's check (app.cpp) admits only the table's names and "auto".
    const TableRows rows =
        options.rows == "auto"
            ? automatic_table_rows(report)
            : value_named(kTableRowsNames, options.rows).value_or(TableRows::kRuns);
    return emit(render_table(build_comparison_table(report, metrics, rows), format));
  });
}

int diff_command(const DiffOptions& options, std::ostream& out, std::ostream& err) {
  return refusing_bad_input(err, [&] {
    const nlohmann::json old_report = load_report(options.old_report);
    const nlohmann::json new_report = load_report(options.new_report);
    const auto metrics = parse_metric_columns(options.metrics, "--metrics");
    const ReportDiff diff = diff_reports(old_report, new_report, metrics, options.tolerance);
    fmt::print(out, "{}", render_diff(diff, options.tolerance));
    return diff.regressions == 0 ? kSuccess : kRunFailed;
  });
}

namespace {

std::filesystem::path or_default(const std::string& given, const std::filesystem::path& fallback) {
  return given.empty() ? fallback : std::filesystem::path(given);
}

}  // namespace

namespace {

/// `tuned` := the tuned.json in `file`, or nullopt for a report; a bad file is refused (exit 2).
int read_if_tuning_result(const std::string& file, std::optional<TunedFile>& tuned,
                          std::ostream& err) {
  return refusing_bad_input(err, [&] {
    tuned = load_tuning_result(file);
    return kSuccess;
  });
}

}  // namespace

int plot_command(const PlotOptions& options, std::ostream& out, std::ostream& err) {
  // Everything is read and drawn before the folder is touched: a bad file, metric or format is
  // refused with nothing written.
  std::optional<TunedFile> tuned;
  if (const int checked = read_if_tuning_result(options.report, tuned, err); checked != kSuccess) {
    return checked;
  }
  return refusing_bad_input(err, [&] {
    const std::vector<FigureFormat> formats = parse_figure_formats(options.formats, "--formats");
    std::vector<std::pair<std::string, std::string>> drawings;  // file name, SVG
    if (tuned) {
      if (!options.metrics.empty()) {
        throw InputError("", "--metrics",
                         "a tuning's figures are its convergence and fronts, which have no metric "
                         "to choose; allowed: --metrics with a report.json (the box plots of its "
                         "sweeps)");
      }
      for (const auto& front : budget_front_ids(*tuned)) {
        drawings.emplace_back("front-" + front, budget_front_svg(*tuned, front));
      }
      for (const auto& [file, svg] : tuning_convergence_figures(*tuned)) {
        drawings.emplace_back(std::filesystem::path(file).stem().string(), svg);
      }
    } else {
      const nlohmann::json report = load_report(options.report);
      ReportFigures figures = report_figures(
          report, folder_of(options.report),
          options.metrics.empty() ? std::vector<MetricColumn>()
                                  : parse_metric_columns(options.metrics, "--metrics"));
      for (const auto& problem : figures.problems) fmt::print(err, "warning: {}\n", problem);
      for (auto& figure : figures.figures) {
        drawings.emplace_back(std::move(figure.name), std::move(figure.svg));
      }
    }
    const auto dir = or_default(options.out, folder_of(options.report) / "figures");
    std::filesystem::create_directories(dir);
    const OutputFolderLock lock(dir);
    for (const auto& [name, svg] : drawings) {
      for (const auto& file : write_figure_files(dir, name, svg, formats)) {
        fmt::print(out, "{}\n", file.string());
      }
    }
    return kSuccess;
  });
}

namespace {

/// `ctrlbench html DIR/tuned.json`: the tuning's page, DIR/index.html by default.
int tuning_page_command(const TunedFile& tuned, const std::string& tuned_file,
                        const std::string& output_directory, std::ostream& out, std::ostream& err) {
  return refusing_bad_input(err, [&] {
    const auto dir = or_default(output_directory, folder_of(tuned_file));
    const std::string page = render_tuning_page(tuned);
    const OutputFolderLock lock(dir);
    write_file_atomically(dir / "index.html", [&](std::ostream& file) { file << page; });
    fmt::print(out, "web page: {}\n", (dir / "index.html").string());
    return kSuccess;
  });
}

}  // namespace

int html_command(const std::string& report_file, const std::string& output_directory,
                 std::ostream& out, std::ostream& err) {
  std::optional<TunedFile> tuned;
  if (const int checked = read_if_tuning_result(report_file, tuned, err); checked != kSuccess) {
    return checked;
  }
  if (tuned) return tuning_page_command(*tuned, report_file, output_directory, out, err);
  nlohmann::json report;
  if (const int checked = refusing_bad_input(err,
                                             [&] {
                                               report = load_report(report_file);
                                               return kSuccess;
                                             });
      checked != kSuccess) {
    return checked;
  }
  const auto dir = or_default(output_directory, folder_of(report_file));
  std::optional<OutputFolderLock> folder_lock;
  if (const int locked = refusing_bad_input(err,
                                            [&] {
                                              folder_lock.emplace(dir);
                                              return kSuccess;
                                            });
      locked != kSuccess) {
    return locked;
  }
  WebPage page;
  if (const int rendered = refusing_bad_input(err,
                                              [&] {
                                                page =
                                                    render_web_page(report, folder_of(report_file));
                                                return kSuccess;
                                              });
      rendered != kSuccess) {
    return rendered;
  }
  for (const auto& warning : page.warnings) fmt::print(err, "warning: {}\n", warning);
  const auto index = dir / "index.html";
  write_file_atomically(index, page.html);
  fmt::print(out, "web page: {}\n", index.string());
  return kSuccess;
}

namespace {

/// --seed: a whole number >= 0 (CLI11 reads "-1" into an unsigned as 2^64 - 1).
const CLI::Validator kWholeNumber(
    [](const std::string& text) {
      const std::string largest = "18446744073709551615";  // 2^64 - 1
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          text.size() > largest.size() || (text.size() == largest.size() && text > largest)) {
        return fmt::format("'{}' is not a seed; allowed: a whole number 0 <= SEED < 2^64",
                           printable_excerpt(text));
      }
      return std::string();
    },
    "0 <= SEED < 2^64");

/// Paired statistics against a baseline (docs/statistics.md): `table --baseline NAME` and
/// `compare`, which is the same table with the metrics named one by one.
void add_paired_statistics_options(CLI::App& command, TableOptions& options) {
  command.add_option("--alpha", options.alpha, "significance level of the Holm-adjusted p")
      ->check(CLI::Range(1e-9, 0.5))
      ->capture_default_str();
  command.add_option("--level", options.level, "confidence level of the bootstrap interval")
      ->check(CLI::Range(0.5, 0.9999))
      ->capture_default_str();
  command.add_option("--resamples", options.resamples, "bootstrap resamples")
      ->check(CLI::Range(std::size_t{100}, std::size_t{1000000}))
      ->capture_default_str();
  command.add_option("--seed", options.seed, "seed of the bootstrap's draws")
      ->check(kWholeNumber)
      ->capture_default_str();
}

}  // namespace

void register_report_commands(CommandLine& line) {
  auto options = std::make_shared<TableOptions>();
  options->metrics = default_metric_list();
  CLI::App& table = line.add("table", "print a comparison table of a report", [options, &line] {
    return table_command(*options, line.out, line.err);
  });
  table.add_option("report", options->report_file, "report.json written by ctrlbench run")
      ->required();
  table
      .add_option("--format", options->format,
                  "md (Markdown), csv, latex (booktabs), json or html (a <table>): " +
                      join_names(names_of(kTableFormatNames)))
      ->check(CLI::IsMember(names_of(kTableFormatNames)))
      ->capture_default_str();
  table
      .add_option("--rows", options->rows,
                  "runs, controllers (runs aggregated), groups (a sweep's aggregates), or auto: "
                  "groups for a report with sweeps, else controllers when there are several")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = names_of(kTableRowsNames);
        names.emplace_back("auto");
        return names;
      }()))
      ->capture_default_str();
  table
      .add_option("--metrics", options->metrics,
                  "comma-separated: " + join_names(metric_column_names()))
      ->capture_default_str();
  table.add_option("--out", options->output_file, "write the table to this file");
  table.add_flag("--latex-document", options->latex_document,
                 "with --format latex: a whole document (article, booktabs) that compiles alone");
  table.add_option("--section", options->section,
                   "of a tuned.json with several tuning sections: the table of this one");
  table.add_option("--baseline", options->baseline,
                   "paired statistics of every other controller against this one over a "
                   "sweep's common cases, per metric of --metrics (as ctrlbench compare)");
  add_paired_statistics_options(table, *options);

  auto compared = std::make_shared<TableOptions>();
  auto compared_metrics = std::make_shared<std::vector<std::string>>();
  CLI::App& compare = line.add(
      "compare",
      "paired statistics over a sweep's common cases: every controller against a baseline, per "
      "metric (median difference, bootstrap interval, Wilcoxon, Holm; docs/statistics.md)",
      [compared, compared_metrics, &line] {
        compared->metrics = fmt::format("{}", fmt::join(*compared_metrics, ","));
        compared->metrics_option = "--metric";
        return table_command(*compared, line.out, line.err);
      });
  compare.add_option("report", compared->report_file, "report.json of a suite with sweeps")
      ->required();
  compare.add_option("--baseline", compared->baseline, "the controller to compare against")
      ->required();
  compare
      .add_option("--metric", *compared_metrics,
                  "a metric to compare on (repeatable): " + join_names(metric_column_names()))
      ->required();
  compare
      .add_option("--format", compared->format,
                  "md, csv, latex, json or html, as for ctrlbench table")
      ->check(CLI::IsMember(names_of(kTableFormatNames)))
      ->capture_default_str();
  compare.add_option("--out", compared->output_file, "write the table to this file");
  compare.add_flag("--latex-document", compared->latex_document,
                   "with --format latex: a whole document that compiles alone");
  add_paired_statistics_options(compare, *compared);

  auto diffed = std::make_shared<DiffOptions>();
  diffed->metrics = default_metric_list();
  CLI::App& diff = line.add(
      "diff", "compare two reports run by run; exit 1 when a metric got worse than the tolerance",
      [diffed, &line] { return diff_command(*diffed, line.out, line.err); });
  diff.add_option("old", diffed->old_report, "the reference report")->required();
  diff.add_option("new", diffed->new_report, "the report to check")->required();
  diff.add_option("--tolerance", diffed->tolerance,
                  "relative increase allowed before a metric counts as worse")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  diff.add_option("--metrics", diffed->metrics, "comma-separated metric names")
      ->capture_default_str();

  auto figures = std::make_shared<PlotOptions>();
  CLI::App& plot =
      line.add("plot",
               "draw a report's or a tuning's figures as SVG, PDF and PNG (the web "
               "page's figure model)",
               [figures, &line] { return plot_command(*figures, line.out, line.err); });
  plot.add_option("report", figures->report, "report.json of ctrlbench run, or tuned.json")
      ->required();
  plot.add_option("--out", figures->out, "output directory (default: the report's figures/)");
  plot.add_option("--metrics", figures->metrics,
                  "comma-separated metrics of the sweeps' box plots (default: the tables' "
                  "columns and the tuned objective's metrics)");
  plot.add_option("--formats", figures->formats, "comma-separated, of svg, pdf and png")
      ->capture_default_str();

  // "report" names report.json only; the page's command is "html" ("report" still works).
  struct PageOptions {
    std::string report, out;
  };
  auto page = std::make_shared<PageOptions>();
  CLI::App& html = line.add(
      "html", "write DIR/index.html: provenance, tables, figures and every run, in one page",
      [page, &line] { return html_command(page->report, page->out, line.out, line.err); });
  html.alias("report");
  html.add_option("report", page->report, "report.json written by ctrlbench run")->required();
  html.add_option("--out", page->out, "output directory (default: the report's)");
}

}  // namespace ctrlbench::cli
