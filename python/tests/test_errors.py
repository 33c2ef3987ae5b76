"""Bad arguments raise Python exceptions with the CLI's one-line messages: ValueError for input, OSError for files."""

import numpy as np
import pytest

import uavbench


def test_an_unknown_scene_name_is_a_value_error_in_the_cli_words(cli):
    expected = cli.error("rollout", "--scene", "env9")
    with pytest.raises(ValueError) as raised:
        uavbench.make("env9")
    assert str(raised.value) == expected


def test_a_missing_scene_file_is_a_file_not_found_error_in_the_cli_words(cli, tmp_path):
    missing = tmp_path / "nowhere.yaml"
    expected = cli.error("rollout", "--scene", missing)
    with pytest.raises(FileNotFoundError) as raised:
        uavbench.make(missing)
    assert str(raised.value) == expected


def test_a_bad_scene_file_is_a_value_error_naming_the_file_and_field(cli, tmp_path):
    scene = tmp_path / "bad.yaml"
    scene.write_text("name: bad\nkinematics: {v1: -2}\n")
    expected = cli.error("rollout", "--scene", scene)
    with pytest.raises(ValueError) as raised:
        uavbench.make(scene)
    assert str(raised.value) == expected and str(scene) in expected


def test_an_unknown_planner_and_a_bad_setting_are_value_errors_in_the_cli_words(cli, tmp_path):
    expected = cli.error("plan", "--planner", "rrt-nope", "--scene", "env1", "--out", tmp_path / "a")
    with pytest.raises(ValueError) as raised:
        uavbench.plan("rrt-nope", "env1")
    assert str(raised.value) == expected
    expected = cli.error("plan", "--planner", "zero-torque", "--scene", "env1", "--set", "torque=1000", "--out", tmp_path / "b")
    with pytest.raises(ValueError) as raised:
        uavbench.plan("zero-torque", "env1", torque=1000)
    assert str(raised.value) == expected
    with pytest.raises(ValueError, match="time_limit=0: must be > 0"):
        uavbench.plan("zero-torque", "env1", time_limit=0)


def test_a_missing_policy_is_a_file_not_found_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no policy.bin there"):
        uavbench.load_policy(tmp_path)


def test_a_corrupt_policy_is_a_value_error_naming_the_file(tmp_path):
    (tmp_path / "policy.bin").write_bytes(b"not a checkpoint")
    with pytest.raises(ValueError, match="policy.bin"):
        uavbench.load_policy(tmp_path)


def test_bad_steps_are_value_errors_not_crashes():
    env = uavbench.make("env1")
    with pytest.raises(ValueError, match="before reset"):
        env.step([0.0])
    env.reset(seed=0)
    with pytest.raises(ValueError, match="not a finite number"):
        env.step([float("nan")])
    with pytest.raises(ValueError, match="expected one torque"):
        env.step([0.0, 1.0])
    env = uavbench.make("env1", max_episode_steps=1)
    env.reset(seed=0)
    env.step([0.0])
    with pytest.raises(ValueError, match="after the episode ended"):
        env.step([0.0])


def test_bad_settings_and_arrays_are_value_errors():
    with pytest.raises(ValueError, match="unknown setting 'goal'"):
        uavbench.make("env1", goal=True)
    with pytest.raises(ValueError, match="max_episode_steps=0"):
        uavbench.make("env1", max_episode_steps=0)
    with pytest.raises(ValueError, match="num_envs=0"):
        uavbench.make_vector("env1", 0)
    with pytest.raises(ValueError, match="seed=-1"):
        uavbench.make("env1").reset(seed=-1)
    with pytest.raises(ValueError, match=r"shape \(N, 5\)"):
        uavbench.path_from_arrays(np.zeros((3, 4)), np.zeros(2), dt=0.1)
    with pytest.raises(ValueError, match="expected 2 torques"):
        uavbench.path_from_arrays(np.zeros((3, 5)), np.zeros(5), dt=0.1)
    with pytest.raises(ValueError, match="outside the start range"):
        uavbench.replay("env1", uavbench.path_from_arrays(np.zeros((3, 5)), np.zeros(2), dt=0.1))
    with pytest.raises(FileNotFoundError):
        uavbench.read_path("/nonexistent/path.csv")


def test_unknown_and_malformed_reset_options_are_value_errors():
    env = uavbench.make("env1")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="reset options: unknown setting 'begin'"):
        env.reset(options={"begin": [0, 0, 10, 0, 0]})
    with pytest.raises(ValueError, match=r"options\['start'\]"):
        env.reset(options={"start": [1.0, 2.0]})
