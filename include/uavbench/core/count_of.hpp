#pragma once

#include <cstddef>
#include <string>

namespace uavbench {

// "1 seed", "3 seeds": the count in words for progress lines and reports,
// for nouns whose plural adds an s.
inline std::string count_of(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace uavbench
