"""N copies of a UAV scene stepped in C++ by one call on batched arrays.

The API of Gymnasium 0.29's vector environments (``num_envs``,
``single_observation_space``, ``single_action_space``, batched spaces,
``reset`` and ``step`` on arrays) with its auto-reset: a copy whose episode
ends (terminated or truncated) is reset in the same step, so the returned
observation is the next episode's first, and
``info["final_observation"]`` (object array, mask
``info["_final_observation"]``) holds the observation the episode ended in;
``info["start_reward"]`` is the new episode's r(s_0, g) (0 where none began).
Copy i's episodes are seeded seed + i, seed + i + N, seed + i + 2N, ...
from the seed of the last ``reset(seed=...)`` (docs/python.md,
"Vector environment").
"""

import numpy as np

from . import _arguments, _core
from ._gymnasium import Closable, spaces
from .environment import action_box, fresh_seed, observation_box


def _batched(box, count):
    return spaces.Box(low=np.tile(box.low, (count, 1)), high=np.tile(box.high, (count, 1)),
                      shape=(count,) + box.shape, dtype=box.dtype)


class VectorEnv(Closable):
    """``num_envs`` copies of one scene, auto-resetting; observations [N, 7], actions [N] or [N, 1]."""

    metadata = {"render_modes": [], "autoreset": True}
    render_mode = None
    is_vector_env = True

    def __init__(self, scene, num_envs, max_episode_steps=None):
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r}: must be an int >= 1")
        self.scene = scene
        self.num_envs = num_envs
        self.max_episode_steps = max_episode_steps
        self._batch = _core.EnvironmentBatch(scene, num_envs, _arguments.episode_limit(max_episode_steps), True)
        self.single_observation_space = observation_box(scene)
        self.single_action_space = action_box(scene)
        self.observation_space = _batched(self.single_observation_space, num_envs)
        self.action_space = _batched(self.single_action_space, num_envs)

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError("VectorEnv.reset: takes no options (each copy starts from its seed)")
        seed = fresh_seed() if seed is None else _arguments.seed_argument(seed)
        if seed + self.num_envs > 2**64:
            raise ValueError(f"seed={seed}: the copies' seeds seed + i must stay below 2^64")
        observations, start_rewards = self._batch.reset_all(seed)
        seeds = seed + np.arange(self.num_envs, dtype=np.uint64)
        return observations, {"seed": seeds, "start_reward": start_rewards}

    def step(self, actions):
        torques = np.asarray(actions, dtype=np.float64)
        if torques.size != self.num_envs:
            raise ValueError(f"actions: expected {self.num_envs} torques (shape ({self.num_envs},) or ({self.num_envs}, 1)), "
                             f"got {torques.size} values")
        out = self._batch.step(torques.reshape(-1))
        ended = out["terminated"] | out["truncated"]
        info = {
            "state": out["final_observation"][:, :5],
            "is_success": out["success"],
            "collision": out["collision"],
            "seed": out["seed"],
            "start_reward": out["start_reward"],
            "_final_observation": ended,
        }
        final = np.empty(self.num_envs, dtype=object)
        for i in np.flatnonzero(ended):
            final[i] = out["final_observation"][i]
        info["final_observation"] = final
        return out["observation"], out["reward"], out["terminated"], out["truncated"], info

    def __repr__(self):
        return f"<uavbench.VectorEnv {self.scene.name} x {self.num_envs}>"
