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

}  // namespace
}  // namespace uavbench
