#pragma once

#include <string>

namespace uavbench::mujoco::detail {

// The MJCF text of mujoco/models/<name>.xml, embedded at build time. A name
// without a file is a programming error (std::logic_error): only the tasks
// ask, each for its own model.
const std::string& builtin_model_xml(const std::string& name);

}  // namespace uavbench::mujoco::detail
