"""Checks of the keyword arguments the module's functions take, with one-line errors."""

import numbers
import os

from . import _core


def scene_argument(scene):
    """A Scene, a built-in name or a scene YAML file (os.PathLike too)."""
    if isinstance(scene, _core.Scene):
        return scene
    if isinstance(scene, (str, os.PathLike)):
        return _core.load_scene(os.fspath(scene))
    raise TypeError(f"scene: expected a name, a YAML file or a uavbench.Scene, got {type(scene).__name__}")


def known_settings(function, given, known):
    """ValueError naming the first setting `function` does not take."""
    for key in given:
        if key not in known:
            raise ValueError(f"{function}: unknown setting '{key}' (known: {', '.join(sorted(known))})")


def setting_text(value):
    """A Python value as `--set key=value` spells it (true/false, round-trip floats)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def episode_limit(max_episode_steps):
    """0 (no limit) for None; a positive int otherwise."""
    if max_episode_steps is None:
        return 0
    if isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int) or max_episode_steps < 1:
        raise ValueError(f"max_episode_steps={max_episode_steps!r}: must be an int >= 1 (or None: no limit)")
    return max_episode_steps


def seed_argument(seed, name="seed"):
    """A seed as the CLI's --seed takes it: an integer (NumPy's too) in [0, 2^64)."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or not 0 <= seed < 2**64:
        raise ValueError(f"{name}={seed!r}: must be an int in [0, 2^64)")
    return int(seed)
