// The held-out comparison of a tuned.json (`ctrlbench tune`) as a table per tuning section: per
// controller a row
// with its tuned gains and a row with its default gains, each with the training objective (the
// tuned row), the test objective, how many test cases broke each budget and by how much at
// worst, and the mean of each held-out metric on the test cases (a settling time over the
// cases that settled, with their count). The best value among the tuned rows of the
// controllers whose tuning met the budget is marked.
#pragma once

#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "reports/comparison_table.hpp"
#include "reports/table_formats.hpp"

namespace ctrlbench {

/// Whether `document` is a tuned.json rather than a report.
bool is_tuning_result(const nlohmann::json& document);

/// The tuned.json in `file` (a regular file under the report size limit), or nullopt when the
/// file holds anything else: a report, or text that is not JSON, which the report reader then
/// refuses with its own message.
std::optional<nlohmann::json> load_tuning_result(const std::filesystem::path& file);

/// A number of tuned.json, or NaN for null (a failed case) and anything else.
double json_number_or_nan(const nlohmann::json& value);

/// Its table cell: rounded for people, "-" for null.
TableCell json_number_cell(const nlohmann::json& value);

/// One section's table (an entry of tuned.json's "sections").
ComparisonTable tuning_comparison_table(const nlohmann::json& section);

/// Of a held-out result (tuned.json's "test" entries), the cases on which budget `budget` held:
/// the cases that finished within it (a case over the budget, or one that failed, did not).
long long cases_held(const nlohmann::json& test, const nlohmann::json& budget);

/// What a paper states with a section's table, a sentence each: the case counts and how they
/// were drawn (the sweeps' random axes), the objective and budget, the search ranges and the
/// optimizer's evaluations.
std::vector<std::string> tuning_statement(const nlohmann::json& section);

/// \brief Every section's table in `format`, each under a heading when there are several, or
/// the one of `section_id`. Throws InputError for an unknown id, or for several sections in a
/// format that holds one table (CSV, JSON) without an id.
std::string render_tuning_tables(const nlohmann::json& tuned, TableFormat format,
                                 const std::string& section_id = "");

}  // namespace ctrlbench
