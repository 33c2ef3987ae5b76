#pragma once

#include <string>

namespace uavbench {

// Held while a command writes into a directory (a suite into its --out, a
// trainer into its run directory): a second one there would overwrite the
// first one's files. flock() is released by the kernel when the holder
// dies, SIGKILL included, so a killed command leaves no stale lock. The
// lock file `name` holds the holder's pid, shown to the one refused.
class DirectoryLock {
 public:
  // Throws InputError: "`shown`: another `what` is running into this directory (pid N); ...".
  DirectoryLock(const std::string& dir, const std::string& name, const std::string& shown, const std::string& what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace uavbench
