"""One UAV scene as a Gymnasium environment (docs/python.md, "Environments").

The observation is the paper's merged state and goal
``[x, y, z, psi, psi_dot, gx, gy]`` (float64, unnormalised) and the action
the yaw torque ``[tau]`` in the scene's bounds (clipped). A step reaches
``s_{t+1}`` and pays ``r(s_{t+1}, g)``; ``terminated`` is the scene's end
(landing, the ground, a collision where the scene ends on one);
``truncated`` only with ``max_episode_steps``. The paper's return of an
episode adds the start's reward, ``info["start_reward"]`` of reset(), to
the step rewards: that is what ``uavbench rollout`` reports as "return".
"""

import secrets

import numpy as np

from . import _arguments, _core
from ._gymnasium import Env, spaces
from .top_view import top_view

_INFINITE = np.inf


def observation_box(scene):
    """Box of [x, y, z, psi, psi_dot, gx, gy]: the state unbounded (no walls), the goal in its ranges."""
    goal = scene.goal_ranges
    low = np.array([-_INFINITE] * 5 + [goal["x"][0], goal["y"][0]])
    high = np.array([_INFINITE] * 5 + [goal["x"][1], goal["y"][1]])
    return spaces.Box(low=low, high=high, shape=(7,), dtype=np.float64)


def action_box(scene):
    tau_min, tau_max = scene.torque_bounds
    return spaces.Box(low=tau_min, high=tau_max, shape=(1,), dtype=np.float64)


def torque_of(action):
    """The torque of one action: a number or an array of one value."""
    values = np.asarray(action, dtype=np.float64).reshape(-1)
    if values.size != 1:
        raise ValueError(f"action: expected one torque (shape (1,)), got {values.size} values")
    return values


def fresh_seed():
    """A seed for a first reset() without one, as Gymnasium draws entropy."""
    return secrets.randbits(63)


class UavEnv(Env):
    """A UAV scene, fixed or randomised, with Gymnasium 0.29's API.

    ``reset(seed=s)`` starts the episode ``uavbench rollout --seed s`` flies;
    ``reset()`` without a seed continues with the next one (s + 1, ...).
    ``options={"start": [x, y, z, psi, psi_dot], "goal": [gx, gy]}`` starts
    there instead.
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scene, max_episode_steps=None, render_mode=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode={render_mode!r}: expected None or 'rgb_array' (the top view)")
        self.render_mode = render_mode
        self._trail = []
        self.scene = scene
        self._batch = _core.EnvironmentBatch(scene, 1, _arguments.episode_limit(max_episode_steps), False)
        self.max_episode_steps = max_episode_steps
        self.observation_space = observation_box(scene)
        self.action_space = action_box(scene)
        self._next_seed = None

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            seed = _arguments.seed_argument(seed)
        super().reset(seed=seed)
        options = dict(options or {})
        _arguments.known_settings("reset options", options, ("start", "goal"))
        if seed is not None:
            self._next_seed = seed
        elif self._next_seed is None:
            self._next_seed = fresh_seed()
        if "start" in options or "goal" in options:
            start = options.get("start", self.scene.nominal_start)
            goal = options.get("goal", self.scene.nominal_goal)
            observation, start_reward = self._batch.reset_one_to(0, start, goal)
            episode_seed = None
        else:
            episode_seed = self._next_seed
            observation, start_reward = self._batch.reset_one(0, episode_seed)
            self._next_seed = (episode_seed + 1) % 2**64
        self._trail = [observation[:2].copy()]
        self._goal = observation[5:].copy()
        info = {"seed": episode_seed, "start_reward": start_reward, "state": observation[:5].copy()}
        return self._observe(observation), info

    def step(self, action):
        out = self._batch.step(torque_of(action))
        observation = out["observation"][0]
        if self.render_mode is not None:
            self._trail.append(observation[:2].copy())
        info = {
            "state": observation[:5].copy(),
            "is_success": bool(out["success"][0]),
            "collision": bool(out["collision"][0]),
        }
        return (self._observe(observation), float(out["reward"][0]), bool(out["terminated"][0]),
                bool(out["truncated"][0]), info)

    def _observe(self, observation):
        return observation

    def render(self):
        """With render_mode="rgb_array": the top view of the episode so far (uavbench.top_view)."""
        if self.render_mode != "rgb_array" or not self._trail:
            return None
        return top_view(self.scene, self._trail, self._goal)

    def __repr__(self):
        return f"<uavbench.UavEnv {self.scene.name}>"
