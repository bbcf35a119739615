"""Membership-function families of the seeds, for scalars and arrays alike.

- ``half_sine`` (seed 000): the term centred at ``c`` with half-width ``w`` is
  ``cos(pi/2 * (x - c) / w)`` for ``|x - c| <= w``, else 0. With the seed's ``w = 2`` and centres
  two apart, neighbouring terms cross at 0.707 and at most two fire per input (the listing
  writes it as ``sin(pi/4 (x - c + 2))``).
- ``triangular``: ``max(0, 1 - |x - c| / w)``.
- ``tanh_pair`` (seed 002): ``P(x) = (1 + tanh(k x)) / 2`` and ``N(x) = 1 - P(x)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

HALF_SINE = 0
TRIANGULAR = 1
FAMILIES = {"half_sine": HALF_SINE, "triangular": TRIANGULAR}


@njit(cache=True, error_model="numpy")
def grade(family, x, centre, width):
    """Membership of ``x`` in the term centred at ``centre`` (scalar; compiled)."""
    distance = abs(x - centre)
    if distance >= width:
        return 0.0
    if family == HALF_SINE:
        return math.cos(0.5 * math.pi * distance / width)
    return 1.0 - distance / width


def half_sine(x, centre: float, width: float = 2.0):
    x = np.asarray(x, dtype=np.float64)
    distance = np.abs(x - centre)
    return np.where(distance < width, np.cos(0.5 * np.pi * np.minimum(distance, width) / width), 0.0)


def triangular(x, centre: float, width: float = 2.0):
    x = np.asarray(x, dtype=np.float64)
    return np.maximum(0.0, 1.0 - np.abs(x - centre) / width)


def tanh_pair(x, k: float):
    """``(P(x), N(x))`` of seed 002: the positive and negative tanh memberships."""
    positive = 0.5 * (1.0 + np.tanh(k * np.asarray(x, dtype=np.float64)))
    return positive, 1.0 - positive
