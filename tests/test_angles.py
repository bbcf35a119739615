"""The one angle wrapping the controllers, metrics and plots share."""

import math

import numpy as np
import pytest

from fuzzygym.envs.angles import wrap_angle


def test_angles_land_in_one_turn_about_the_centre():
    angles = np.random.default_rng(0).uniform(-50.0, 50.0, 10_000)
    for centre in (0.0, math.pi / 2, -3.0):
        wrapped = wrap_angle(angles, centre)
        assert np.all(wrapped >= centre - math.pi) and np.all(wrapped < centre + math.pi + 1e-12)
        np.testing.assert_allclose(np.cos(wrapped), np.cos(angles), atol=1e-9)
        np.testing.assert_allclose(np.sin(wrapped), np.sin(angles), atol=1e-9)


def test_wrapping_about_zero_is_the_formula_every_copy_used():
    # The shared helper replaced five copies of this expression: results are bit-identical.
    angles = np.random.default_rng(1).uniform(-50.0, 50.0, 10_000)
    np.testing.assert_array_equal(wrap_angle(angles), (angles + math.pi) % (2 * math.pi) - math.pi)
    assert float(wrap_angle(1.5 * math.pi)) == pytest.approx(-0.5 * math.pi)
