// A report with rows of another suite's methods (ReportRequest::with,
// `uavbench report DIR --with OTHER_DIR:METHOD,...`), on suite directories
// made by hand.
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/fake_suite.hpp"
#include "support/temp_dir.hpp"
#include "uavbench/core/csv_table.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"
#include "uavbench/eval/report/suite_report.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::FakeCell;
using testing::write_finished_cell;

// Ours: a learner on env2 and env2b and a planner on env2, as a suite of
// new methods would have them. The paper's: four methods on env1, env2,
// env2a and env2b, in another order of scenes and methods, with returns
// that tell every cell apart.
class SuiteReportWithTest : public ::testing::Test {
 protected:
  SuiteReportWithTest() {
    write_finished_cell(ours_, {"sacher+nlopt-slsqp", "learner", "env2", 1, 0, 0, -29.5});
    write_finished_cell(ours_, {"sacher+nlopt-slsqp", "learner", "env2b", 1, 0, 1, -31.25});
    write_finished_cell(ours_, {"nlopt-slsqp", "planner", "env2", 1, 1, 0, -28.75});
    write_finished_cell(paper_, {"sac", "learner", "env1", 1, 0, 0, -40.0});
    write_finished_cell(paper_, {"sac", "learner", "env2", 1, 0, 1, -50.5});
    write_finished_cell(paper_, {"sac", "learner", "env2b", 1, 0, 3, -52.0});
    write_finished_cell(paper_, {"ddpg", "learner", "env1", 1, 1, 0, -90.0});
    write_finished_cell(paper_, {"sacher", "learner", "env2", 1, 2, 1, -64.5});
    write_finished_cell(paper_, {"sacher", "learner", "env2", 2, 2, 1, -62.5});
    write_finished_cell(paper_, {"sacher", "learner", "env2a", 1, 2, 2, -45.0});
    write_finished_cell(paper_, {"sacher", "learner", "env2b", 1, 2, 3, -70.0});
    write_finished_cell(paper_, {"nlopt-slsqp", "planner", "env2", 1, 3, 1, -27.5});
  }

  // The report of ours in `out` with `with`; returns report.md.
  std::string report(const std::string& out, std::vector<ReusedCells> with, std::vector<std::string> scenes = {},
                     std::vector<std::string> methods = {}) const {
    ReportRequest request;
    request.dir = ours_.string();
    request.out = (dir_.path() / out).string();
    request.scenes = std::move(scenes);
    request.methods = std::move(methods);
    request.with = std::move(with);
    return read_file(write_suite_report(request));
  }
  CsvTable table(const std::string& out, const std::string& name) const {
    return CsvTable::read((dir_.path() / out / "tables" / name).string());
  }
  // The message of the InputError that the report with `with` throws; "" if none.
  std::string refusal(std::vector<ReusedCells> with, std::vector<std::string> methods = {}) const {
    try {
      report("refused", std::move(with), {}, std::move(methods));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  testing::TempDir dir_;
  fs::path ours_ = dir_.path() / "ours";
  fs::path paper_ = dir_.path() / "paper";
};

// (scene, method) of every row of `table`, in order.
std::vector<std::string> rows_of(const CsvTable& table) {
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < table.rows(); ++i) rows.push_back(table.text(i, "scene") + " " + table.text(i, "method"));
  return rows;
}

// The lines of a CSV file whose method (second field) is not one of `left_out`.
std::string lines_without(const std::string& csv, const std::set<std::string>& left_out) {
  std::istringstream in(csv);
  std::string kept, line;
  while (std::getline(in, line)) {
    const std::size_t first = line.find(',');
    const std::string method = line.substr(first + 1, line.find(',', first + 1) - first - 1);
    if (!left_out.count(method)) kept += line + "\n";
  }
  return kept;
}

// A report into the same directory with the planner left out has no
// planners table: the earlier report's would describe rows it no longer has.
TEST_F(SuiteReportWithTest, ATableWithNoRowsThisTimeIsRemovedNotLeftFromTheLastReport) {
  report("again", {});
  ASSERT_TRUE(fs::exists(dir_.path() / "again" / "tables" / "planners.csv"));
  report("again", {}, {}, {"sacher+nlopt-slsqp"});
  EXPECT_FALSE(fs::exists(dir_.path() / "again" / "tables" / "planners.csv"));
  EXPECT_EQ(rows_of(table("again", "learning.csv")), (std::vector<std::string>{"env2 sacher+nlopt-slsqp", "env2b sacher+nlopt-slsqp"}));
}

TEST_F(SuiteReportWithTest, ReusedMethodsHaveRowsWithTheOtherSuitesNumbersOnOurScenesOnly) {
  report("with", {{paper_.string(), {"sacher", "sac"}}});
  const CsvTable comparison = table("with", "comparison.csv");
  // Our scenes in our order, our methods first, then the reused ones in the
  // paper suite's order (sac before sacher, however they were listed); no
  // env1 or env2a, which we do not have, and nothing the --with left out.
  EXPECT_EQ(rows_of(comparison),
            (std::vector<std::string>{"env2 sacher+nlopt-slsqp", "env2 nlopt-slsqp", "env2 sac", "env2 sacher",
                                      "env2b sacher+nlopt-slsqp", "env2b sac", "env2b sacher"}));
  ASSERT_EQ(comparison.rows(), 7u);
  EXPECT_EQ(comparison.number(3, "cells"), 2);  // sacher's two seeds on env2
  EXPECT_DOUBLE_EQ(comparison.number(3, "return_mean"), -63.5);
  EXPECT_DOUBLE_EQ(comparison.number(2, "return_mean"), -50.5);
  EXPECT_DOUBLE_EQ(comparison.number(6, "return_mean"), -70.0);
  EXPECT_DOUBLE_EQ(comparison.number(0, "return_mean"), -29.5);  // ours, untouched
  EXPECT_EQ(rows_of(table("with", "learning.csv")),
            (std::vector<std::string>{"env2 sacher+nlopt-slsqp", "env2 sac", "env2 sacher", "env2b sacher+nlopt-slsqp",
                                      "env2b sac", "env2b sacher"}));
}

// The reused cells' files are read where they are, through a directory
// relative to ours: their training curves, their paths in the figures.
TEST_F(SuiteReportWithTest, ReusedCellsFilesAreReadThroughADirectoryRelativeToOurs) {
  report("with", {{paper_.string(), {"sacher"}}});
  const CsvTable curves = table("with", "curves.csv");
  int sacher_seed_2 = 0;
  for (std::size_t i = 0; i < curves.rows(); ++i) {
    if (curves.text(i, "method") != "sacher" || curves.text(i, "seed") != "2") continue;
    ++sacher_seed_2;
    if (curves.number(i, "episode") == 3) {
      EXPECT_DOUBLE_EQ(curves.number(i, "return"), -62.5);
    }
  }
  EXPECT_EQ(sacher_seed_2, 3);
  const fs::path figures = dir_.path() / "with" / "figures";
  EXPECT_TRUE(fs::exists(figures / "data" / "learning_env2_sacher.dat"));
  ASSERT_TRUE(fs::exists(figures / "paths_env2.png"));
  // Drawn only when the file exists: the path was found under ours/../paper.
  const std::string paths = read_file((figures / "data" / "paths_env2.png.gp").string());
  EXPECT_NE(paths.find((ours_ / ".." / "paper" / "cells" / "sacher" / "env2" / "seed-1" / "train" / "path.csv").string()),
            std::string::npos)
      << paths;
}

// A reused method is drawn in a colour of its own, not that of one of ours.
TEST_F(SuiteReportWithTest, ReusedMethodsTakeColoursAfterOurs) {
  report("with", {{paper_.string(), {"sac", "sacher"}}});
  const std::string paths = read_file((dir_.path() / "with" / "figures" / "data" / "paths_env2.png.gp").string());
  std::set<std::string> colours;
  const std::string marker = "lw 2 lc rgb ";  // a path's line, not an obstacle's margin
  for (std::size_t at = paths.find(marker); at != std::string::npos; at = paths.find(marker, at + 1)) {
    colours.insert(paths.substr(at + marker.size(), 9));  // '#rrggbb' with its quotes
  }
  EXPECT_EQ(colours.size(), 4u) << paths;  // two of ours, two reused
}

TEST_F(SuiteReportWithTest, TheReportSaysWhichRowsAreReusedAndFromWhere) {
  const std::string md = report("with", {{paper_.string(), {"sacher", "sac"}}});
  const std::string made_by = "Made by `uavbench report " + ours_.string() + " --out " + (dir_.path() / "with").string() +
                              " --with " + paper_.string() + ":sacher,sac` from 3 finished cells.";
  const std::string rows = "Rows of `sac`, `sacher` are cells of `" + paper_.string() +
                           "` (5 cells), read as they are, not rerun.";
  ASSERT_NE(md.find(made_by), std::string::npos) << md;
  EXPECT_EQ(md.find(made_by + " Tables are also in `tables/` as CSV.\n\n" + rows + "\n\n"), md.find(made_by)) << md;
}

// --scenes keeps the reused rows to its scenes too.
TEST_F(SuiteReportWithTest, ReusedRowsObeyScenes) {
  report("env2b", {{paper_.string(), {"sac"}}}, {"env2b"});
  EXPECT_EQ(rows_of(table("env2b", "comparison.csv")),
            (std::vector<std::string>{"env2b sacher+nlopt-slsqp", "env2b sac"}));
}

// Our rows, tables and report are the same with and without reused rows.
TEST_F(SuiteReportWithTest, OurRowsAreTheSameWithAndWithoutReusedOnes) {
  const std::string plain = report("plain", {});
  report("with", {{paper_.string(), {"sac", "sacher"}}});
  for (const char* name : {"comparison.csv", "learning.csv", "curves.csv", "cells.csv"}) {
    const std::string without = read_file((dir_.path() / "plain" / "tables" / name).string());
    const std::string with = read_file((dir_.path() / "with" / "tables" / name).string());
    EXPECT_NE(with, without) << name;  // the reused rows are there
    EXPECT_EQ(lines_without(with, {"sac", "sacher"}), without) << name;
  }
  EXPECT_EQ(plain.find("--with"), std::string::npos);
  EXPECT_EQ(plain.find("Rows of"), std::string::npos);
  EXPECT_EQ(plain, read_file(write_suite_report(ReportRequest{ours_.string(), (dir_.path() / "plain").string(), {}, {}, {}})));
}

TEST_F(SuiteReportWithTest, ADirectoryWithoutCellsIsRefused) {
  EXPECT_EQ(refusal({{(dir_.path() / "nothing").string(), {"sacher"}}}),
            "--with " + (dir_.path() / "nothing").string() + ": not a suite output directory (no cells/)");
  EXPECT_FALSE(fs::exists(dir_.path() / "refused"));  // nothing written
}

TEST_F(SuiteReportWithTest, AMethodTheOtherSuiteLacksIsRefusedWithWhatItHas) {
  EXPECT_EQ(refusal({{paper_.string(), {"sacher", "sachr"}}}),
            "--with " + paper_.string() + ": the suite there has no 'sachr' (it has: sac, ddpg, sacher, nlopt-slsqp)");
  EXPECT_FALSE(fs::exists(dir_.path() / "refused"));
}

// nlopt-slsqp is ours too: two rows of one label could not be told apart,
// unless --methods leaves ours out.
TEST_F(SuiteReportWithTest, AMethodOursHasTooIsRefusedUnlessLeftOut) {
  const std::string message = refusal({{paper_.string(), {"nlopt-slsqp"}}});
  EXPECT_NE(message.find("--with " + paper_.string() + ": the suite in " + ours_.string() + " has a 'nlopt-slsqp' too"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(dir_.path() / "refused"));
  report("theirs", {{paper_.string(), {"nlopt-slsqp"}}}, {}, {"sacher+nlopt-slsqp"});
  const CsvTable comparison = table("theirs", "comparison.csv");
  ASSERT_EQ(rows_of(comparison), (std::vector<std::string>{"env2 sacher+nlopt-slsqp", "env2 nlopt-slsqp",
                                                          "env2b sacher+nlopt-slsqp"}));
  EXPECT_DOUBLE_EQ(comparison.number(1, "return_mean"), -27.5);  // the paper's, not ours
}

TEST_F(SuiteReportWithTest, AMethodNamedTwiceIsRefused) {
  EXPECT_EQ(refusal({{paper_.string(), {"sac"}}, {paper_.string(), {"sacher", "sac"}}}),
            "--with " + paper_.string() + ": 'sac' is named twice (also by --with " + paper_.string() + ")");
}

// ddpg of the paper suite ran on env1 only: on our scenes it has no row.
TEST_F(SuiteReportWithTest, AMethodWithoutCellsOnOurScenesIsRefused) {
  EXPECT_EQ(refusal({{paper_.string(), {"ddpg"}}}),
            "--with " + paper_.string() + ": 'ddpg' has no finished cell on the scenes of this report (env2, env2b)");
}

TEST_F(SuiteReportWithTest, ASourceWithoutMethodsIsRefused) {
  EXPECT_EQ(refusal({{paper_.string(), {}}}), "--with " + paper_.string() + ": no method named (DIR:METHOD[,METHOD...])");
}

// Episodes started on a demonstration's state are not the scene's task:
// the learning curve leaves them out, as the learning table does.
TEST(LearningFigureTest, EpisodesNotFlownFromTheScenesStartAreLeftOutOfTheCurve) {
  testing::TempDir dir;
  const fs::path root = dir.path();
  write_finished_cell(root, {"sacher+nlopt-slsqp", "learner", "env2", 1, 0, 0, -29.5});
  write_finished_cell(root, {"sacher+nlopt-slsqp", "learner", "env2", 2, 0, 0, -29.5});
  // Seed 1 starts episode 2 on the demonstration, seed 2 episodes 2 and 3.
  write_file_atomically((root / "cells/sacher+nlopt-slsqp/env2/seed-1/train/curve.csv").string(),
                        "episode,steps,return,success,collided,random_start,wall_s\n"
                        "1,200,-130,0,0,0,1\n2,10,9.5,1,0,1,2\n3,140,-30,1,0,0,3\n");
  write_file_atomically((root / "cells/sacher+nlopt-slsqp/env2/seed-2/train/curve.csv").string(),
                        "episode,steps,return,success,collided,random_start,wall_s\n"
                        "1,200,-110,0,0,0,1\n2,10,9.5,1,0,1,2\n3,20,8,1,0,1,3\n");
  write_suite_report(root.string());
  // episode, mean over the seeds that flew it from the start, moving average, seeds.
  EXPECT_EQ(read_file((root / "figures/data/learning_env2_sacher+nlopt-slsqp.dat").string()),
            "# episode mean_return moving_average_20 seeds\n"
            "1 -120 -120 2\n"
            "3 -30 -75 1\n");
}

}  // namespace
}  // namespace uavbench
