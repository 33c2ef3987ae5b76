# The agents: the Agent interface, the shared actor-critic, SAC, DDPG, TD3,
# their table (agent_registry) and the environment kinds an entry says it
# can run (environment_kind: names of kinds, no environment). Knows core,
# nn and replay; nothing of the training loop or any environment.
# All of it is on the update path; environment_kind too, as the kinds an
# agent's entry runs (the scene -> kind lookup is the environment
# registry's, in training).
uavbench_rl_room(agents
  UPDATE_SOURCES
    agent.cpp
    actor_critic.cpp
    sac.cpp
    ddpg.cpp
    td3.cpp
    agent_registry.cpp
    environment_kind.cpp
  LINKS uavbench_rl_replay)
