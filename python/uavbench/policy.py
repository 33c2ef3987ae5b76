"""Trained policies: ``load_policy(DIR).act(obs)``, the deterministic torque ``uavbench eval`` flies, bit for bit."""

import os

import numpy as np

from . import _core


class Policy:
    """A train directory's policy; act() on one observation [7] (a float) or a batch [N, 7] (an array [N])."""

    def __init__(self, directory, checkpoint="policy"):
        self._policy = _core.Policy(os.fspath(directory), checkpoint)

    @property
    def agent(self):
        return self._policy.agent

    @property
    def episode(self):
        return self._policy.episode

    @property
    def file(self):
        return self._policy.file

    def act(self, observation):
        """The torque for [x, y, z, psi, psi_dot, gx, gy]; a goal environment's dict works too."""
        if isinstance(observation, dict):
            observation = np.concatenate([np.asarray(observation["observation"], dtype=np.float64),
                                          np.asarray(observation["desired_goal"], dtype=np.float64)], axis=-1)
        return self._policy.act(np.asarray(observation, dtype=np.float64))

    def __repr__(self):
        return repr(self._policy)


def load_policy(directory, checkpoint="policy"):
    """The policy of `uavbench train --out DIR`: its policy.bin (final) or best.bin (checkpoint="best")."""
    return Policy(directory, checkpoint)
