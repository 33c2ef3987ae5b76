"""load_policy(DIR).act flies the CLI's evaluation flight, bit for bit, one observation at a time or batched."""

import numpy as np
import pytest

import uavbench
from conftest import read_csv_rows


@pytest.fixture(scope="session")
def trained(cli, tmp_path_factory):
    """A short SAC run on env2-random: a policy whose actions are far from constant."""
    out = tmp_path_factory.mktemp("policy") / "train"
    cli.run("train", "--agent", "sac", "--scene", "env2-random", "--episodes", 4, "--seed", 2, "--quiet", "--out", out,
            "--set", "batch_size=32", "--set", "warmup_steps=64")
    return out


def fly(env, policy, **reset_kwargs):
    observation, info = env.reset(**reset_kwargs)
    total, steps, terminated, states = info["start_reward"], 0, False, [info["state"]]
    while not terminated:
        observation, reward, terminated, _, info = env.step([policy.act(observation)])
        total += reward
        steps += 1
        states.append(info["state"])
    return total, steps, info["is_success"], np.array(states)


def test_act_flies_the_cli_evaluation_flights(cli, trained, tmp_path):
    summary = cli.json("eval", "--policy", trained, "--episodes", 3, "--seed", 11, "--out", tmp_path / "eval")
    policy = uavbench.load_policy(trained)
    env = uavbench.make("env2-random")
    for i, episode in enumerate(summary["episodes"]):
        total, steps, landed, _ = fly(env, policy, seed=11 + i)
        assert (total, steps, landed) == (episode["return"], episode["steps"], episode["landed"])
    # The tracked flight: the nominal start and goal, the training run's final path.
    total, steps, _, states = fly(env, policy, options={"start": env.scene.nominal_start, "goal": env.scene.nominal_goal})
    assert (total, steps) == (summary["return"], summary["steps"])
    rows = read_csv_rows(trained / "path.csv")
    np.testing.assert_array_equal(states, [[row[k] for k in ("x", "y", "z", "psi", "psi_dot")] for row in rows])


def test_batched_act_equals_one_observation_at_a_time(trained):
    policy = uavbench.load_policy(trained)
    vector = uavbench.make_vector("env2-random", 16)
    observations, _ = vector.reset(seed=3)
    batch = policy.act(observations)
    assert batch.shape == (16,) and len(set(batch.tolist())) > 1
    assert batch.tolist() == [policy.act(observation) for observation in observations]


def test_act_takes_a_goal_environments_dict(trained):
    policy = uavbench.load_policy(trained)
    goal_env = uavbench.make("env2-random", goal_conditioned=True)
    flat_env = uavbench.make("env2-random")
    assert policy.act(goal_env.reset(seed=4)[0]) == policy.act(flat_env.reset(seed=4)[0])
