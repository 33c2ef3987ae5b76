#include "uavbench/core/csv_table.hpp"

#include <sstream>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

CsvTable CsvTable::read(const std::string& file) { return parse(read_file(file), file); }

CsvTable CsvTable::parse(const std::string& text, const std::string& origin) {
  CsvTable table;
  table.origin_ = origin;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    std::vector<std::string> fields = split_fields(line);
    if (table.header_.empty()) {
      // Columns are found by name: a second column of a name would never be read.
      for (std::size_t i = 0; i < fields.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (fields[i] == fields[j]) {
            throw InputError(origin + ":" + std::to_string(line_number) + ": column '" + fields[i] +
                             "' named twice in the header (columns " + std::to_string(j + 1) + " and " +
                             std::to_string(i + 1) + ")");
          }
        }
      }
      table.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != table.header_.size()) {
      throw InputError(origin + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                       " fields, header has " + std::to_string(table.header_.size()));
    }
    table.rows_.push_back(std::move(fields));
    table.line_numbers_.push_back(line_number);
  }
  if (table.header_.empty()) throw InputError(origin + ": empty file, expected a CSV header");
  return table;
}

int CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  const int index = column_index(column);
  if (index < 0) throw InputError(origin_ + ":1: missing column '" + column + "'");
  return rows_.at(row)[index];
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  const int index = column_index(column);
  if (index < 0) throw InputError(origin_ + ":1: missing column '" + column + "'");
  double value = 0.0;
  if (!parse_finite_double(rows_.at(row)[index], &value)) {
    throw InputError(origin_ + ":" + std::to_string(line_numbers_[row]) + ": column '" + column +
                     "': not a finite number: '" + rows_[row][index] + "'");
  }
  return value;
}

std::optional<double> CsvTable::number_or_blank(std::size_t row, const std::string& column) const {
  const int index = column_index(column);
  if (index >= 0 && rows_.at(row)[index].empty()) return std::nullopt;
  return number(row, column);
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  std::vector<double> values;
  values.reserve(rows_.size());
  for (std::size_t row = 0; row < rows_.size(); ++row) values.push_back(number(row, column));
  return values;
}

}  // namespace uavbench
