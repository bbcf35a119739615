"""The fuzzy inference core against seed 000's numbers and against simpful."""

import math

import numpy as np
import pytest

from fuzzygym.controllers.fpd import CENTRES, RULE_TABLE, TERMS
from fuzzygym.controllers.fpd_simpful import simpful_eval, simpful_fpd
from fuzzygym.controllers.fuzzy import (
    GridRuleBase,
    half_sine,
    quasi_linear_mean,
    tanh_pair,
    triangular,
    tsukamoto_pair,
)

FPD = GridRuleBase([CENTRES, CENTRES], RULE_TABLE)


def test_rule_table_as_printed_in_the_listing():
    printed = {  # rows E = LP .. LN, columns CEA = LN .. LP (CONTROLLERS.md §A)
        "LP": [0, -2, -4, -6, -6, -6, -6],
        "MP": [2, 0, -2, -4, -6, -6, -6],
        "SP": [4, 2, -2, -2, -4, -6, -6],
        "ZE": [6, 4, 2, 0, -2, -4, -6],
        "SN": [6, 6, 4, 2, 2, -2, -4],
        "MN": [6, 6, 6, 4, 2, 0, -2],
        "LN": [6, 6, 6, 6, 4, 2, 0],
    }
    for term, row in printed.items():
        np.testing.assert_array_equal(RULE_TABLE[TERMS.index(term)], row)


@pytest.mark.parametrize(
    "qe, qcea, qi",
    [(-5.7, 0.0, 5.6), (-5.4, 1.6, 3.9), (-4.7, 3.3, 1.7), (-3.8, 3.9, 0.0), (-1.0, 3.6, -2.1)],
)
def test_table_4_1_of_seed_000(qe, qcea, qi):
    assert FPD(qe, qcea) == pytest.approx(qi, abs=0.15)


def test_the_two_code_values_are_what_reproduce_table_4_1():
    zeros = RULE_TABLE.copy()
    zeros[TERMS.index("SP"), TERMS.index("SN")] = 0.0
    zeros[TERMS.index("SN"), TERMS.index("SP")] = 0.0
    with_zeros = GridRuleBase([CENTRES, CENTRES], zeros)
    # (SN, SP) fires at (-3.8, 3.9): the printed-comment zeros shift QI away from 0.0
    assert abs(with_zeros(-3.8, 3.9)) > abs(FPD(-3.8, 3.9))


def test_agrees_with_simpful_on_random_inputs():
    system = simpful_fpd()
    rng = np.random.default_rng(0)
    inputs = rng.uniform(-6, 6, (300, 2))
    ours = FPD.batch(inputs[:, 0], inputs[:, 1])
    theirs = np.array([simpful_eval(system, a, b) for a, b in inputs])
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9)
    # and the scalar path is the batch path
    for (a, b), value in zip(inputs[:20], ours[:20]):
        assert FPD(a, b) == value


def test_agrees_with_simpful_at_term_centres_and_edges():
    system = simpful_fpd()
    for a in (-6.0, -4.0, -2.0, 0.0, 1.0, 3.0, 6.0):
        for b in (-6.0, -1.0, 0.0, 2.0, 5.0):
            assert FPD(a, b) == pytest.approx(simpful_eval(system, a, b), abs=1e-9)


def test_surface_is_antisymmetric_except_where_the_table_is_not():
    # U(-E, -CEA) = -U(E, CEA) holds for the printed table, so the surface is odd
    x = np.linspace(-6, 6, 25)
    qe, qcea = np.meshgrid(x, x)
    np.testing.assert_allclose(FPD.batch(qe, qcea), -FPD.batch(-qe, -qcea), atol=1e-12)


def test_product_and_and_triangular_family():
    rb = GridRuleBase(
        [(0.0, 2.0), (0.0, 2.0)], [[0.0, 1.0], [1.0, 2.0]], family="triangular", and_op="product"
    )
    # at (0.5, 1.5): mu1 = (0.75, 0.25), mu2 = (0.25, 0.75); product weights
    w = np.outer([0.75, 0.25], [0.25, 0.75])
    expected = (w * np.array([[0.0, 1.0], [1.0, 2.0]])).sum() / w.sum()
    assert rb(0.5, 1.5) == pytest.approx(expected, abs=1e-12)


def test_one_input_rule_base():
    rb = GridRuleBase([CENTRES], -np.array(CENTRES))  # the adapter shape: LP -> LN ...
    assert rb(0.0) == pytest.approx(0.0)
    assert rb(6.0) == pytest.approx(-6.0)
    assert rb(3.0) == pytest.approx(-3.0)  # half way between SP and MP, symmetric terms


def test_membership_families():
    assert half_sine(1.0, 0.0) == pytest.approx(math.cos(math.pi / 4))
    assert half_sine(2.5, 0.0) == 0.0
    assert triangular(0.5, 0.0, 2.0) == pytest.approx(0.75)
    p, n = tanh_pair(0.3, 2.0)
    assert p + n == pytest.approx(1.0) and p == pytest.approx((1 + math.tanh(0.6)) / 2)
    assert tsukamoto_pair(0.3, 2.0) == pytest.approx(math.tanh(0.6))
    assert quasi_linear_mean([1.0, -1.0], [0.7, 0.3]) == pytest.approx(0.4)


def test_bad_rule_base_arguments_are_named():
    with pytest.raises(ValueError, match="family = 'gauss'"):
        GridRuleBase([CENTRES, CENTRES], RULE_TABLE, family="gauss")
    with pytest.raises(ValueError, match="and_op = 'max'"):
        GridRuleBase([CENTRES, CENTRES], RULE_TABLE, and_op="max")
    with pytest.raises(ValueError, match=r"table has shape \(7, 7\)"):
        GridRuleBase([CENTRES, CENTRES[:5]], RULE_TABLE)
    with pytest.raises(ValueError, match="width = 0"):
        GridRuleBase([CENTRES, CENTRES], RULE_TABLE, width=0)
