"""The reasoning of seed 002's Pendubot swing-up: tanh memberships, simplified Tsukamoto
defuzzification and quasi-linear-mean aggregation.

Each input ``x`` has two rules, "if x is P then +1" and "if x is N then -1", with
``P(x) = (1 + tanh(k x)) / 2`` and ``N = 1 - P``. Simplified Tsukamoto reasoning weighs the
consequents by the memberships: ``P(x) - N(x) = tanh(k x)``. The quasi-linear mean of the
rule groups with weights ``mu_i`` (summing to 1) is ``sum_i mu_i y_i``.
"""

from __future__ import annotations

import numpy as np

from fuzzygym.controllers.fuzzy.membership import tanh_pair


def tsukamoto_pair(x, k: float):
    """Output of the two-rule P/N group on ``x``: ``P(x) * (+1) + N(x) * (-1)`` (= tanh(k x))."""
    positive, negative = tanh_pair(x, k)
    return positive - negative


def quasi_linear_mean(values, weights):
    """``sum_i w_i v_i`` over the last axis, the weights normalised to sum to 1."""
    values = np.asarray(values, dtype=np.float64)
    weights = np.asarray(weights, dtype=np.float64)
    return (values * weights).sum(axis=-1) / weights.sum(axis=-1)
