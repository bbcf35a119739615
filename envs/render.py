"""Headless drawing of a plant's links as an RGB image (no display needed)."""

from __future__ import annotations

import itertools

import numpy as np
from PIL import Image, ImageDraw

from fuzzygym.envs.plants.base import Plant, PlantParams

BACKGROUND = (255, 255, 255)
LINK = (40, 90, 160)
JOINT = (200, 60, 40)
GOAL = (150, 200, 150)


def render_links(
    plant: Plant,
    params: PlantParams,
    state: np.ndarray,
    goal_state: np.ndarray | None = None,
    size: int = 400,
) -> np.ndarray:
    """An image ``(size, size, 3)`` uint8 of the links at ``state`` (and faintly at the goal)."""
    points = plant.link_points(state, params)
    reach = sum(np.hypot(x1 - x0, y1 - y0) for (x0, y0), (x1, y1) in itertools.pairwise(points))
    scale = 0.45 * size / max(reach, 1e-9)
    centre = size / 2

    def pixels(pts):
        return [(centre + scale * x, centre - scale * y) for x, y in pts]

    image = Image.new("RGB", (size, size), BACKGROUND)
    draw = ImageDraw.Draw(image)
    if goal_state is not None:
        draw.line(pixels(plant.link_points(goal_state, params)), fill=GOAL, width=3)
    drawn = pixels(points)
    draw.line(drawn, fill=LINK, width=max(2, size // 60))
    radius = max(2, size // 80)
    for x, y in drawn[:-1]:
        draw.ellipse((x - radius, y - radius, x + radius, y + radius), fill=JOINT)
    return np.asarray(image, dtype=np.uint8)
