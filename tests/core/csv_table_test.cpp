#include "uavbench/core/csv_table.hpp"

#include <string>

#include <gtest/gtest.h>

#include "uavbench/core/error.hpp"

namespace uavbench {
namespace {

std::string parse_error(const std::string& text) {
  try {
    CsvTable::parse(text, "f.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTableTest, ColumnsAreFoundByName) {
  const CsvTable table = CsvTable::parse("\nx,tau\n1,0.5\n", "f.csv");
  EXPECT_EQ(table.number(0, "tau"), 0.5);
  EXPECT_EQ(table.line_number(0), 3);
}

// Columns are read by name, the first of a name: a second one would be
// ignored without a word.
TEST(CsvTableTest, AColumnNamedTwiceIsRefusedWithItsLine) {
  EXPECT_EQ(parse_error("\nt,x,y,x\n0,1,2,3\n"), "f.csv:2: column 'x' named twice in the header (columns 2 and 4)");
  EXPECT_EQ(parse_error("tau, tau\n"), "f.csv:1: column 'tau' named twice in the header (columns 1 and 2)");
}

TEST(CsvTableTest, ARowOfAnotherWidthIsRefusedWithItsLine) {
  EXPECT_EQ(parse_error("x,y\n1,2\n1,2,3\n"), "f.csv:3: 3 fields, header has 2");
}

}  // namespace
}  // namespace uavbench
