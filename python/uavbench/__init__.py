"""uavbench in Python: the UAV scenes as Gymnasium environments, the planners, replay, tracking and trained policies.

    import uavbench
    env = uavbench.make("env2-random")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step([0.1])

See docs/python.md.
"""

from . import _arguments, _core
from ._gymnasium import HAVE_GYMNASIUM, spaces
from .environment import UavEnv
from .goal_environment import UavGoalEnv
from .locomotion_environment import LocomotionEnv
from .paths import Path, path_from_arrays, read_path
from .planning import plan, planners
from .policy import Policy, load_policy
from .scoring import replay, track
from .vector_environment import VectorEnv

__version__ = _core.__version__
Scene = _core.Scene
PlanResult = _core.PlanResult
load_scene = _core.load_scene
parse_scene = _core.parse_scene

_MAKE_SETTINGS = ("goal_conditioned", "max_episode_steps", "render_mode")


def scenes():
    """The built-in scenes' names."""
    return list(_core.scene_names())


def tasks():
    """The MuJoCo locomotion tasks, as make() takes them ("mujoco:hopper", ...); none in a build without MuJoCo."""
    return ["mujoco:" + name for name in _core.locomotion_task_names()]


def make(scene, **settings):
    """An environment of `scene`: a built-in name, a scene YAML file, a Scene, or a MuJoCo task "mujoco:TASK".

    Settings: goal_conditioned=True for the dict observation of a GoalEnv
    (UavGoalEnv), max_episode_steps=N to truncate episodes after N steps
    (a MuJoCo task's default: 1000), render_mode="rgb_array" for render()'s
    top view of a UAV scene.
    """
    if isinstance(scene, str) and scene.startswith("mujoco:"):
        _arguments.known_settings("make", settings, ("max_episode_steps",))
        return LocomotionEnv(scene, max_episode_steps=settings.get("max_episode_steps"))
    _arguments.known_settings("make", settings, _MAKE_SETTINGS)
    scene = _arguments.scene_argument(scene)
    kind = UavGoalEnv if settings.get("goal_conditioned", False) else UavEnv
    return kind(scene, max_episode_steps=settings.get("max_episode_steps"), render_mode=settings.get("render_mode"))


def make_vector(scene, num_envs, **settings):
    """`num_envs` copies of `scene` stepped together in C++, auto-resetting (VectorEnv).

    Settings: max_episode_steps=N.
    """
    _arguments.known_settings("make_vector", settings, ("max_episode_steps",))
    return VectorEnv(_arguments.scene_argument(scene), num_envs, max_episode_steps=settings.get("max_episode_steps"))


__all__ = [
    "HAVE_GYMNASIUM", "LocomotionEnv", "Path", "PlanResult", "Policy", "Scene", "UavEnv", "UavGoalEnv", "VectorEnv", "load_policy",
    "load_scene", "make", "make_vector", "parse_scene", "path_from_arrays", "plan", "planners", "read_path", "replay",
    "scenes", "spaces", "tasks", "track",
]
