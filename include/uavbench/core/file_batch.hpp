#pragma once

#include <string>
#include <utility>
#include <vector>

namespace uavbench {

// Files that belong together (a path and the run.json that scores it; a
// report and its tables): commit() writes every one to a temporary beside
// it, and only when all of them are written renames each into place. A full
// disk or any other failure removes the temporaries and throws InputError,
// leaving the files as they were: no output set is ever half new. Files
// given to remove() (what an earlier set had and this one has not, such as a
// report's table with no rows this time) go once the others are in place.
class FileBatch {
 public:
  void add(std::string file, std::string content) { files_.emplace_back(std::move(file), std::move(content)); }
  void remove(std::string file) { stale_.push_back(std::move(file)); }
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> files_;
  std::vector<std::string> stale_;
};

}  // namespace uavbench
