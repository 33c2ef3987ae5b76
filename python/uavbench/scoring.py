"""Replay and tracking of any path: the same scores as the CLI's run.json and summary.json."""

import json
import os

from . import _arguments, _core
from .paths import Path, path_from_arrays


def _path_argument(path, scene):
    if isinstance(path, Path):
        return path
    if isinstance(path, (str, os.PathLike)):
        return _core.read_path(os.fspath(path))
    if isinstance(path, tuple) and len(path) == 2:
        return path_from_arrays(path[0], path[1], scene=scene)
    raise TypeError("path: expected a uavbench.Path, a path.csv file or a tuple (states [N, 5], torques [N - 1])")


def replay(scene, path, goal=None):
    """The replay score of `path` in `scene`: plan/run.json's "replay" record.

    Its torques are flown from its first state (inside the scene's start
    ranges) towards `goal` (default: the scene's nominal goal). Keys:
    return, landed, clean, collided, collision_steps, steps, min_clearance
    (None without obstacles), max_state_difference (None when lengths differ).
    """
    scene = _arguments.scene_argument(scene)
    path = _path_argument(path, scene)
    return json.loads(_core.replay_record(scene, path, None if goal is None else [float(g) for g in goal]))


def track(path, scene=None, vehicle=None):
    """Tracking errors of the tilted hexarotor flying `path` (eval/summary.json's track_* figures).

    With a scene, what ``uavbench eval --path`` tracks: the path's torques
    replayed in it, its obstacles deciding the tracked vehicle's collisions.
    `vehicle`: a vehicle YAML file (default: parameter set A).
    """
    scene = None if scene is None else _arguments.scene_argument(scene)
    path = _path_argument(path, scene)
    return _core.track(path, scene, None if vehicle is None else os.fspath(vehicle))
