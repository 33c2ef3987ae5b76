"""render() with render_mode="rgb_array" draws the top view: obstacles, landing square, trail, vehicle."""

import numpy as np
import pytest

import uavbench
from uavbench import top_view


def pixel(scene, x, y):
    """(row, column) of a point, the bounds filling the picture, y up."""
    (x_low, x_high), (y_low, y_high), _ = scene.bounds
    return int((y_high - y) / (y_high - y_low) * top_view.SIZE), int((x - x_low) / (x_high - x_low) * top_view.SIZE)


def test_the_top_view_shows_the_vehicle_the_landing_square_and_the_cylinders():
    env = uavbench.make("env2", render_mode="rgb_array")
    env.reset(seed=0)
    image = env.render()
    assert image.shape == (top_view.SIZE, top_view.SIZE, 3) and image.dtype == np.uint8
    assert tuple(image[pixel(env.scene, 20, 20)]) == top_view.VEHICLE
    assert tuple(image[pixel(env.scene, 0, 0)]) == top_view.LANDING
    assert tuple(image[pixel(env.scene, 5, 5)]) == top_view.OBSTACLE
    assert tuple(image[pixel(env.scene, 20, 5)]) == top_view.BACKGROUND
    for _ in range(30):
        observation, *_ = env.step([0.0])
    image = env.render()
    assert tuple(image[pixel(env.scene, 20, 20)]) == top_view.TRAIL
    assert tuple(image[pixel(env.scene, *observation[:2])]) == top_view.VEHICLE


def test_without_a_render_mode_render_gives_nothing_and_a_bad_mode_is_refused():
    env = uavbench.make("env1")
    env.reset(seed=0)
    assert env.render() is None
    with pytest.raises(ValueError, match="render_mode='human'"):
        uavbench.make("env1", render_mode="human")
