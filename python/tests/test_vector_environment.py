"""The vector environment equals N single environments stepped one by one, auto-reset included."""

import numpy as np
import pytest

import uavbench


@pytest.mark.parametrize("scene", ["env2-random", "env2"])
def test_the_vector_environment_equals_single_environments_stepped_one_by_one(scene):
    count, seed, steps = 5, 40, 450  # several episodes each: auto-reset happens mid-run
    vector = uavbench.make_vector(scene, count)
    singles = [uavbench.make(scene) for _ in range(count)]
    observations, info = vector.reset(seed=seed)
    episode = [0] * count
    expected = np.array([singles[i].reset(seed=seed + i)[0] for i in range(count)])
    np.testing.assert_array_equal(observations, expected)
    np.testing.assert_array_equal(info["seed"], seed + np.arange(count))
    rng = np.random.default_rng(0)
    episodes_ended = 0
    for _ in range(steps):
        torques = rng.uniform(-0.5, 0.5, size=count)
        observations, rewards, terminated, truncated, info = vector.step(torques)
        assert not truncated.any()
        for i, single in enumerate(singles):
            observation, reward, ended, _, single_info = single.step([torques[i]])
            assert rewards[i] == reward and terminated[i] == ended
            assert info["is_success"][i] == single_info["is_success"]
            if ended:
                # Auto-reset: the next episode of copy i is seeded seed + i + k N.
                episodes_ended += 1
                np.testing.assert_array_equal(info["final_observation"][i], observation)
                assert info["_final_observation"][i]
                episode[i] += 1
                observation, start = single.reset(seed=seed + i + episode[i] * count)
                assert info["start_reward"][i] == start["start_reward"]
                assert info["seed"][i] == seed + i + episode[i] * count
            else:
                assert info["final_observation"][i] is None
            np.testing.assert_array_equal(observations[i], observation)
    assert episodes_ended >= 2 * count


def test_the_vector_spaces_are_the_single_ones_batched():
    vector = uavbench.make_vector("env1", 3)
    assert vector.num_envs == 3
    assert vector.observation_space.shape == (3, 7) and vector.single_observation_space.shape == (7,)
    assert vector.action_space.shape == (3, 1) and vector.single_action_space.shape == (1,)


def test_the_vector_environment_truncates_and_resets_at_max_episode_steps():
    vector = uavbench.make_vector("env1", 2, max_episode_steps=2)
    first, _ = vector.reset(seed=0)
    vector.step(np.zeros(2))
    observations, _, terminated, truncated, info = vector.step(np.zeros((2, 1)))
    assert truncated.all() and not terminated.any()
    np.testing.assert_array_equal(observations, first)  # a fixed scene restarts where it started
