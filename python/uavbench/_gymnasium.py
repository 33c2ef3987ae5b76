"""Gymnasium when it is importable, the same attributes on plain classes when not.

With ``gymnasium`` installed the environments subclass ``gymnasium.Env`` (and
the goal form ``gymnasium_robotics``'s ``GoalEnv`` where that is installed)
and their spaces are ``gymnasium.spaces``; without it, ``Env`` below keeps
Gymnasium's seeding contract (``reset(seed=...)`` seeds ``np_random``) and
``uavbench.spaces`` stands in for the spaces (docs/python.md, "Without Gymnasium").
"""

import numpy as np


class Closable:
    """close() and the with-statement, as gymnasium's environments have them."""

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gymnasium
    from gymnasium import spaces

    Env = _gymnasium.Env
    HAVE_GYMNASIUM = True
except ImportError:
    from . import spaces  # noqa: F401  (re-exported)

    HAVE_GYMNASIUM = False

    class Env(Closable):
        """What gymnasium.Env gives an environment: metadata, seeding, unwrapped."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        @property
        def unwrapped(self):
            return self

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = np.random.default_rng(seed)

        def render(self):
            return None

try:  # pragma: no cover - depends on what is installed
    from gymnasium_robotics.core import GoalEnv
except ImportError:
    GoalEnv = Env
