#pragma once

// A folder of the system's temporary directory for files a command needs
// only while it runs (a teacher's warm-start paths), never inside an
// output directory, which is written all at once or not at all. It goes
// with the object.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace uavbench {

class ScratchDirectory {
 public:
  // /tmp/uavbench-PURPOSE-PID-N (N counts the scratch folders of the process).
  explicit ScratchDirectory(const std::string& purpose) {
    static std::atomic<unsigned> made{0};
    path_ = std::filesystem::temp_directory_path() /
            ("uavbench-" + purpose + "-" + std::to_string(::getpid()) + "-" + std::to_string(made++));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace uavbench
