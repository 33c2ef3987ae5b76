# The learners, as four rooms built in the order of their dependencies
# (docs/layout.md): nn <- replay <- agents <- training.
#   nn/        networks, activations, Adam, the squashed Gaussian, binary
#              files, the seeded streams, the math backend; knows only core
#   replay/    the replay and demonstration buffers
#   agents/    Agent, SAC, DDPG, TD3 and their table (agent_registry)
#   training/  the one room that knows an environment: the environment
#              interface with the UAV scene and (when the build has them)
#              the MuJoCo tasks behind it, the off-policy loop, its state,
#              logs, checkpoints, evaluation, relabelling, demonstrations
#              and curricula; depends on uavbench_env, and on
#              uavbench_mujoco only where UAVBENCH_MUJOCO is on
# uavbench_rl (uavbench::rl) links all four.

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

# uavbench_rl_room(ROOM UPDATE_SOURCES src... SOURCES src... LINKS target...)
# One room of rl: the library uavbench_rl_ROOM (uavbench::rl_ROOM), public
# links LINKS. UPDATE_SOURCES are the part of it an agent's update() runs:
# they join UAVBENCH_RL_UPDATE_SOURCES below, and the library joins
# UAVBENCH_RL_ROOM_TARGETS.
function(uavbench_rl_room room)
  cmake_parse_arguments(ARG "" "" "UPDATE_SOURCES;SOURCES;LINKS" ${ARGN})
  set(target uavbench_rl_${room})
  add_library(${target} ${ARG_UPDATE_SOURCES} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  target_link_libraries(${target} PUBLIC ${ARG_LINKS})
  list(TRANSFORM ARG_UPDATE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set_property(GLOBAL APPEND PROPERTY UAVBENCH_RL_UPDATE_SOURCES ${ARG_UPDATE_SOURCES})
  set_property(GLOBAL APPEND PROPERTY UAVBENCH_RL_ROOM_TARGETS ${target})
  add_library(uavbench::rl_${room} ALIAS ${target})
  uavbench_install_target(${target} rl_${room})
endfunction()

foreach(part nn replay agents training)
  add_subdirectory(${part})
endforeach()

# The update path: everything an agent's update() runs, from the rooms it
# spans (nn, replay, agents). Built a second time with Eigen's allocation
# check switched on for the no-allocation test (tests/rl), hence a list of
# its own.
get_property(update_sources GLOBAL PROPERTY UAVBENCH_RL_UPDATE_SOURCES)
set(UAVBENCH_RL_UPDATE_SOURCES ${update_sources} PARENT_SCOPE)
# The rooms' libraries, for what must build them alike (the Python
# module compiles them position-independent).
get_property(room_targets GLOBAL PROPERTY UAVBENCH_RL_ROOM_TARGETS)
set(UAVBENCH_RL_ROOM_TARGETS ${room_targets} PARENT_SCOPE)

# The four rooms as one target, the one that users of the whole learner
# (the CLI, the suites, examples/custom-agent, find_package(uavbench)) link.
add_library(uavbench_rl INTERFACE)
target_link_libraries(uavbench_rl INTERFACE uavbench_rl_training)
add_library(uavbench::rl ALIAS uavbench_rl)
uavbench_install_target(uavbench_rl rl)
