# Transitions kept for learning: the replay buffer the agents sample from
# and the demonstration buffer beside it. Knows core and nn; no agent, no
# environment (hindsight relabelling asks the environment for rewards, so
# it lives in training).

# The part of this room an agent's update() runs (rl/CMakeLists.txt).
set(UAVBENCH_RL_REPLAY_UPDATE_SOURCES
  replay_buffer.cpp)
add_library(uavbench_rl_replay
  ${UAVBENCH_RL_REPLAY_UPDATE_SOURCES}
  demonstration_buffer.cpp)
list(TRANSFORM UAVBENCH_RL_REPLAY_UPDATE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(UAVBENCH_RL_REPLAY_UPDATE_SOURCES ${UAVBENCH_RL_REPLAY_UPDATE_SOURCES} PARENT_SCOPE)
target_include_directories(uavbench_rl_replay PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_rl_replay PUBLIC uavbench_rl_nn)
add_library(uavbench::rl_replay ALIAS uavbench_rl_replay)
uavbench_install_target(uavbench_rl_replay rl_replay)
