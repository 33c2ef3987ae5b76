# The learners: Eigen networks, Adam, replay buffer, HER, SAC, DDPG, TD3, the
# environment interface with the UAV scene and (when the build has them)
# the MuJoCo tasks behind it, the one training run and checkpoints. Depends on
# uavbench_env, and on uavbench_mujoco only where UAVBENCH_MUJOCO is on.

# The update path: everything an agent's update() runs. Built a second time
# with Eigen's allocation check switched on for the no-allocation test
# (tests/rl), hence a list of its own.
set(UAVBENCH_RL_UPDATE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/activation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense_layer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/layer_norm.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mlp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/adam.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/squashed_gaussian.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/binary_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/random.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/replay_buffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/agent.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/actor_critic.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sac.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ddpg.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/td3.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/agent_registry.cpp
  # The kinds an agent's entry runs (its capabilities); the scene -> kind
  # lookup is the environment registry's, outside this list.
  ${CMAKE_CURRENT_SOURCE_DIR}/environment_kind.cpp)
set(UAVBENCH_RL_UPDATE_SOURCES ${UAVBENCH_RL_UPDATE_SOURCES} PARENT_SCOPE)

add_library(uavbench_rl
  ${UAVBENCH_RL_UPDATE_SOURCES}
  math_backend.cpp
  observation_normalizer.cpp
  hindsight_relabeller.cpp
  environment_registry.cpp
  uav_task.cpp
  checkpoint.cpp
  policy_rollout.cpp
  policy_evaluation.cpp
  exploring_start.cpp
  demonstration.cpp
  demonstration_buffer.cpp
  reverse_curriculum.cpp
  trainer_config.cpp
  training_log.cpp
  training_state.cpp
  resume_check.cpp
  off_policy_loop.cpp
  trainer.cpp
  training_run_episodes.cpp
  training_run_flights.cpp
  training_run_demonstrations.cpp
  training_run_records.cpp)
# What needs MuJoCo, or in a build without it what refuses its scenes.
if(UAVBENCH_MUJOCO)
  target_sources(uavbench_rl PRIVATE
    mujoco_task.cpp
    mujoco_scene.cpp)
  target_link_libraries(uavbench_rl PUBLIC uavbench_mujoco)
else()
  target_sources(uavbench_rl PRIVATE without_mujoco.cpp)
endif()
target_include_directories(uavbench_rl PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_rl PUBLIC uavbench_env Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# The backend of Eigen's large products (docs/learners.md, "Math backend"); the
# benchmark in bench/rl decides the default. Public, so that every unit that
# includes the rl headers compiles Eigen's products the same way.
function(uavbench_rl_configure_backend target)
  if(UAVBENCH_USE_OPENBLAS)
    find_library(UAVBENCH_OPENBLAS_LIBRARY NAMES openblas REQUIRED)
    target_compile_definitions(${target} PUBLIC EIGEN_USE_BLAS UAVBENCH_USE_OPENBLAS)
    target_link_libraries(${target} PUBLIC ${UAVBENCH_OPENBLAS_LIBRARY})
  endif()
  if(UAVBENCH_OPENMP)
    find_package(OpenMP REQUIRED)
    target_link_libraries(${target} PUBLIC OpenMP::OpenMP_CXX)
  endif()
endfunction()
uavbench_rl_configure_backend(uavbench_rl)

# GCC 12 warns falsely inside its own AVX-512 intrinsics once Eigen's float
# products are inlined (-Wmaybe-uninitialized on _mm512_undefined_*, GCC bug
# 105593, fixed in GCC 13). Public: every unit that instantiates the rl
# products (tests, benchmarks) meets it. Only for the affected compilers.
target_compile_options(uavbench_rl PUBLIC
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)
# The same false positive, as -Wuninitialized, in the sanitizer build's
# AVX-512 code (_mm512_min_ps under Eigen's fast tanh in rl/sac.cpp).
if(UAVBENCH_SANITIZE)
  target_compile_options(uavbench_rl PUBLIC
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-uninitialized>)
endif()
add_library(uavbench::rl ALIAS uavbench_rl)
uavbench_install_target(uavbench_rl rl)
