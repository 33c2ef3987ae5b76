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
  auto remove_temporaries = [&] {
    for (const std::string& t : temporaries) std::remove(t.c_str());
  };
  for (const auto& [file, content] : files_) {
    temporaries.push_back(file + ".tmp." + std::to_string(::getpid()));
    std::ofstream out(temporaries.back(), std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(content.data(), static_cast<std::streamsize>(content.size()));
      out.flush();
    }
    if (!out) {
      const std::string reason = std::strerror(errno);
      remove_temporaries();
      throw InputError(file + ": cannot write: " + reason + " (none of the files written with it was changed)");
    }
  }
  // Renames within one directory do not need space and do not fail on a
  // full disk; what could fail has failed above.
  for (std::size_t i = 0; i < files_.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files_[i].first.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      for (std::size_t k = i; k < temporaries.size(); ++k) std::remove(temporaries[k].c_str());
      throw InputError(files_[i].first + ": cannot replace: " + reason);
    }
  }
  files_.clear();
}

}  // namespace uavbench
