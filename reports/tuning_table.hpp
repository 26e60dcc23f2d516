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
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/comparison_table.hpp"
#include "reports/table_formats.hpp"
#include "tuning/tuned_file.hpp"

namespace ctrlbench {

/// Whether `document` is a tuned.json rather than a report.
bool is_tuning_result(const nlohmann::json& document);

/// The tuned.json in `file` (a regular file under the report size limit), read and checked
/// (tuning/tuned_file.hpp), or nullopt when the file holds anything else: a report, or text that
/// is not JSON, which the report reader then refuses with its own message.
std::optional<TunedFile> load_tuning_result(const std::filesystem::path& file);

/// A number's table cell: rounded for people, "-" for none (a failed case).
TableCell number_cell(const std::optional<double>& value);

/// One section's table.
ComparisonTable tuning_comparison_table(const TunedSection& section);

/// What a paper states with a section's table, a sentence each: the case counts and how they
/// were drawn (the sweeps' random axes), the objective and budget, the search ranges and the
/// optimizer's evaluations.
std::vector<std::string> tuning_statement(const TunedSection& section);

/// \brief Every section's table in `format`, each under a heading when there are several, or
/// the one of `section_id`. Throws InputError for an unknown id, or for several sections in a
/// format that holds one table (CSV, JSON) without an id.
std::string render_tuning_tables(const TunedFile& tuned, TableFormat format,
                                 const std::string& section_id = "");

}  // namespace ctrlbench
