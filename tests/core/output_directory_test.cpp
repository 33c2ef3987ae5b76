// check_output_directory and create_output_file_directory: a command
// checks where it will write before it works, and makes nothing until its
// input has proved good (issue 44).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string check_error(const std::string& dir) {
  try {
    check_output_directory(dir, "--out");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputDirectoryTest, ANewDirectoryIsCheckedWithoutBeingMade) {
  TempDir dir;
  EXPECT_EQ(check_error(dir.file("a/b/c")), "");
  EXPECT_FALSE(fs::exists(dir.file("a")));
  EXPECT_EQ(check_error(dir.path().string()), "");  // an existing one
}

TEST(OutputDirectoryTest, AFileInTheWayIsRefusedUpFront) {
  TempDir dir;
  dir.write("f", "");
  EXPECT_EQ(check_error(dir.file("f")), "--out " + dir.file("f") + ": cannot create the directory: a file is in the way (" +
                                            dir.file("f") + ")");
  EXPECT_NE(check_error(dir.file("f/a/b")).find("a file is in the way (" + dir.file("f") + ")"), std::string::npos);
  EXPECT_EQ(check_error(""), "--out: empty; give a directory");
}

TEST(OutputDirectoryTest, ASymlinkLoopIsRefusedUpFront) {
  TempDir dir;
  fs::create_symlink(dir.file("b"), dir.file("a"));
  fs::create_symlink(dir.file("a"), dir.file("b"));
  EXPECT_NE(check_error(dir.file("a/x")).find("Too many levels of symbolic links"), std::string::npos);
}

TEST(OutputDirectoryTest, AFileNameThatNamesADirectoryMakesNothing) {
  TempDir dir;
  for (const std::string& name : {dir.file("new/sub/"), dir.file("new/sub/."), dir.file("new/..")}) {
    EXPECT_THROW(create_output_file_directory(name, "--out"), InputError) << name;
  }
  EXPECT_FALSE(fs::exists(dir.file("new")));
  create_output_file_directory(dir.file("new/sub/t.csv"), "--out");
  EXPECT_TRUE(fs::is_directory(dir.file("new/sub")));
  EXPECT_FALSE(fs::exists(dir.file("new/sub/t.csv")));
}

}  // namespace
}  // namespace uavbench
