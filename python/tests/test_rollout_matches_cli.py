"""A Python rollout of a torque list flies what `uavbench rollout` flies, bit for bit."""

import numpy as np
import pytest

import uavbench
from conftest import read_csv_rows


def fly_in_python(env, torques, reset_kwargs):
    """Steps the torques (then zero torque, as rollout does) until the episode ends; the paper's return."""
    observation, info = env.reset(**reset_kwargs)
    states, rewards = [info["state"]], [info["start_reward"]]
    total = info["start_reward"]
    steps, collision_steps = 0, 0
    terminated = False
    while not terminated:
        tau = torques[steps] if steps < len(torques) else 0.0
        observation, reward, terminated, truncated, info = env.step([tau])
        assert not truncated, "a scene without max_episode_steps never truncates"
        steps += 1
        total += reward
        states.append(info["state"])
        rewards.append(reward)
        collision_steps += int(info["collision"])
        landed = info["is_success"]
    return {"return": total, "steps": steps, "landed": landed, "collision_steps": collision_steps,
            "final_state": list(states[-1]), "states": np.array(states), "rewards": np.array(rewards)}


# (scene, seed or None): a fixed scene, obstacles, a randomised one at a drawn start and goal.
CASES = [("env1", None), ("env2", None), ("env2-random", 7), ("env1-random", 123)]


@pytest.mark.parametrize("scene,seed", CASES)
def test_rollout_of_a_torque_list_equals_the_cli_bit_for_bit(cli, tmp_path, scene, seed):
    torques = [0.5 * np.sin(0.05 * k) - 0.1 for k in range(120)]  # clipped at the bounds, then zero torque
    torques[3] = 0.9
    actions = tmp_path / "torques.txt"
    actions.write_text("".join(f"{tau!r}\n" for tau in torques))
    trajectory = tmp_path / "trajectory.csv"
    arguments = ["rollout", "--scene", scene, "--actions", actions, "--out", trajectory]
    if seed is not None:
        arguments += ["--seed", seed]
    expected = cli.json(*arguments)

    env = uavbench.make(scene)
    ours = fly_in_python(env, torques, {"seed": seed} if seed is not None else
                         {"options": {"start": env.scene.nominal_start, "goal": env.scene.nominal_goal}})

    assert ours["return"] == expected["return"]
    assert ours["steps"] == expected["steps"]
    assert ours["landed"] == expected["landed"]
    assert ours["collision_steps"] == expected["collision_steps"]
    assert ours["final_state"] == expected["final_state"]
    rows = read_csv_rows(trajectory)
    cli_states = np.array([[row[k] for k in ("x", "y", "z", "psi", "psi_dot")] for row in rows])
    np.testing.assert_array_equal(ours["states"], cli_states)
    np.testing.assert_array_equal(ours["rewards"], np.array([row["reward"] for row in rows]))


def test_a_fixed_scene_starts_where_rollout_starts_whatever_the_seed():
    env = uavbench.make("env2")
    first, _ = env.reset(seed=1)
    second, _ = env.reset(seed=99)
    np.testing.assert_array_equal(first, second)
    np.testing.assert_array_equal(first, list(env.scene.nominal_start) + list(env.scene.nominal_goal))
