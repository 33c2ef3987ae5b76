"""With a `gymnasium` importable, the environments subclass gymnasium.Env and use gymnasium.spaces.

Gymnasium is not a Debian package, so a stand-in with its names (Env with
its seeding, spaces.Box and spaces.Dict) is put first on the path of a
fresh interpreter: what is checked is that the module picks them up, not
Gymnasium itself.
"""

import os
import subprocess
import sys
import textwrap

STAND_IN = {
    "gymnasium/__init__.py": """
        import numpy as np

        class Env:
            metadata = {"render_modes": []}
            render_mode = None
            spec = None
            _np_random = None

            def reset(self, *, seed=None, options=None):
                if seed is not None:
                    self._np_random = np.random.default_rng(seed)

            @property
            def unwrapped(self):
                return self

            def close(self):
                pass

        from . import spaces  # after Env: the stand-in's spaces import uavbench, which imports this
        """,
    "gymnasium/spaces.py": """
        import uavbench.spaces as ours

        class Box(ours.Box):
            pass

        class Dict(ours.Dict):
            pass
        """,
}

CHECK = """
    import gymnasium
    import uavbench
    from environment_checker import check_env

    assert uavbench.HAVE_GYMNASIUM
    for kind in (uavbench.UavEnv, uavbench.UavGoalEnv, uavbench.LocomotionEnv):
        assert issubclass(kind, gymnasium.Env), kind
    env = uavbench.make("env2-random")
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    goal_env = uavbench.make("env2-random", goal_conditioned=True)
    assert isinstance(goal_env.observation_space, gymnasium.spaces.Dict)
    check_env(env)
    check_env(goal_env)
    env.reset(seed=3)
    assert env.unwrapped._np_random is not None
    print("wired")
"""


def test_the_environments_subclass_gymnasium_when_it_is_importable(tmp_path):
    for name, text in STAND_IN.items():
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text(textwrap.dedent(text))
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.pathsep.join([str(tmp_path), here, os.environ.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(CHECK)], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": path})
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "wired"


def test_without_gymnasium_the_plain_classes_carry_the_same_attributes():
    import uavbench

    assert not uavbench.HAVE_GYMNASIUM
    env = uavbench.make("env1")
    assert isinstance(env.action_space, uavbench.spaces.Box)
    env.reset(seed=3)
    first = env.np_random.random()
    env.reset(seed=3)
    assert env.np_random.random() == first
