"""Angles taken modulo one turn: the one definition the controllers, metrics and plots share.

(The compiled step kernel in :mod:`fuzzygym.envs.core` writes the same formula inline, with
``floor``, because numba code cannot call back into this function without losing its speed.)
"""

from __future__ import annotations

import math

import numpy as np

TWO_PI = 2.0 * math.pi


def wrap_angle(angle: object, centre: float = 0.0) -> np.ndarray:
    """``angle`` (rad, scalar or array) modulo 2 pi into ``[centre - pi, centre + pi)``, float64."""
    angle = np.asarray(angle, dtype=np.float64)
    if centre == 0.0:  # the common case, without the two extra roundings
        return (angle + math.pi) % TWO_PI - math.pi
    return centre + (angle - centre + math.pi) % TWO_PI - math.pi
