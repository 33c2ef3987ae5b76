"""A MuJoCo locomotion task (mujoco:hopper, walker2d, halfcheetah, ant) as a Gymnasium environment.

The task's own observation (float64) and actions in [-1, 1] per actuator,
mapped onto its control ranges; ``terminated`` when the task says the body
fell, ``truncated`` at ``max_episode_steps`` (1000, Gymnasium's TimeLimit);
``reset(seed=s)`` draws the reset noise from s, the same seed giving the
same episode to the bit (docs/mujoco.md).
"""

import numpy as np

from . import _arguments, _core
from ._gymnasium import Env, spaces
from .environment import fresh_seed

PREFIX = "mujoco:"


def task_of(scene):
    """The task name of "mujoco:TASK", with the CLI's refusal of one that is not there."""
    task = scene[len(PREFIX):]
    if not _core.have_mujoco:
        raise ValueError(f"scene '{scene}': this build has no MuJoCo tasks (configured with -DUAVBENCH_MUJOCO=OFF)")
    if task.endswith("-velocity"):
        raise ValueError(f"scene '{scene}': the velocity-goal tasks are not in the Python module yet; use mujoco:"
                         f"{task[:-len('-velocity')]}")
    return task


class LocomotionEnv(Env):
    """One MuJoCo locomotion task with Gymnasium 0.29's API."""

    metadata = {"render_modes": []}

    def __init__(self, scene, max_episode_steps=None):
        self.task = task_of(scene)
        limit = 1000 if max_episode_steps is None else _arguments.episode_limit(max_episode_steps)
        self._environment = _core.LocomotionEnvironment(self.task, limit)
        self.max_episode_steps = limit
        size = self._environment.observation_size
        self.observation_space = spaces.Box(low=-np.inf, high=np.inf, shape=(size,), dtype=np.float64)
        self.action_space = spaces.Box(low=-1.0, high=1.0, shape=(self._environment.action_size,), dtype=np.float64)
        self._next_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seed = _arguments.seed_argument(seed)
        super().reset(seed=seed)
        if options:
            raise ValueError("reset: a MuJoCo task takes no options")
        if seed is not None:
            self._next_seed = seed
        elif self._next_seed is None:
            self._next_seed = fresh_seed()
        episode_seed = self._next_seed
        self._next_seed = (episode_seed + 1) % 2**64
        return self._environment.reset(episode_seed), {"seed": episode_seed}

    def step(self, action):
        observation, reward, terminated, truncated, velocity = self._environment.step(np.asarray(action, dtype=np.float64))
        return observation, float(reward), bool(terminated), bool(truncated), {"forward_velocity": velocity}

    def __repr__(self):
        return f"<uavbench.LocomotionEnv {PREFIX}{self.task}>"
