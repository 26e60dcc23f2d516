// A comparison table as Markdown (best values in bold), CSV (full precision, no marking, for
// scripts), LaTeX (booktabs; best values in bold; compiles with \usepackage{booktabs}), JSON, or
// an HTML <table> (best values in <strong>).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/params/name_table.hpp"
#include "reports/comparison_table.hpp"

namespace ctrlbench {

enum class TableFormat { kMarkdown, kCsv, kLatex, kJson, kHtml };

/// The formats by the names `ctrlbench table --format` takes, in the order its help lists them.
/// Adding a format is a value here, its name in this table and its case in render_table.
inline constexpr NameTable<TableFormat, 5> kTableFormatNames{{{TableFormat::kMarkdown, "md"},
                                                              {TableFormat::kCsv, "csv"},
                                                              {TableFormat::kLatex, "latex"},
                                                              {TableFormat::kJson, "json"},
                                                              {TableFormat::kHtml, "html"}}};

std::string render_table(const ComparisonTable& table, TableFormat format);

/// The HTML table (render_table's kHtml output) with `row_attributes[r]` (markup, e.g.
/// ` data-controller="pd"`, already escaped) on row r's <tr>.
std::string html_table(const ComparisonTable& table,
                       const std::vector<std::string>& row_attributes);

/// A LaTeX tabular (render_table's kLatex output) as a document that compiles alone.
std::string latex_document(const std::string& tabular);

/// Text for a Markdown table cell: control characters escaped (core/support/printable_text.hpp),
/// then '|' escaped. Every table format escapes through printable() the same way.
std::string markdown_cell(std::string_view text);

/// Escapes &, <, > and " for HTML text and attributes.
std::string html_escape(const std::string& text);

}  // namespace ctrlbench
