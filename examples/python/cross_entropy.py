"""Train a NumPy policy on env1 with the cross-entropy method, then score it by the project's replay.

    PYTHONPATH=build/python python3 examples/python/cross_entropy.py [--iterations 20]

No PyTorch: the policy is linear in a few features of the observation,
tau = clip(w . features), and the cross-entropy method (Rubinstein 1999)
samples weight vectors from a Gaussian, keeps the best fifth by the paper's
return, and refits the Gaussian to them. The best policy's flight is then
a path like any planner's, replayed and tracked as `uavbench eval` scores one.
"""

import argparse

import numpy as np

import uavbench


def features(observation):
    """Heading error to the goal, yaw rate and a bias: what a steering rule needs."""
    x, y, _, psi, psi_dot, gx, gy = observation
    bearing = np.arctan2(gy - y, gx - x)
    error = np.arctan2(np.sin(bearing - psi), np.cos(bearing - psi))
    return np.array([error, psi_dot, 1.0])


def episode(env, weights, seed):
    """The paper's return of one flight, and its states and torques."""
    observation, info = env.reset(seed=seed)
    total, states, torques = info["start_reward"], [info["state"]], []
    terminated = truncated = False
    while not (terminated or truncated):
        tau = float(np.clip(weights @ features(observation), -0.5, 0.5))
        observation, reward, terminated, truncated, info = env.step([tau])
        total += reward
        states.append(info["state"])
        torques.append(tau)
    return total, np.array(states), np.array(torques)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="env1")
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("--population", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    options = parser.parse_args()

    env = uavbench.make(options.scene)
    rng = np.random.default_rng(options.seed)
    mean, std = np.zeros(3), np.full(3, 1.0)
    elite_count = max(2, options.population // 5)
    for iteration in range(options.iterations):
        candidates = mean + std * rng.standard_normal((options.population, 3))
        returns = np.array([episode(env, w, options.seed)[0] for w in candidates])
        elite = candidates[np.argsort(returns)[-elite_count:]]
        mean, std = elite.mean(axis=0), elite.std(axis=0) + 1e-3
        print(f"iteration {iteration + 1:3d}: best return {returns.max():9.3f}, mean {returns.mean():9.3f}")

    total, states, torques = episode(env, mean, options.seed)
    path = uavbench.path_from_arrays(states, torques, scene=options.scene)
    score = uavbench.replay(options.scene, path)
    tracking = uavbench.track(path, scene=options.scene)
    print(f"final policy w = {np.round(mean, 4).tolist()}: return {total:.3f}")
    print(f"replayed: return {score['return']:.3f}, landed {score['landed']}, clean {score['clean']}, steps {score['steps']}")
    print(f"tracked by the hexarotor: rms position error {tracking['track_rms_pos']:.3g} m")


if __name__ == "__main__":
    main()
