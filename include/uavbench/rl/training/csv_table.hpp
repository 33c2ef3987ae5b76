#pragma once

// The one writer of the training log's tables: a table is its columns, each
// a name and the cell it takes from a row, so that an environment kind
// declares its columns (and the optional ones it shows) as data and every
// kind's curve.csv, evals.csv and losses.csv come out of the same code.

#include <functional>
#include <string>
#include <vector>

namespace uavbench::rl {

template <typename Row>
struct CsvColumn {
  const char* name;
  std::function<std::string(const Row&)> cell;
};

// A header line of the names, then a line of cells per row, comma-separated.
template <typename Row>
std::string csv_table(const std::vector<CsvColumn<Row>>& columns, const std::vector<Row>& rows) {
  std::string text;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) text += ',';
    text += columns[i].name;
  }
  text += '\n';
  for (const Row& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) text += ',';
      text += columns[i].cell(row);
    }
    text += '\n';
  }
  return text;
}

}  // namespace uavbench::rl
