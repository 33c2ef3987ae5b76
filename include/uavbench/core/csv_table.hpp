#pragma once

#include <optional>
#include <string>
#include <vector>

namespace uavbench {

// A CSV file read whole, columns found by header name. Every row has the
// header's field count and no column name comes twice; anything else is an
// InputError naming file and line.
class CsvTable {
 public:
  static CsvTable read(const std::string& file);
  static CsvTable parse(const std::string& text, const std::string& origin);

  bool has_column(const std::string& name) const { return column_index(name) >= 0; }
  const std::vector<std::string>& columns() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  const std::string& origin() const { return origin_; }
  // The file's line number of `row`, for error messages.
  int line_number(std::size_t row) const { return line_numbers_.at(row); }

  // Value of `column` in row `row` as a finite double; InputError naming
  // file, line and column otherwise (or when the column is missing).
  double number(std::size_t row, const std::string& column) const;
  std::vector<double> numbers(const std::string& column) const;
  // The same, but an empty field is "not recorded" (nullopt), not an error.
  std::optional<double> number_or_blank(std::size_t row, const std::string& column) const;
  // The field as it is written; InputError when the column is missing.
  const std::string& text(std::size_t row, const std::string& column) const;

 private:
  int column_index(const std::string& name) const;
  std::string origin_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> line_numbers_;
};

}  // namespace uavbench
