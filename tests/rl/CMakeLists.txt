uavbench_add_test(rl_nn_test
  SOURCES mlp_test.cpp adam_test.cpp squashed_gaussian_test.cpp agent_gradient_test.cpp policy_average_test.cpp
          learning_rate_decay_test.cpp
  LIBS uavbench_rl)

# The update path compiled again with Eigen's allocation check on and its
# asserts live (-UNDEBUG): an allocation inside update() then aborts.
add_library(uavbench_rl_malloc_checked STATIC EXCLUDE_FROM_ALL ${UAVBENCH_RL_UPDATE_SOURCES})
target_include_directories(uavbench_rl_malloc_checked PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(uavbench_rl_malloc_checked PUBLIC EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(uavbench_rl_malloc_checked PUBLIC -UNDEBUG)
# GCC 12's false -Wmaybe-uninitialized in AVX-512 intrinsics (see rl/nn/CMakeLists.txt).
target_compile_options(uavbench_rl_malloc_checked PUBLIC
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)
target_link_libraries(uavbench_rl_malloc_checked PUBLIC uavbench_env Eigen3::Eigen)
uavbench_rl_configure_backend(uavbench_rl_malloc_checked)
uavbench_add_test(rl_no_allocation_test
  SOURCES no_allocation_test.cpp
  LIBS uavbench_rl_malloc_checked)

uavbench_add_test(rl_replay_test
  SOURCES replay_buffer_test.cpp hindsight_relabeller_test.cpp checkpoint_test.cpp demonstration_buffer_test.cpp
  LIBS uavbench_rl)

uavbench_add_test(rl_training_test
  SOURCES tiny_goal_task_test.cpp policy_evaluation_test.cpp trainer_test.cpp training_log_test.cpp exploring_start_test.cpp demonstration_test.cpp reverse_curriculum_test.cpp
    demonstration_training_test.cpp landing_margin_test.cpp goal_features_test.cpp
  LIBS uavbench_rl)

if(UAVBENCH_MUJOCO)
  uavbench_add_test(rl_mujoco_training_test
    SOURCES mujoco_training_test.cpp velocity_goal_relabelling_test.cpp environment_test.cpp
    LIBS uavbench_rl)
endif()
