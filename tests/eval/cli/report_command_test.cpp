// `uavbench report DIR --with OTHER_DIR:METHOD[,METHOD...]` as a user runs
// it, on suite directories made by hand.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_run.hpp"
#include "support/fake_suite.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::expect_one_line_error;
using testing::run_cli;
using testing::write_finished_cell;

class ReportCommandTest : public ::testing::Test {
 protected:
  ReportCommandTest() {
    write_finished_cell(ours_, {"sacher+nlopt-slsqp", "learner", "env2", 1, 0, 0, -29.5});
    write_finished_cell(paper_, {"sac", "learner", "env2", 1, 0, 1, -50.5});
    write_finished_cell(paper_, {"sacher", "learner", "env2", 1, 2, 1, -64.5});
  }
  std::string report(const std::string& with) const {
    return "report " + ours_.string() + " --out " + out_.string() + " " + with;
  }

  testing::TempDir dir_;
  fs::path ours_ = dir_.path() / "ours";
  // A ':' in the directory: the spec is split at its last one.
  fs::path paper_ = dir_.path() / "paper:v1";
  fs::path out_ = dir_.path() / "out";
};

TEST_F(ReportCommandTest, WithTakesRowsOfAnotherSuiteWhoseDirectoryMayHoldAColon) {
  const testing::CliRun r = run_cli(report("--with " + paper_.string() + ":sacher --with=" + paper_.string() + ":sac"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (out_ / "report.md").string() + "\n");
  const std::string md = read_file((out_ / "report.md").string());
  EXPECT_NE(md.find(" --with " + paper_.string() + ":sacher --with " + paper_.string() + ":sac` from 1 finished cell"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("1 finished cells"), std::string::npos) << md;
  EXPECT_NE(md.find("Rows of `sacher` are cells of `" + paper_.string() + "` (1 cell), read as they are, not rerun."),
            std::string::npos)
      << md;
  const CsvTable comparison = CsvTable::read((out_ / "tables" / "comparison.csv").string());
  ASSERT_EQ(comparison.rows(), 3u);
  EXPECT_EQ(comparison.text(1, "method"), "sacher");  // in --with order: sources first to last
  EXPECT_DOUBLE_EQ(comparison.number(1, "return_mean"), -64.5);
  EXPECT_EQ(comparison.text(2, "method"), "sac");
}

TEST_F(ReportCommandTest, AMalformedWithIsOneLineAndWritesNothing) {
  // paper:v1 alone would split into paper and v1 but for its cells/.
  for (const std::string& spec : {ours_.string(), paper_.string(), paper_.string() + ":", paper_.string() + ":sac,,sacher",
                                  paper_.string() + ":sac,", std::string(":sac")}) {
    expect_one_line_error(run_cli(report("--with '" + spec + "'")), "--with '" + spec + "': expected OTHER_DIR:METHOD[,METHOD...]");
    EXPECT_FALSE(fs::exists(out_)) << spec;
  }
}

TEST_F(ReportCommandTest, RefusedSourcesAreOneLine) {
  expect_one_line_error(run_cli(report("--with " + dir_.path().string() + ":sac")), "not a suite output directory (no cells/)");
  expect_one_line_error(run_cli(report("--with '" + paper_.string() + ":xyz'")),
                        "the suite there has no 'xyz' (it has: sac, sacher)");
  expect_one_line_error(run_cli("report " + paper_.string() + " --out " + out_.string() + " --with '" + paper_.string() + ":sacher'"),
                        "has a 'sacher' too");
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
}  // namespace uavbench
