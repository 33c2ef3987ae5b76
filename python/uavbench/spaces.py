"""Box and Dict with gymnasium.spaces' attributes, for a Python without Gymnasium.

Only what an environment's users read: ``shape``, ``dtype``, ``low``, ``high``,
``sample()``, ``contains()``, ``seed()``; with Gymnasium installed its own
spaces are used instead (uavbench._gymnasium).
"""

import numpy as np


class Box:
    """A box in R^n: ``low <= x <= high`` elementwise (infinite bounds allowed)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        self._np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._np_random

    def sample(self):
        # Unbounded sides as gymnasium.spaces.Box draws them: normal or exponential.
        low, high = self.low, self.high
        finite_low, finite_high = np.isfinite(low), np.isfinite(high)
        x = np.empty(self.shape, dtype=np.float64)
        both = finite_low & finite_high
        x[both] = self._np_random.uniform(low[both], high[both])
        neither = ~finite_low & ~finite_high
        x[neither] = self._np_random.normal(size=int(neither.sum()))
        only_low = finite_low & ~finite_high
        x[only_low] = low[only_low] + self._np_random.exponential(size=int(only_low.sum()))
        only_high = ~finite_low & finite_high
        x[only_high] = high[only_high] - self._np_random.exponential(size=int(only_high.sum()))
        return x.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


class Dict:
    """Named sub-spaces, as a goal environment's observation has them."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        for i, space in enumerate(self.spaces.values()):
            space.seed(None if seed is None else seed + i)
        return [seed]

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def items(self):
        return self.spaces.items()

    def sample(self):
        return {key: space.sample() for key, space in self.spaces.items()}

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(self.spaces[k].contains(v) for k, v in x.items())

    __contains__ = contains

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {v}" for k, v in self.spaces.items()) + ")"
