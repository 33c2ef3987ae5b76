#include "uavbench/eval/report/tables.hpp"

#include <cmath>
#include <sstream>

#include "uavbench/core/io.hpp"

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

}  // namespace uavbench::report
