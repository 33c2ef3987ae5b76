"""Paths from NumPy arrays or files: how any learner's flight reaches the replay every method goes through."""

import os

import numpy as np

from . import _arguments, _core

Path = _core.Path


def path_from_arrays(states, torques, dt=None, scene=None):
    """A Path of states [N, 5] and the torques [N - 1] (or [N], the last ignored) applied from them.

    Samples are t = i dt; dt is the scene's when a scene is given, else required.
    """
    if dt is None:
        if scene is None:
            raise ValueError("path_from_arrays: give dt or the scene whose dt the samples are spaced by")
        dt = _arguments.scene_argument(scene).dt
    return _core.path_from_arrays(np.asarray(states, dtype=np.float64), np.asarray(torques, dtype=np.float64).reshape(-1),
                                  float(dt))


def read_path(file):
    """A path.csv (t,x,y,z,psi,psi_dot,tau by name; a rollout trajectory works)."""
    return _core.read_path(os.fspath(file))
