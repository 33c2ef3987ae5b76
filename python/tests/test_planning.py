"""plan + replay from Python give the CLI's run.json figures; paths from NumPy arrays are scored alike."""

import threading

import numpy as np
import pytest

import uavbench
from conftest import read_csv_rows, read_json

PATH_COLUMNS = ("x", "y", "z", "psi", "psi_dot")


def test_planners_are_the_cli_list(cli):
    listed = [line.split()[0] for line in cli.run("planners").stdout.splitlines() if line.strip()]
    assert uavbench.planners() == listed
    table = uavbench.planners(settings=True)
    assert table["zero-torque"]["settings"]["torque"][0] == "0"


# (planner, scene, seed, settings): a flight, and a search that stops at its first landing path.
CASES = [("zero-torque", "env2", 0, {"torque": 0.05}), ("ompl-rrt", "env1", 3, {"goal_bias": 0.1})]


@pytest.mark.parametrize("planner,scene,seed,settings", CASES)
def test_plan_and_replay_equal_the_cli_run_json(cli, tmp_path, planner, scene, seed, settings):
    arguments = ["plan", "--planner", planner, "--scene", scene, "--time-limit", 20, "--seed", seed, "--out", tmp_path]
    for key, value in settings.items():
        arguments += ["--set", f"{key}={value}"]
    cli.run(*arguments)
    run = read_json(tmp_path / "run.json")

    result = uavbench.plan(planner, scene, time_limit=20, seed=seed, **settings)
    assert result.status == run["status"]
    assert result.settings == run["settings"]
    rows = read_csv_rows(tmp_path / "path.csv")
    np.testing.assert_array_equal(result.path.states, [[row[k] for k in PATH_COLUMNS] for row in rows])
    np.testing.assert_array_equal(result.path.tau, [row["tau"] for row in rows])
    np.testing.assert_array_equal(result.path.t, [row["t"] for row in rows])
    assert uavbench.replay(scene, result.path) == run["replay"]


def test_a_path_from_numpy_arrays_is_scored_as_eval_scores_its_file(cli, tmp_path):
    env = uavbench.make("env2")
    _, info = env.reset(seed=0)
    states, torques = [info["state"]], []
    terminated = False
    while not terminated:
        tau = 0.02 * np.cos(0.1 * len(torques))
        _, _, terminated, _, info = env.step([tau])
        states.append(info["state"])
        torques.append(tau)
    path = uavbench.path_from_arrays(np.array(states), np.array(torques), scene="env2")
    path.save(str(tmp_path / "path.csv"))
    summary = cli.json("eval", "--path", tmp_path / "path.csv", "--scene", "env2", "--out", tmp_path / "eval")

    score = uavbench.replay("env2", path)
    assert score["return"] == summary["return"]
    assert score["steps"] == summary["steps"]
    assert score["landed"] == summary["landed"]
    assert score["min_clearance"] == summary["min_clearance"]
    assert score["max_state_difference"] == 0.0
    tracking = uavbench.track(path, scene="env2")
    for key in ("track_rms_pos", "track_max_pos", "track_rms_yaw", "track_max_yaw", "track_min_clearance", "track_collided"):
        assert tracking[key] == summary[key], key


def test_planning_releases_the_gil():
    done = {}
    worker = threading.Thread(target=lambda: done.setdefault("result", uavbench.plan("ompl-sst", "env2", time_limit=0.5)))
    worker.start()
    turns = 0
    while worker.is_alive():
        turns += 1
        worker.join(0.001)
    # Holding the GIL for its 0.5 s, the planner would have let this loop run at most once or twice.
    assert turns > 20
    assert done["result"].status in ("exact", "approximate", "timeout")
