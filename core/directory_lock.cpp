#include "uavbench/core/directory_lock.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "uavbench/core/error.hpp"
#include "uavbench/core/io.hpp"

namespace uavbench {

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& name, const std::string& shown,
                             const std::string& what) {
  const std::string file = (std::filesystem::path(dir) / name).string();
  // Close-on-exec: a program the holder starts does not hold the lock; a
  // forked worker does, and dies with its parent (suite_runner.cpp).
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(shown + ": cannot create its lock file: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::string holder = read_file(file);
    while (!holder.empty() && holder.back() == '\n') holder.pop_back();
    close(fd_);
    throw InputError(shown + ": another " + what + " is running into this directory" +
                     (holder.empty() ? std::string() : " (pid " + holder + ")") + "; wait for it to end or choose another --out");
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd_, 0) != 0 || write(fd_, pid.data(), pid.size()) < 0) {
    // The pid is only shown to the one refused; the lock holds without it.
  }
}

DirectoryLock::~DirectoryLock() { close(fd_); }

}  // namespace uavbench
