"""The 49-rule Fuzzy-PD of seed 000 built in simpful, an independent fuzzy library.

The reference this package's rule base is checked against (tests) and timed beside
(``scripts/bench.py fuzzy``). simpful comes with the ``dev`` and ``bench`` extras.
"""

from __future__ import annotations

import math

from fuzzygym.controllers.fpd import CENTRES, RULE_TABLE, TERMS


def simpful_fpd(width: float = 2.0):
    """A simpful ``FuzzySystem`` with inputs QE, QCEA and Sugeno output QI."""
    import simpful as sf

    class HalfSine(sf.MF_object):
        def __init__(self, centre: float):
            self.centre = centre

        def _execute(self, x):
            distance = abs(x - self.centre)
            return math.cos(0.5 * math.pi * distance / width) if distance < width else 0.0

    system = sf.FuzzySystem(show_banner=False, verbose=False)
    for variable in ("QE", "QCEA"):
        sets = [sf.FuzzySet(function=HalfSine(c), term=t) for c, t in zip(CENTRES, TERMS)]
        system.add_linguistic_variable(variable, sf.LinguisticVariable(sets, universe_of_discourse=[-6, 6]))
    values = sorted({float(v) for v in RULE_TABLE.ravel()})
    names = {v: f"U{i}" for i, v in enumerate(values)}
    for value, name in names.items():
        system.set_crisp_output_value(name, value)
    rules = [
        f"IF (QE IS {TERMS[i]}) AND (QCEA IS {TERMS[j]}) THEN (QI IS {names[float(RULE_TABLE[i, j])]})"
        for i in range(7)
        for j in range(7)
    ]
    system.add_rules(rules)
    return system


def simpful_eval(system, qe: float, qcea: float) -> float:
    system.set_variable("QE", qe)
    system.set_variable("QCEA", qcea)
    return system.Sugeno_inference(["QI"], ignore_warnings=True)["QI"]
