# The agents: the Agent interface, the shared actor-critic, SAC, DDPG, TD3,
# their table (agent_registry) and the environment kinds an entry says it
# can run (environment_kind: names of kinds, no environment). Knows core,
# nn and replay; nothing of the training loop or any environment.

# All of it is on the update path (rl/CMakeLists.txt); environment_kind too,
# as the kinds an agent's entry runs (the scene -> kind lookup is the
# environment registry's, in training).
set(UAVBENCH_RL_AGENTS_UPDATE_SOURCES
  agent.cpp
  actor_critic.cpp
  sac.cpp
  ddpg.cpp
  td3.cpp
  agent_registry.cpp
  environment_kind.cpp)
add_library(uavbench_rl_agents ${UAVBENCH_RL_AGENTS_UPDATE_SOURCES})
list(TRANSFORM UAVBENCH_RL_AGENTS_UPDATE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(UAVBENCH_RL_AGENTS_UPDATE_SOURCES ${UAVBENCH_RL_AGENTS_UPDATE_SOURCES} PARENT_SCOPE)
target_include_directories(uavbench_rl_agents PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(uavbench_rl_agents PUBLIC uavbench_rl_replay)
add_library(uavbench::rl_agents ALIAS uavbench_rl_agents)
uavbench_install_target(uavbench_rl_agents rl_agents)
