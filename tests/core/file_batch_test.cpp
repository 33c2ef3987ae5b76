#include "uavbench/core/file_batch.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

TEST(FileBatchTest, WritesEveryFileTogether) {
  TempDir dir;
  FileBatch batch;
  batch.add(dir.file("path.csv"), "new path");
  batch.add(dir.file("run.json"), "new record");
  batch.commit();
  EXPECT_EQ(read_file(dir.file("path.csv")), "new path");
  EXPECT_EQ(read_file(dir.file("run.json")), "new record");
}

// The failure of any file (here: its directory is a file) leaves every
// file of the batch as it was, and no temporary behind.
TEST(FileBatchTest, AFailureOfOneFileChangesNone) {
  TempDir dir;
  dir.write("path.csv", "old path");
  dir.write("run.json", "old record");
  dir.write("not-a-directory", "");
  FileBatch batch;
  batch.add(dir.file("path.csv"), "new path");
  batch.add(dir.file("not-a-directory/run.json"), "new record");
  batch.add(dir.file("run.json"), "new record");
  EXPECT_THROW(batch.commit(), InputError);
  EXPECT_EQ(read_file(dir.file("path.csv")), "old path");
  EXPECT_EQ(read_file(dir.file("run.json")), "old record");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 3);
}

// A removed file goes once the others are written; one that is not there is
// no error (the earlier set may not have had it either).
TEST(FileBatchTest, RemovesWhatTheSetNoLongerHas) {
  TempDir dir;
  dir.write("report.md", "old report");
  dir.write("teachers.csv", "old table");
  FileBatch batch;
  batch.add(dir.file("report.md"), "new report");
  batch.remove(dir.file("teachers.csv"));
  batch.remove(dir.file("planners.csv"));
  batch.commit();
  EXPECT_EQ(read_file(dir.file("report.md")), "new report");
  EXPECT_FALSE(fs::exists(dir.file("teachers.csv")));
}

// A failed write removes nothing either.
TEST(FileBatchTest, AFailedWriteRemovesNothing) {
  TempDir dir;
  dir.write("teachers.csv", "old table");
  dir.write("not-a-directory", "");
  FileBatch batch;
  batch.add(dir.file("not-a-directory/report.md"), "new report");
  batch.remove(dir.file("teachers.csv"));
  EXPECT_THROW(batch.commit(), InputError);
  EXPECT_EQ(read_file(dir.file("teachers.csv")), "old table");
}

}  // namespace
}  // namespace uavbench
