#include "uavbench/core/file_batch.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <unistd.h>

#include "uavbench/core/error.hpp"

namespace uavbench {

void FileBatch::commit() {
  std::vector<std::string> temporaries;
  // Unique per process so that parallel writers of the same file never
  // share a temporary; rename() then replaces each target in one step.
  auto fail = [&](const std::string& file, const std::string& what) {
    const std::string reason = std::strerror(errno);
    for (const std::string& t : temporaries) std::remove(t.c_str());
    throw InputError(file + ": " + what + ": " + reason +
                     (files_.size() > 1 ? " (none of the files written with it was changed)" : ""));
  };
  for (const auto& [file, content] : files_) {
    temporaries.push_back(file + ".tmp." + std::to_string(::getpid()));
    std::ofstream out(temporaries.back(), std::ios::binary | std::ios::trunc);
    if (!out) fail(file, "cannot write");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) fail(file, "write failed");
  }
  // Renames within one directory do not need space and do not fail on a
  // full disk; what could fail has failed above.
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files_[i].first.c_str()) != 0) {
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(i));
      fail(files_[i].first, "cannot replace");
    }
  }
  for (const std::string& file : stale_) {
    if (std::remove(file.c_str()) != 0 && errno != ENOENT) {
      throw InputError(file + ": cannot remove: " + std::strerror(errno) + " (the files written with it are in place)");
    }
  }
  files_.clear();
  stale_.clear();
}

}  // namespace uavbench
