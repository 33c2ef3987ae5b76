#pragma once
// What every harness shares: the bytes as a string, a scratch file for
// readers that take a file name, and the one rule every reader of user
// input keeps: it either returns or throws InputError. Anything else (a
// crash, a sanitizer report, another exception) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include <unistd.h>

#include "uavbench/core/error.hpp"

namespace uavbench::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A file holding `bytes`, for readers that open files; per process, reused.
inline std::string scratch_file(const std::string& bytes, const char* name) {
  const std::string file = "/tmp/uavbench-fuzz-" + std::to_string(::getpid()) + "-" + name;
  if (FILE* out = std::fopen(file.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), out);
    std::fclose(out);
  }
  return file;
}

// Runs `read`; InputError is the reader's clear refusal, and anything else
// that escapes aborts so that libFuzzer (or the replay driver) reports it.
template <typename Read>
int expect_value_or_input_error(Read read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uncaught %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}

}  // namespace uavbench::fuzz
