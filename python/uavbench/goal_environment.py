"""The goal form of a UAV scene: Gymnasium's GoalEnv, as SB3's HerReplayBuffer relabels it.

The observation is a dict: ``observation`` the state ``[x, y, z, psi,
psi_dot]``, ``achieved_goal`` its ``(x, y)``, ``desired_goal`` the landing
square's centre ``(gx, gy)``. The reward depends on the whole state reached
(altitude, obstacles), which every step's ``info["state"]`` carries, so
``compute_reward(achieved_goal, desired_goal, info)`` scores a step as the
environment would have, had the desired goal been another: on one step (an
info dict) or on a batch (an array or list of info dicts, or one dict whose
"state" is an [N, 5] array), vectorised in C++.
"""

import numpy as np

from ._gymnasium import GoalEnv, spaces
from .environment import UavEnv


def _states_of(info, rows):
    """The reached states [rows, 5] from one info dict, a batch of them, or a dict of arrays."""
    if isinstance(info, dict):
        states = np.asarray(info["state"], dtype=np.float64)
    else:
        states = np.asarray([entry["state"] for entry in np.asarray(info, dtype=object).reshape(-1)], dtype=np.float64)
    return states.reshape(rows, 5)


class UavGoalEnv(UavEnv, GoalEnv):
    """A UAV scene with a dict observation and vectorised compute_reward / compute_terminated."""

    def __init__(self, scene, max_episode_steps=None, render_mode=None):
        super().__init__(scene, max_episode_steps=max_episode_steps, render_mode=render_mode)
        flat = self.observation_space
        self.observation_space = spaces.Dict({
            "observation": spaces.Box(low=flat.low[:5], high=flat.high[:5], shape=(5,), dtype=np.float64),
            "achieved_goal": spaces.Box(low=-np.inf, high=np.inf, shape=(2,), dtype=np.float64),
            "desired_goal": spaces.Box(low=flat.low[5:], high=flat.high[5:], shape=(2,), dtype=np.float64),
        })

    def _observe(self, observation):
        return {
            "observation": observation[:5].copy(),
            "achieved_goal": observation[:2].copy(),
            "desired_goal": observation[5:].copy(),
        }

    def _score(self, scorer, desired_goal, info):
        desired = np.asarray(desired_goal, dtype=np.float64)
        single = desired.ndim == 1
        rows = 1 if single else int(np.prod(desired.shape[:-1]))
        values = scorer(desired.reshape(rows, 2), _states_of(info, rows))
        return values[0] if single else values.reshape(desired.shape[:-1])

    def compute_reward(self, achieved_goal, desired_goal, info):
        """r(s, g) of the reached state s (info["state"]) towards each desired goal g."""
        reward = self._score(self._batch.compute_rewards, desired_goal, info)
        return float(reward) if np.ndim(reward) == 0 else reward

    def compute_terminated(self, achieved_goal, desired_goal, info):
        """done(s, g): landed in g's square, on the ground, or (where the scene ends on one) collided."""
        terminated = self._score(self._batch.compute_terminated, desired_goal, info)
        return bool(terminated) if np.ndim(terminated) == 0 else terminated

    def compute_truncated(self, achieved_goal, desired_goal, info):
        """A time limit does not depend on the goal: never truncated by relabelling."""
        desired = np.asarray(desired_goal)
        return False if desired.ndim == 1 else np.zeros(desired.shape[:-1], dtype=bool)

    def __repr__(self):
        return f"<uavbench.UavGoalEnv {self.scene.name}>"
