"""Every built-in scene, in its flat and its goal form, passes the checker of Gymnasium's env_checker rules."""

import numpy as np
import pytest

import uavbench
from environment_checker import check_env


@pytest.mark.parametrize("scene", uavbench.scenes())
@pytest.mark.parametrize("goal_conditioned", [False, True])
def test_every_built_in_scene_passes_the_checker(scene, goal_conditioned):
    check_env(uavbench.make(scene, goal_conditioned=goal_conditioned))


def test_the_built_in_scenes_are_the_cli_scenes(cli):
    listed = [line.split()[0] for line in cli.run("scenes").stdout.splitlines() if line.strip()]
    assert uavbench.scenes() == listed


def test_the_spaces_are_the_scene_bounds():
    env = uavbench.make("env2")
    assert env.action_space.shape == (1,) and env.action_space.dtype == np.float64
    assert (env.action_space.low[0], env.action_space.high[0]) == (-0.5, 0.5)
    assert env.observation_space.shape == (7,)
    assert list(env.observation_space.low[5:]) == [0.0, 0.0] == list(env.observation_space.high[5:])


def test_max_episode_steps_truncates_without_terminating():
    env = uavbench.make("env1", max_episode_steps=3)
    env.reset(seed=0)
    outcomes = [env.step([0.0])[2:4] for _ in range(3)]
    assert outcomes == [(False, False), (False, False), (False, True)]


def test_a_goal_relabelled_onto_the_reached_square_pays_the_landing_bonus():
    env = uavbench.make("env1", goal_conditioned=True)
    env.reset(seed=0)
    observation, reward, _, _, info = env.step([0.0])
    achieved = observation["achieved_goal"]
    assert reward < 0.0
    relabelled = env.compute_reward(achieved, achieved, info)
    # c1 = 10 inside the square; the distance term vanishes at its centre (-k2 z^2 stays).
    assert relabelled == pytest.approx(10.0 - 1e-4 * info["state"][2] ** 2, abs=1e-12)
    assert env.compute_terminated(achieved, achieved, info) is True


@pytest.mark.parametrize("task", uavbench.tasks())
def test_every_mujoco_task_passes_the_checker(task):
    # 300 steps: a task that never falls (halfcheetah) ends by its time limit within the checker's 400.
    check_env(uavbench.make(task, max_episode_steps=300))


@pytest.mark.skipif(not uavbench.tasks(), reason="a build without MuJoCo")
def test_a_mujoco_task_that_does_not_fall_is_truncated_at_its_limit_not_terminated():
    env = uavbench.make("mujoco:halfcheetah", max_episode_steps=20)
    env.reset(seed=0)
    outcomes = [env.step(np.zeros(6))[2:4] for _ in range(20)]
    assert outcomes[:-1] == [(False, False)] * 19 and outcomes[-1] == (False, True)
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step(np.zeros(6))
