#pragma once

#include <stdexcept>
#include <string>

namespace uavbench {

// Bad input from outside the program: a file, a flag, a value. The message is
// one line saying what, where and why; the CLI prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace uavbench
