# Transitions kept for learning: the replay buffer the agents sample from
# and the demonstration buffer beside it. Knows core and nn; no agent, no
# environment (hindsight relabelling asks the environment for rewards, so
# it lives in training).
uavbench_rl_room(replay
  UPDATE_SOURCES replay_buffer.cpp
  SOURCES demonstration_buffer.cpp
  LINKS uavbench_rl_nn)
