"""Environment steps per second from Python: one environment, and the vector environment at N = 1, 16, 256.

    PYTHONPATH=build/python python3 python/bench/step_rate.py [--scene env2] [--seconds 2]

Speed is measured here, never asserted in tests. Rates are per second of
this process's CPU time, as Google Benchmark's CPU column counts them, so
that they compare with bench/env/uav_environment_bench.cpp's figure (the
README's "Speed") on a loaded machine too.
"""

import argparse
import time

import numpy as np

import uavbench


def single_rate(scene, seconds):
    env = uavbench.make(scene)
    env.reset(seed=0)
    steps, started = 0, time.process_time()
    action = np.array([0.05])
    while time.process_time() - started < seconds:
        for _ in range(1000):
            _, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                env.reset()
    return steps / (time.process_time() - started)


def vector_rate(scene, count, seconds):
    vector = uavbench.make_vector(scene, count)
    vector.reset(seed=0)
    torques = np.full(count, 0.05)
    calls, started = 0, time.process_time()
    while time.process_time() - started < seconds:
        for _ in range(100):
            vector.step(torques)
            calls += 1
    return calls * count / (time.process_time() - started)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="env2")
    parser.add_argument("--seconds", type=float, default=2.0)
    options = parser.parse_args()
    print(f"scene {options.scene}: environment steps per second")
    print(f"  make().step                   {single_rate(options.scene, options.seconds):12.0f}")
    for count in (1, 16, 256):
        print(f"  make_vector(N={count:3d}).step     {vector_rate(options.scene, count, options.seconds):12.0f}")


if __name__ == "__main__":
    main()
