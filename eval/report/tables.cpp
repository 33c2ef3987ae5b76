#include "uavbench/eval/report/tables.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "uavbench/core/io.hpp"
#include "uavbench/eval/report/report_statistics.hpp"

namespace uavbench::report {

std::string fraction(int k, std::size_t n) { return std::to_string(k) + "/" + std::to_string(n); }

std::string csv_number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_double(v);
}

std::string csv_text(const std::string& text) {
  std::string field = "\"";
  for (char c : text) field += c == '"' ? std::string("\"\"") : std::string(1, c);
  return field + "\"";
}

// One Markdown table; `rows` are already formatted cells.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream out;
  out << "|";
  for (const std::string& h : header) out << " " << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << "\n";
  for (const auto& row : rows) {
    out << "|";
    for (const std::string& cell : row) {
      out << " ";
      // A '|' inside a cell (a log line, a label) would end it early.
      for (char c : cell) out << (c == '|' ? "\\|" : std::string(1, c));
      out << " |";
    }
    out << "\n";
  }
  return out.str();
}

std::string duration(double s) {
  if (std::isnan(s)) return "–";
  if (s < 1e-3) return fixed(s * 1e6, 0) + " µs";
  if (s < 1.0) return fixed(s * 1e3, 1) + " ms";
  if (s < 600.0) return fixed(s, 1) + " s";
  if (s < 3 * 3600.0) return fixed(s / 60.0, 1) + " min";
  return fixed(s / 3600.0, 2) + " h";
}

double break_even_queries(double paid_s, double planner_s, double policy_s) {
  const double saving = planner_s - policy_s;
  return saving > 0 ? std::ceil(paid_s / saving) : std::numeric_limits<double>::infinity();
}

std::string break_even_text(double queries) {
  if (std::isnan(queries)) return "–";
  return std::isinf(queries) ? "never" : fixed(queries, 0);
}

std::string break_even_csv(double queries) { return std::isinf(queries) ? "never" : csv_number(queries); }

}  // namespace uavbench::report
