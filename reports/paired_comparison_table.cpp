#include "reports/paired_comparison_table.hpp"

#include <string>

#include <fmt/format.h>

#include "reports/table_formats.hpp"

namespace ctrlbench {

namespace {

/// The legend that states the method, for a paper's caption.
std::string significance_text(const PairedComparisonOptions& options, std::size_t comparisons) {
  return fmt::format(
      "Paired against {} case by case (common random numbers); difference = controller - "
      "baseline, so a negative difference is lower than the baseline's. Interval: {:g} % "
      "percentile bootstrap of the median difference ({} resamples, seed {}). p: two-sided "
      "Wilcoxon signed-rank test (zero differences dropped; exact null distribution without "
      "ties for up to {} pairs, else the normal approximation with tie and continuity "
      "corrections). p (Holm): Holm-Bonferroni adjustment over the {} comparisons of the table; "
      "rows in bold have p (Holm) <= alpha = {:g}, and significant says which way: better or "
      "worse than the baseline by the metric's declared direction (the sign of r). r: "
      "matched-pairs rank-biserial correlation. An unsettled settling time counts as the run's "
      "horizon, a run that did not finish as worse than any value. A warning names gains whose "
      "tuning did not succeed (the report's provenance: the tuned file).",
      options.baseline, 100.0 * options.level, options.resamples, options.seed, kExactWilcoxonLimit,
      comparisons, options.alpha);
}

}  // namespace

ComparisonTable paired_comparison_table(const std::vector<PairedComparison>& comparisons,
                                        const PairedComparisonOptions& options) {
  ComparisonTable table;
  table.columns = {{"controller", "", false},
                   {"metric", "", false},
                   {"pairs", "", true},
                   {"median difference", "", true},
                   {fmt::format("{:g} % interval", 100.0 * options.level), "", false},
                   {"W+", "", true},
                   {"p", "", true},
                   {"p (Holm)", "", true},
                   {"wins/losses/ties", "", false},
                   {"r", "", true},
                   {"censored", "", true},
                   {"failed", "", true},
                   {"significant", "", false}};
  bool any_warning = false;
  for (const auto& c : comparisons) any_warning = any_warning || !c.warnings.empty();
  if (any_warning) table.columns.push_back({"warning", "", false});
  const auto number = [](double v) { return TableCell{round_for_table(v), v, false}; };
  const auto count = [](std::size_t n) {
    return TableCell{std::to_string(n), static_cast<double>(n), false};
  };
  for (const auto& c : comparisons) {
    const std::string unit = c.metric.unit.empty() ? "" : " " + c.metric.unit;
    table.rows.push_back({{c.controller},
                          {c.metric.name},
                          count(c.pairs),
                          {round_for_table(c.median_difference) + unit, c.median_difference, false},
                          {fmt::format("[{}, {}]{}", round_for_table(c.interval.low),
                                       round_for_table(c.interval.high), unit)},
                          number(c.test.w_plus),
                          number(c.test.p_value),
                          number(c.holm_p),
                          {fmt::format("{}/{}/{}", c.wins, c.losses, c.ties)},
                          number(c.test.rank_biserial),
                          count(c.censored),
                          count(c.failed),
                          {c.significant ? (c.better ? "better" : "worse") : "no"}});
    if (any_warning) table.rows.back().push_back({fmt::format("{}", fmt::join(c.warnings, "; "))});
    table.marked_rows.push_back(c.significant);
    table.row_classes.push_back(c.significant ? (c.better ? "better" : "worse") : "");
  }
  table.legend = significance_text(options, comparisons.size());
  return table;
}

}  // namespace ctrlbench
