"""The vectorised batches of the FPD family and of natural control: chosen by make_batch, copy
for copy the loop over single controllers on random observations (to the bit), and the rule
base's per-element width, element for element the scalar rule base of that width."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.controllers import fpd, natural
from fuzzygym.controllers.batch import LoopBatch, make_batch
from fuzzygym.controllers.fuzzy import GridRuleBase
from fuzzygym.envs.tasks import get_task
from tests.test_batch_controllers import parameter_sets

VECTORISED = {
    "fpd": fpd.FuzzyPDBatch,
    "fpd-capture": fpd.FuzzyPDCaptureBatch,
    "fpid": fpd.FuzzyPIDBatch,
    "pd": natural.NaturalControlBatch,
    "pid": natural.NaturalControlBatch,
}
CASES = [(name, task) for name in VECTORISED for task in controllers.get_controller(name).supported_tasks]


def test_every_controller_of_the_two_modules_has_its_vectorised_batch():
    for cls in controllers.CONTROLLERS.values():
        if cls.__module__ in (fpd.__name__, natural.__name__):
            assert cls.name in VECTORISED, cls.name
    for name, task in CASES:
        batch = make_batch(name, task, 2)
        assert type(batch) is VECTORISED[name] and not isinstance(batch, LoopBatch), (name, task)
        assert isinstance(make_batch(name, task, 2, loop=True), LoopBatch)


@pytest.mark.parametrize(("name", "task"), CASES)
def test_a_vectorised_batch_acts_as_the_loop_to_the_bit(name, task):
    rng = np.random.default_rng(sum(map(ord, name + task)))
    n, spec = 64, get_task(task)
    sets = parameter_sets(name, task, n, seed=int(rng.integers(2**31)))
    if "mf_width" in sets[1]:  # copies with the printed width, with round and with odd ones
        for i, width in zip(range(1, 5), (2.0, 1.0, 4.0, 3.0)):
            sets[i]["mf_width"] = width
        assert len({s.get("mf_width", 2.0) for s in sets}) > 30
    fast, loop = make_batch(name, spec, sets), make_batch(name, spec, sets, loop=True)
    d = spec.n_dof
    reference = np.tile(np.asarray(spec.reference.at(0.0)[0]), (n, 1))
    for episode in range(2):  # the second after a reset: both forget their state alike
        fast.reset(list(range(n)))
        loop.reset(list(range(n)))
        for _ in range(6):
            obs = np.zeros((n, 4 * d), dtype=np.float32)
            # Errors from well inside the fine grid to beyond the coarse one (capture's switch).
            scale = np.exp(rng.uniform(np.log(1e-3), np.log(3.0), (n, d))) * rng.choice([-1, 1], (n, d))
            obs[:, :d] = reference + scale
            obs[:, d : 2 * d] = rng.normal(0.0, 2.0, (n, d))
            obs[:, 2 * d : 3 * d] = reference
            obs[:, 3 * d :] = rng.normal(0.0, 0.1, (n, d))
            np.testing.assert_array_equal(fast.act(obs), loop.act(obs), err_msg=f"episode {episode}")
    if name == "fpid":
        assert np.any(fast.integral != 0.0)  # the integral took part


@pytest.mark.parametrize("task", ["hpend-step", "vpend-step", "vpend-gerber", "dr106-step"])
def test_the_batched_mass_matrices_and_products_are_the_single_ones(task):
    spec, rng = get_task(task), np.random.default_rng(3)
    d = spec.n_dof
    states, z = rng.normal(0.0, 2.0, (3000, 2 * d)), rng.normal(0.0, 1.0, (3000, d))
    single = natural.mass_matrix_function(spec)
    mass = natural.batch_mass_matrix_function(spec)(states)
    np.testing.assert_array_equal(mass, [single(state) for state in states])
    np.testing.assert_array_equal(  # the stacked matmul is the single's (n, n) @ (n,)
        np.matmul(mass, z[:, :, None])[:, :, 0], [single(s) @ v for s, v in zip(states, z)]
    )


@pytest.mark.parametrize("family", ["half_sine", "triangular"])
@pytest.mark.parametrize("and_op", ["min", "product"])
def test_the_rule_base_batch_with_a_width_per_element_is_the_scalar_call(family, and_op):
    rng = np.random.default_rng(7)
    x1, x2 = rng.uniform(-7.0, 7.0, (2, 40, 50))
    x1[:5], x2[:, :5] = np.round(x1[:5]), np.round(x2[:, :5])  # on the centres and term edges
    widths = rng.uniform(1.0, 4.0, (40, 50))
    widths[0] = 2.0
    rules = GridRuleBase([fpd.CENTRES, fpd.CENTRES], fpd.RULE_TABLE, family=family, and_op=and_op)
    out = rules.batch(x1, x2, width=widths)
    expected = [
        GridRuleBase([fpd.CENTRES, fpd.CENTRES], fpd.RULE_TABLE, width=w, family=family, and_op=and_op)(a, b)
        for a, b, w in zip(x1.ravel(), x2.ravel(), widths.ravel())
    ]
    np.testing.assert_array_equal(out, np.reshape(expected, out.shape))
    np.testing.assert_array_equal(rules.batch(x1, x2, width=2.0), rules.batch(x1, x2))  # broadcast
    one = GridRuleBase([fpd.CENTRES], fpd.RULE_TABLE[:, 3], family=family, and_op=and_op)
    np.testing.assert_array_equal(
        one.batch(x1[0], width=widths[0] + 0.5),
        [
            GridRuleBase([fpd.CENTRES], fpd.RULE_TABLE[:, 3], width=w + 0.5, family=family)(a)
            for a, w in zip(x1[0], widths[0])
        ],
    )
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ValueError, match="every width must be > 0"):
            rules.batch(x1, x2, width=np.full(x1.shape, bad))
