// `uavbench eval` of a MuJoCo policy in a build without MuJoCo
// (-DUAVBENCH_MUJOCO=OFF): the refusal rl gives for every mujoco:TASK scene.
#include "locomotion_eval.hpp"
#include "uavbench/rl/training/mujoco_scene.hpp"

namespace uavbench::cli {

int run_locomotion_eval(const LocomotionEvalOptions& options) {
  rl::parse_locomotion_scene(options.scene);  // refuses: this build has no MuJoCo
  return 2;
}

}  // namespace uavbench::cli
