#pragma once

// How the library's errors reach Python (docs/python.md, "Errors"): the
// CLI's one-line messages, as ValueError for bad input (InputError) and
// OSError for files the module cannot find or read; never a crash.

#include <string>

#include <pybind11/pybind11.h>

#include "uavbench/core/error.hpp"

namespace uavbench::python {

// A file or directory that is not there: FileNotFoundError in Python.
class MissingFile : public InputError {
 public:
  using InputError::InputError;
};

void register_error_translation(pybind11::module_& module);

// Throws MissingFile with `message` when `path` does not exist.
void require_existing(const std::string& path, const std::string& message);

}  // namespace uavbench::python
