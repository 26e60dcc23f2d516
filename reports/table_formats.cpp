#include "reports/table_formats.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/support/printable_text.hpp"

namespace ctrlbench {
namespace {

// Every format escapes text through printable() first (a hand-edited report may hold newlines,
// ESC or NUL in an id or a label), then applies its own quoting on the result.

std::string header_text(const TableColumn& c) {
  return c.unit.empty() ? c.label : fmt::format("{} [{}]", c.label, c.unit);
}

/// A '|' inside a cell would end it.
std::string markdown_escape(std::string_view text) {
  std::string out;
  for (char ch : printable(text)) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

std::string markdown(const ComparisonTable& t) {
  std::string out = "|";
  for (const auto& c : t.columns) out += fmt::format(" {} |", markdown_escape(header_text(c)));
  out += "\n|";
  for (const auto& c : t.columns) out += c.numeric ? " ---: |" : " :--- |";
  out += "\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    out += "|";
    for (const auto& cell : t.rows[r]) {
      const std::string text = markdown_escape(cell.text);
      out += cell.best || t.row_marked(r) ? fmt::format(" **{}** |", text)
                                          : fmt::format(" {} |", text);
    }
    out += "\n";
  }
  if (!t.legend.empty()) out += "\n" + markdown_escape(t.legend) + "\n";
  return out;
}

std::string csv_field(const std::string& text) {
  const std::string s = printable(text);
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string quoted(1, '"');
  for (char ch : s) {
    quoted += ch;
    if (ch == '"') quoted += ch;
  }
  quoted += '"';
  return quoted;
}

std::string csv(const ComparisonTable& t) {
  std::string out;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c > 0) out += ',';
    out += csv_field(header_text(t.columns[c]));
  }
  out += "\n";
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      const TableCell& cell = row[c];
      // Numbers at full precision (they round-trip); words ("unsettled", "diverged") as they are.
      const std::string field = std::isnan(cell.value) || !t.columns[c].numeric
                                    ? cell.text
                                    : fmt::format("{:.17g}", cell.value);
      if (c > 0) out += ',';
      out += csv_field(field);
    }
    out += "\n";
  }
  return out;
}

std::string latex_escape(const std::string& text) {
  std::string out;
  for (char ch : printable(text)) {
    switch (ch) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '_':
        out += "\\_";
        break;
      case '%':
        out += "\\%";
        break;
      case '&':
        out += "\\&";
        break;
      case '#':
        out += "\\#";
        break;
      case '$':
        out += "\\$";
        break;
      case '|':
        out += "$|$";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

/// "N^2 m^2 s" -> "N\textsuperscript{2}\,m\textsuperscript{2}\,s".
std::string latex_unit(const std::string& unit) {
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    if (unit[i] == '^' && i + 1 < unit.size()) {
      out += fmt::format("\\textsuperscript{{{}}}", unit[++i]);
    } else if (unit[i] == ' ') {
      out += "\\,";
    } else {
      out += unit[i];
    }
  }
  return out;
}

std::string latex(const ComparisonTable& t) {
  std::string spec;
  for (const auto& c : t.columns) spec += c.numeric ? "r" : "l";
  std::string out = fmt::format("\\begin{{tabular}}{{{}}}\n\\toprule\n", spec);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const auto& col = t.columns[c];
    if (c > 0) out += " & ";
    out += latex_escape(col.label);
    if (!col.unit.empty()) out += fmt::format(" [{}]", latex_unit(col.unit));
  }
  out += " \\\\\n\\midrule\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string text = latex_escape(row[c].text);
      if (c > 0) out += " & ";
      out += row[c].best || t.row_marked(r) ? fmt::format("\\textbf{{{}}}", text) : text;
    }
    out += " \\\\\n";
  }
  out += "\\bottomrule\n\\end{tabular}\n";
  if (!t.legend.empty()) {
    out += fmt::format("\\par\\smallskip{{\\footnotesize {}}}\n", latex_escape(t.legend));
  }
  return out;
}

std::string json(const ComparisonTable& t) {
  nlohmann::json columns = nlohmann::json::array(), rows = nlohmann::json::array();
  // JSON escapes the C0 controls but not DEL or the C1 controls: the text goes through
  // printable() as in every other format.
  for (const auto& c : t.columns) {
    columns.push_back({{"label", printable(c.label)}, {"unit", printable(c.unit)}});
  }
  for (const auto& row : t.rows) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& cell : row) {
      cells.push_back(
          {{"text", printable(cell.text)},
           {"value", std::isnan(cell.value) ? nlohmann::json() : nlohmann::json(cell.value)},
           {"best", cell.best}});
    }
    rows.push_back(cells);
  }
  nlohmann::json out{{"columns", columns}, {"rows", rows}};
  if (!t.marked_rows.empty()) out["marked_rows"] = t.marked_rows;
  if (!t.legend.empty()) out["legend"] = printable(t.legend);
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string html(const ComparisonTable& t, const std::vector<std::string>& row_attributes = {}) {
  std::string out = "<div class=\"table-wrap\"><table>\n<thead><tr>";
  for (const auto& c : t.columns) {
    out += fmt::format("<th scope=\"col\" class=\"{}\">{}</th>", c.numeric ? "num" : "text",
                       html_escape(printable(header_text(c))));
  }
  out += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string attributes = r < row_attributes.size() ? row_attributes[r] : std::string();
    const std::string kind =
        r < t.row_classes.size() && !t.row_classes[r].empty() ? " " + t.row_classes[r] : "";
    out += t.row_marked(r) ? "<tr class=\"marked" + kind + "\"" + attributes + ">"
                           : "<tr" + attributes + ">";
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string text = html_escape(printable(row[c].text));
      // The full-precision value, for sorting by a click on the header (reports/web/page.js).
      const std::string value = t.columns[c].numeric && std::isfinite(row[c].value)
                                    ? fmt::format(" data-value=\"{}\"", row[c].value)
                                    : std::string();
      out += fmt::format(
          "<td class=\"{}\"{}>{}</td>", t.columns[c].numeric ? "num" : "text", value,
          row[c].best || t.row_marked(r) ? fmt::format("<strong>{}</strong>", text) : text);
    }
    out += "</tr>\n";
  }
  out += "</tbody>\n</table></div>\n";
  if (!t.legend.empty())
    out += "<p class=\"legend\">" + html_escape(printable(t.legend)) + "</p>\n";
  return out;
}

}  // namespace

std::string markdown_cell(std::string_view text) { return markdown_escape(text); }

std::string html_table(const ComparisonTable& table,
                       const std::vector<std::string>& row_attributes) {
  return html(table, row_attributes);
}

std::string latex_document(const std::string& tabular) {
  return "\\documentclass{article}\n\\usepackage{booktabs}\n\\usepackage[landscape,margin=1cm]{"
         "geometry}\n\\begin{document}\n\\small\n" +
         tabular + "\\end{document}\n";
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string render_table(const ComparisonTable& table, TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown:
      return markdown(table);
    case TableFormat::kCsv:
      return csv(table);
    case TableFormat::kLatex:
      return latex(table);
    case TableFormat::kJson:
      return json(table);
    case TableFormat::kHtml:
      return html(table);
  }
  return markdown(table);
}

}  // namespace ctrlbench
