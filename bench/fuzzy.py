"""The fuzzy inference core beside simpful and scikit-fuzzy."""

from __future__ import annotations

import numpy as np
from rich.console import Console
from rich.table import Table

from fuzzygym import envs  # noqa: F401
from fuzzygym.bench.timing import rate
from fuzzygym.controllers.fpd import CENTRES, RULE_TABLE, TERMS
from fuzzygym.controllers.fpd_simpful import simpful_eval, simpful_fpd
from fuzzygym.controllers.fuzzy import GridRuleBase, half_sine


def bench_fuzzy(seconds: float, batch: int) -> None:
    """The 49-rule FPD: scalar calls and one batch, next to simpful and scikit-fuzzy."""

    rules = GridRuleBase([CENTRES, CENTRES], RULE_TABLE)
    rng = np.random.default_rng(0)
    inputs = rng.uniform(-6, 6, (batch, 2))
    pairs = [(float(a), float(b)) for a, b in inputs[:1000]]

    def ours_scalar() -> int:
        for a, b in pairs:
            rules(a, b)
        return len(pairs)

    def ours_batch() -> int:
        rules.batch(inputs[:, 0], inputs[:, 1])
        return batch

    system = simpful_fpd()

    def simpful_scalar() -> int:
        for a, b in pairs[:50]:
            simpful_eval(system, a, b)
        return 50

    rows = [
        ("fuzzygym GridRuleBase, scalar call", rate(ours_scalar, seconds)),
        (f"fuzzygym GridRuleBase, batch of {batch:,}", rate(ours_batch, seconds)),
        ("simpful Sugeno_inference, scalar call", rate(simpful_scalar, seconds)),
    ]
    try:
        skfuzzy_step = _skfuzzy_fpd()
    except ImportError:
        rows.append(("scikit-fuzzy (not installed: pip install -e '.[bench]')", float("nan")))
    else:

        def skfuzzy_scalar() -> int:
            for a, b in pairs[:10]:
                skfuzzy_step(a, b)
            return 10

        rows.append(("scikit-fuzzy control API (Mamdani stand-in), scalar", rate(skfuzzy_scalar, seconds)))
    ours = rows[0][1]
    table = Table(title="49-rule Fuzzy-PD evaluations (one process, OMP_NUM_THREADS=1)")
    for column in ("implementation", "evaluations/s", "time per evaluation", "fuzzygym scalar is"):
        table.add_column(column, justify="left" if column == "implementation" else "right")
    for label, value in rows:
        per = f"{1e6 / value:,.2f} us" if value == value else "-"
        ratio = f"{ours / value:,.0f}x faster" if value == value and label.find("fuzzygym") < 0 else ""
        table.add_row(label, f"{value:,.0f}" if value == value else "-", per, ratio)
    Console(width=120).print(table)
    print("targets: scalar call <= 5 us; batch >= 5,000,000 evaluations/s on one core")


def _skfuzzy_fpd():
    """The same 49 rules in scikit-fuzzy's control API. It has no singleton (Sugeno) outputs,
    so each consequent is a narrow triangle and the output a centroid: a stand-in for timing,
    not a numerical match."""
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    universe = np.linspace(-6, 6, 241)
    qe, qcea = ctrl.Antecedent(universe, "QE"), ctrl.Antecedent(universe, "QCEA")
    qi = ctrl.Consequent(np.linspace(-6.5, 6.5, 261), "QI")
    for variable in (qe, qcea):
        for centre, term in zip(CENTRES, TERMS):
            variable[term] = half_sine(universe, centre)
    for value in sorted({float(v) for v in RULE_TABLE.ravel()}):
        qi[f"U{value:g}"] = fuzz.trimf(qi.universe, [value - 0.1, value, value + 0.1])
    rules = [
        ctrl.Rule(qe[TERMS[i]] & qcea[TERMS[j]], qi[f"U{float(RULE_TABLE[i, j]):g}"])
        for i in range(7)
        for j in range(7)
    ]
    simulation = ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))

    def step(a: float, b: float) -> float:
        simulation.input["QE"] = a
        simulation.input["QCEA"] = b
        simulation.compute()
        return simulation.output["QI"]

    return step
