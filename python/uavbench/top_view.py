"""The top view of a UAV episode as an RGB array: what render() gives with render_mode="rgb_array".

The scene's bounds fill the picture, x to the right and y up: cylinders
grey, the landing square green, the states visited so far blue, the
vehicle red. A picture for a user's eyes and videos; nothing is scored
from it.
"""

import numpy as np

SIZE = 256  # pixels a side
BACKGROUND = (255, 255, 255)
OBSTACLE = (150, 150, 150)
LANDING = (40, 170, 60)
TRAIL = (40, 90, 220)
VEHICLE = (220, 40, 40)


def top_view(scene, trail, goal):
    """An array [SIZE, SIZE, 3] of uint8: `trail` the (x, y) visited, the last one the vehicle."""
    (x_low, x_high), (y_low, y_high), _ = scene.bounds
    columns = x_low + (np.arange(SIZE) + 0.5) * (x_high - x_low) / SIZE
    rows = y_high - (np.arange(SIZE) + 0.5) * (y_high - y_low) / SIZE
    x, y = np.meshgrid(columns, rows)
    image = np.empty((SIZE, SIZE, 3), dtype=np.uint8)
    image[:] = BACKGROUND
    for ox, oy, radius in scene.obstacles:
        image[(x - ox) ** 2 + (y - oy) ** 2 <= radius**2] = OBSTACLE
    lx, ly = scene.landing_half_widths
    # At least a pixel: the 0.4 m square is smaller than one at this scale.
    lx, ly = max(lx, (x_high - x_low) / SIZE), max(ly, (y_high - y_low) / SIZE)
    image[(np.abs(x - goal[0]) <= lx) & (np.abs(y - goal[1]) <= ly)] = LANDING
    for i, (px, py) in enumerate(trail):
        column = int((px - x_low) / (x_high - x_low) * SIZE)
        row = int((y_high - py) / (y_high - y_low) * SIZE)
        last = i == len(trail) - 1
        reach = 2 if last else 0
        image[max(row - reach, 0):max(min(row + reach + 1, SIZE), 0),
              max(column - reach, 0):max(min(column + reach + 1, SIZE), 0)] = VEHICLE if last else TRAIL
    return image
