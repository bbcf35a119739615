"""Rule bases on a grid of terms, evaluated by the approximate centre of gravity.

A :class:`GridRuleBase` has one or two inputs, each covered by terms of one membership family
(centres and a half-width), and a table of singleton consequents, one per combination of
terms. A rule fires with strength ``AND(mu_1, mu_2)`` (``min`` or ``product``) and the output is
``sum(w * U) / sum(w)`` — the approximate centre of gravity over singletons of seed 000, which
divides by 1 instead when ``sum(w) < 1e-4``, as the listing does.

Evaluation is compiled: :meth:`GridRuleBase.__call__` for one input (a few microseconds from
Python) and :meth:`GridRuleBase.batch` for a whole array of inputs at once, optionally each
element with its own term width (N copies of a controller that differ in it).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from fuzzygym.controllers.fuzzy.membership import FAMILIES, grade

AND_MIN = 0
AND_PRODUCT = 1
AND_OPERATORS = {"min": AND_MIN, "product": AND_PRODUCT}
EMPTY_FIRING = 1e-4  # below this total strength the listing divides by 1


@njit(inline="always", error_model="numpy")
def infer_graded(x1, x2, terms, table, and_op, width1, width2, mu2):
    """One inference with the half-widths ``width1``, ``width2`` of the two inputs' terms.
    ``terms`` rows: (family, width, centre_0, centre_1, ...) per input (the width column unused).

    The second input's memberships are graded first, into the scratch ``mu2``
    (``table.shape[1]`` floats), then every rule whose two terms fire is summed, rows of the
    table in order: each grade computed once (a compiled loop over many inferences passes one
    scratch for all)."""
    n1, n2 = table.shape
    family1 = terms[0, 0]
    family2 = terms[1, 0]
    if n2 > 1:
        for j in range(n2):
            mu2[j] = grade(family2, x2, terms[1, 2 + j], width2)
    else:
        mu2[0] = 1.0
    numerator = 0.0
    denominator = 0.0
    for i in range(n1):
        mu1 = grade(family1, x1, terms[0, 2 + i], width1)
        if mu1 == 0.0:
            continue
        for j in range(n2):
            m2 = mu2[j]
            if m2 == 0.0:
                continue
            w = min(mu1, m2) if and_op == AND_MIN else mu1 * m2
            numerator += w * table[i, j]
            denominator += w
    if denominator < EMPTY_FIRING:
        denominator = 1.0
    return numerator / denominator


@njit(cache=True, error_model="numpy")
def _infer_widths(x1, x2, terms, table, and_op, width1, width2):
    """:func:`infer_graded` with a scratch of its own."""
    return infer_graded(x1, x2, terms, table, and_op, width1, width2, np.empty(table.shape[1]))


@njit(cache=True, error_model="numpy")
def _infer(x1, x2, terms, table, and_op):
    """One inference with the rule base's own widths (``terms[:, 1]``)."""
    return _infer_widths(x1, x2, terms, table, and_op, terms[0, 1], terms[1, 1])


@njit(cache=True, error_model="numpy")
def _infer_batch(x1, x2, terms, table, and_op, out):
    mu2 = np.empty(table.shape[1])
    for k in range(x1.shape[0]):
        out[k] = infer_graded(x1[k], x2[k], terms, table, and_op, terms[0, 1], terms[1, 1], mu2)


@njit(cache=True, error_model="numpy")
def _infer_batch_widths(x1, x2, widths, terms, table, and_op, out):
    mu2 = np.empty(table.shape[1])
    for k in range(x1.shape[0]):
        out[k] = infer_graded(x1[k], x2[k], terms, table, and_op, widths[k], widths[k], mu2)


class GridRuleBase:
    """A one- or two-input rule base with singleton consequents.

    Args:
        centres: term centres per input, e.g. ``[(-6, -4, ..., 6), (-6, ..., 6)]``.
        table: consequents, shape ``(len(centres[0]), len(centres[1]))`` (or ``(n,)`` for one
            input); ``table[i, j]`` is the output singleton of the rule
            "input 1 is term i AND input 2 is term j".
        width: half-width of every term's support (2 in seed 000: neighbours overlap by half).
        family: ``"half_sine"`` or ``"triangular"``.
        and_op: ``"min"`` (seed 000) or ``"product"``.
    """

    def __init__(
        self,
        centres: list[tuple[float, ...]] | tuple[tuple[float, ...], ...],
        table: np.ndarray,
        width: float = 2.0,
        family: str = "half_sine",
        and_op: str = "min",
    ):
        if family not in FAMILIES:
            raise ValueError(f"family = {family!r}; choose one of {sorted(FAMILIES)}")
        if and_op not in AND_OPERATORS:
            raise ValueError(f"and_op = {and_op!r}; choose one of {sorted(AND_OPERATORS)}")
        if not (np.isfinite(width) and width > 0):
            raise ValueError(f"width = {width!r} must be > 0")
        table = np.asarray(table, dtype=np.float64)
        if table.ndim == 1:
            table = table[:, None]
            centres = [centres[0], (0.0,)]
        if len(centres) != 2 or table.shape != (len(centres[0]), len(centres[1])):
            raise ValueError(
                f"table has shape {table.shape}; the centres ask for {tuple(len(c) for c in centres)}"
            )
        self.n_inputs = 1 if table.shape[1] == 1 else 2
        self.table = np.ascontiguousarray(table)
        self.width = float(width)
        self.family = family
        self.and_op = and_op
        n = max(len(c) for c in centres)
        self.terms = np.zeros((2, 2 + n))
        for row, c in enumerate(centres):
            self.terms[row, :2] = (FAMILIES[family], width)
            self.terms[row, 2 : 2 + len(c)] = c
        self._and = AND_OPERATORS[and_op]

    def __call__(self, x1: float, x2: float = 0.0) -> float:
        """The output for one input pair (scalars)."""
        return _infer(float(x1), float(x2), self.terms, self.table, self._and)

    def batch(
        self, x1: np.ndarray, x2: np.ndarray | None = None, width: np.ndarray | float | None = None
    ) -> np.ndarray:
        """Outputs for arrays of inputs (any shape; ``x2`` broadcast against ``x1``).

        ``width``: per element, the half-width of every term (both inputs), broadcast against
        the inputs; element ``k`` is then what a rule base built with ``width=width[k]`` gives,
        to the bit. ``None``: the rule base's own width.
        """
        x1 = np.asarray(x1, dtype=np.float64)
        x2 = np.zeros_like(x1) if x2 is None else np.asarray(x2, dtype=np.float64)
        if width is None:
            x1, x2 = np.broadcast_arrays(x1, x2)
        else:
            widths = np.asarray(width, dtype=np.float64)
            if not (np.all(np.isfinite(widths)) and np.all(widths > 0)):
                raise ValueError(f"width = {width!r}: every width must be > 0")
            x1, x2, widths = np.broadcast_arrays(x1, x2, widths)
        flat1, flat2 = np.ascontiguousarray(x1).ravel(), np.ascontiguousarray(x2).ravel()
        out = np.empty(flat1.shape[0])
        if width is None:
            _infer_batch(flat1, flat2, self.terms, self.table, self._and, out)
        else:
            flat_widths = np.ascontiguousarray(widths).ravel()
            _infer_batch_widths(flat1, flat2, flat_widths, self.terms, self.table, self._and, out)
        return out.reshape(x1.shape)
