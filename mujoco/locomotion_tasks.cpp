// The table of locomotion tasks: the one place that lists them.
#include <array>
#include <string>

#include "tasks.hpp"
#include "uavbench/core/error.hpp"
#include "uavbench/mujoco/locomotion_task.hpp"

namespace uavbench::mujoco {
namespace {

// Sorted by name.
const std::array<const LocomotionTask*, 4>& all_tasks() {
  static const std::array<const LocomotionTask*, 4> tasks = {
      &detail::ant_task(), &detail::halfcheetah_task(), &detail::hopper_task(), &detail::walker2d_task()};
  return tasks;
}

}  // namespace

const LocomotionTask& find_locomotion_task(const std::string& name) {
  for (const LocomotionTask* task : all_tasks()) {
    if (task->name() == name) return *task;
  }
  std::string known;
  for (const std::string& n : locomotion_task_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("locomotion task '" + name + "': unknown (known: " + known + ")");
}

std::vector<std::string> locomotion_task_names() {
  std::vector<std::string> names;
  for (const LocomotionTask* task : all_tasks()) names.push_back(task->name());
  return names;
}

}  // namespace uavbench::mujoco
