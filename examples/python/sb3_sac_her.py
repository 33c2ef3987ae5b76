"""SAC with HER from Stable-Baselines3 on a uavbench goal environment (for users who have SB3 and Gymnasium).

    pip install stable-baselines3          # not a Debian package: this script is not run by the tests
    PYTHONPATH=build/python python3 examples/python/sb3_sac_her.py

The goal form's dict observation and its vectorised compute_reward are what
HerReplayBuffer relabels through (docs/python.md, "The goal form"); the
trained policy's flight is scored by the project's replay like any other.
"""

import numpy as np
from stable_baselines3 import SAC, HerReplayBuffer

import uavbench

env = uavbench.make("env1-random", goal_conditioned=True)
model = SAC(
    "MultiInputPolicy",
    env,
    replay_buffer_class=HerReplayBuffer,
    replay_buffer_kwargs={"n_sampled_goal": 4, "goal_selection_strategy": "future"},
    learning_starts=1000,
    verbose=1,
)
model.learn(total_timesteps=50_000)

observation, info = env.reset(options={"start": env.scene.nominal_start, "goal": env.scene.nominal_goal})
states, torques, done = [info["state"]], [], False
while not done:
    action, _ = model.predict(observation, deterministic=True)
    observation, _, terminated, truncated, info = env.step(action)
    states.append(info["state"])
    torques.append(float(action[0]))
    done = terminated or truncated
path = uavbench.path_from_arrays(np.array(states), np.array(torques), scene="env1-random")
print(uavbench.replay("env1-random", path))
