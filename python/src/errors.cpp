#include "errors.hpp"

#include <exception>
#include <filesystem>

namespace uavbench::python {

void register_error_translation(pybind11::module_& module) {
  (void)module;
  pybind11::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const MissingFile& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      // A path the file system refuses (a loop, a name too long), as the CLI says it.
      PyErr_SetString(PyExc_OSError, (e.path1().string() + ": " + e.code().message()).c_str());
    }
  });
}

void require_existing(const std::string& path, const std::string& message) {
  std::error_code ignored;
  if (!std::filesystem::exists(path, ignored)) throw MissingFile(message);
}

}  // namespace uavbench::python
