"""An environment checker written from Gymnasium 0.29's env_checker rules (gymnasium/utils/env_checker.py).

What it checks, rule by rule: the spaces are Box (or a Dict of Boxes) with
shape, dtype, low and high; reset(seed=...) returns (obs, info) with obs in
the observation space, and the same seed gives the same observation;
reset() without a seed after a seeded one continues deterministically;
step returns a 5-tuple (obs, float reward, bool terminated, bool
truncated, dict info) with obs in the space; and for a goal environment
compute_reward / compute_terminated / compute_truncated equal the step's
own reward and termination, and vectorised equal per sample.
"""

import numpy as np


def check_box(space, name):
    for attribute in ("shape", "dtype", "low", "high"):
        assert hasattr(space, attribute), f"{name}: no {attribute}"
    assert space.low.shape == space.shape and space.high.shape == space.shape, f"{name}: bounds of another shape"
    assert np.all(space.low <= space.high), f"{name}: low above high"
    assert space.low.dtype == space.dtype and space.high.dtype == space.dtype, f"{name}: bounds of another dtype"


def check_spaces(env):
    check_box(env.action_space, "action_space")
    if hasattr(env.observation_space, "spaces"):
        assert set(env.observation_space.spaces) == {"observation", "achieved_goal", "desired_goal"}
        for key, space in env.observation_space.spaces.items():
            check_box(space, f"observation_space[{key!r}]")
        assert env.observation_space["achieved_goal"].shape == env.observation_space["desired_goal"].shape
    else:
        check_box(env.observation_space, "observation_space")


def flat(observation):
    if isinstance(observation, dict):
        return np.concatenate([observation[k] for k in ("observation", "achieved_goal", "desired_goal")])
    return np.asarray(observation)


def check_observation(env, observation, where):
    assert env.observation_space.contains(observation), f"{where}: observation {observation} outside the space"
    for value in ([observation] if not isinstance(observation, dict) else observation.values()):
        assert value.dtype == np.float64, f"{where}: dtype {value.dtype}"


def check_reset(env):
    first, info = env.reset(seed=123)
    assert isinstance(info, dict), "reset must return (obs, info)"
    check_observation(env, first, "reset")
    again, _ = env.reset(seed=123)
    np.testing.assert_array_equal(flat(first), flat(again), err_msg="the same seed must give the same episode")
    after_seeded = flat(env.reset()[0])
    env.reset(seed=123)
    np.testing.assert_array_equal(after_seeded, flat(env.reset()[0]), err_msg="reset() after a seed must continue deterministically")


def check_steps(env, seed, steps=400):
    """Steps random actions (seeded) until the episode ends; returns the (obs, reward, terminated, info) seen."""
    env.action_space.seed(seed)
    observation, _ = env.reset(seed=seed)
    seen = []
    for _ in range(steps):
        result = env.step(env.action_space.sample())
        assert isinstance(result, tuple) and len(result) == 5, "step must return (obs, reward, terminated, truncated, info)"
        observation, reward, terminated, truncated, info = result
        check_observation(env, observation, "step")
        assert isinstance(reward, float) and np.isfinite(reward), f"reward {reward!r}"
        assert isinstance(terminated, bool) and isinstance(truncated, bool), "terminated and truncated must be bool"
        assert isinstance(info, dict)
        seen.append((observation, reward, terminated, info))
        if terminated or truncated:
            return seen
    raise AssertionError(f"no episode end within {steps} steps (z is a clock: every episode ends)")


def check_goal_functions(env, seen):
    achieved = np.array([step[0]["achieved_goal"] for step in seen])
    desired = np.array([step[0]["desired_goal"] for step in seen])
    infos = np.array([step[3] for step in seen], dtype=object)
    rewards = np.array([step[1] for step in seen])
    terminated = np.array([step[2] for step in seen])
    for i, (observation, reward, ended, info) in enumerate(seen):
        assert env.compute_reward(observation["achieved_goal"], observation["desired_goal"], info) == reward
        assert env.compute_terminated(observation["achieved_goal"], observation["desired_goal"], info) == ended
        assert env.compute_truncated(observation["achieved_goal"], observation["desired_goal"], info) is False
    np.testing.assert_array_equal(env.compute_reward(achieved, desired, infos), rewards)
    np.testing.assert_array_equal(env.compute_terminated(achieved, desired, infos), terminated)
    # Relabelled with other goals (as HER does): vectorised equals per sample.
    other = desired[::-1] + 0.5
    batch = env.compute_reward(achieved, other, infos)
    one_by_one = [env.compute_reward(achieved[i], other[i], infos[i]) for i in range(len(seen))]
    np.testing.assert_array_equal(batch, np.array(one_by_one))


def check_env(env):
    check_spaces(env)
    check_reset(env)
    first = check_steps(env, seed=5)
    again = check_steps(env, seed=5)
    assert [s[1] for s in first] == [s[1] for s in again], "the same seed and actions must give the same rewards"
    if hasattr(env, "compute_reward"):
        check_goal_functions(env, first)
    env.close()
