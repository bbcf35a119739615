"""The robustness suite's perturbations on a batch: a batched counterpart of every wrapper of
:mod:`fuzzygym.envs.perturbations`, acting on all N copies of a batched rollout at once, each
copy with its own settings or none (an unperturbed copy).

A layer is built from one setting per copy: the keyword arguments of its single wrapper (e.g.
``{"steps": 3}`` for :class:`~fuzzygym.envs.perturbations.InputDelay`), or ``None`` where the
copy does not have it; the values are checked as the single wrapper checks them. Copy ``i`` of
a layer then does to its copy exactly what the single wrapper does to its environment, random
draws included: each seeded layer seeds copy ``i``'s stream from copy ``i``'s reset seed as the
wrapper does (``default_rng([seed, salt])``, the wrapper's salt), so a batched episode is, to
the last bit, the episode of ``perturbation.make_env(task)`` with the same seed (test).

- observation side: :class:`BatchObservationNoise`, :class:`BatchEncoderQuantization`;
- action side: :class:`BatchInputDelay`, :class:`BatchTorqueNoise`,
  :class:`BatchFirstOrderActuator`, :class:`BatchDisturbancePulses`;
- start side: :class:`BatchInitialSpread`.

:class:`BatchPerturbations` is a whole batch's perturbed worlds: the layers in wrapping order
(innermost first, as a chain of wrappers), per-copy plant-parameter overrides (model mismatch)
and per-copy engine options (``{"plant": "pymunk", ...}``). :func:`batch_from_suite` builds it
from the leaderboard's ``Perturbation`` objects (one copy per entry); :func:`from_chains` from
per-copy wrapper chains. :func:`fuzzygym.controllers.rollout.run_batch` runs it.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any, ClassVar, Protocol

import numpy as np
from numba import njit

from fuzzygym.envs import checks, perturbations
from fuzzygym.envs.tasks import TaskSpec

# Below this many finite differences numpy's mean over the first axis adds them in order
# whatever the array's shape, so a whole group's velocities are one call; from it on, numpy
# sums a single copy's (k, 1) history pairwise, so each copy is averaged as its own array.
_VECTORISED_DIFFERENCES = 8


class BatchLayer:
    """One batched wrapper: ``settings[i]`` the wrapper's keyword arguments for copy ``i``, or
    ``None`` (copy ``i`` passes through untouched). ``rows`` are the copies that have it.

    A rollout calls :meth:`reset` with every copy's seed before the episode, :meth:`start` on
    the seeded starts, :meth:`observe` on every observation (the reset's is step 0) and
    :meth:`act` on every action; each works on the layer's rows only. :meth:`take` is the layer
    on some of its copies, their state included (a rollout drops the copies that have ended).
    :meth:`restart` begins a new episode on some rows only, with settings of their own (a
    training environment resets each copy when its episode ends): the ``step`` of
    :meth:`observe` and :meth:`act` is then one count per copy (an array), each row's own.

    Equal settings are checked once (the checked dict is shared by the rows that have them), and
    a seeded layer draws once per distinct seed (equal seeds draw equal streams).
    """

    wrapper: ClassVar[str] = ""
    salt: ClassVar[int | None] = None  # the single wrapper's salt (None: it draws nothing)
    # Attributes with one entry per row along their first axis (settings and state): take() keeps
    # the rows of the copies it keeps. State laid out otherwise is taken by _take_state.
    per_row: ClassVar[tuple[str, ...]] = ()

    def __init__(self, task: TaskSpec, settings: Sequence[Mapping[str, Any] | None]):
        self.task = task
        self.settings = [None if s is None else dict(s) for s in settings]
        self.n = len(self.settings)
        self.rows = np.array([i for i, s in enumerate(self.settings) if s is not None], dtype=np.int64)
        self.n_dof = task.n_dof
        self.n_actuated = task.plant_model.n_actuated
        self.dt = float(task.control_period)
        checked: dict[tuple, dict[str, Any]] = {}
        chosen = []  # per row, its checked settings (the checks may normalise them)
        for s in self.settings:
            if s is None:
                continue
            key = values_key(s)
            values = checked.get(key) if key is not None else None
            if values is None:
                values = dict(s)
                self._check(values)
                if key is not None:
                    checked[key] = values
            chosen.append(values)
        self._configure(chosen)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.settings!r})"

    # --- what a subclass defines ------------------------------------------------------------

    def _check(self, values: dict[str, Any]) -> None:
        """Refuse a copy's settings as the single wrapper does (unknown names included)."""

    def _configure(self, chosen: list[dict[str, Any]]) -> None:
        """Stack the checked settings of the layer's rows (in row order)."""

    def reset(self, seeds: Sequence[int], horizon_steps: int) -> None:
        """Start an episode of at most ``horizon_steps`` steps; ``seeds`` has every copy's seed."""

    def start(self, starts: np.ndarray, fixed: np.ndarray) -> None:
        """Change the starts ``(N, n_state)`` of the rows not yet ``fixed`` (start side only)."""

    def observe(
        self, obs: np.ndarray, state: np.ndarray, step: Step, positions: np.ndarray | None = None
    ) -> None:
        """Perturb the float32 observations ``(N, 4 n_dof)`` in place (``state``: the true one).
        ``step``: the step of every copy (a number) or of each (``(N,)``); ``positions``: the
        rows (indices into :attr:`rows`) to observe, by default all (a restarted copy's first
        observation leaves the other rows' state as it is)."""

    def act(self, actions: np.ndarray, step: Step) -> np.ndarray:
        """The actions ``(N, n_actuated)`` float64 this layer passes inward (rows changed)."""
        return actions

    def torque_limits(self, limits: np.ndarray) -> None:
        """Set, in place, the rows' torque of a full action ``(N, n_actuated)`` where this layer
        gives its copies their own (the simulator's :attr:`TaskSimulator.torque_limits`)."""

    # --- shared ---------------------------------------------------------------------------

    def subset(self, copies: np.ndarray) -> BatchLayer | None:
        """The layer on copies ``copies`` only (in that order), or ``None`` if none has it."""
        settings = [self.settings[int(i)] for i in copies]
        if all(s is None for s in settings):
            return None
        return type(self)(self.task, settings)

    def take(self, keep: np.ndarray) -> BatchLayer:
        """The layer on the copies at positions ``keep`` (increasing) of its batch, mid-episode:
        each kept row with its settings and its state as they are now (this layer unchanged)."""
        keep = np.asarray(keep, dtype=np.int64)
        mask = np.isin(self.rows, keep)
        new = copy.copy(self)
        new.settings = [self.settings[i] for i in keep.tolist()]
        new.n = len(keep)
        new.rows = np.searchsorted(keep, self.rows[mask]).astype(np.int64)
        for name in self.per_row:
            setattr(new, name, getattr(self, name)[mask])
        new._take_state(self, mask)
        return new

    def _take_state(self, old: BatchLayer, mask: np.ndarray) -> None:
        """Keep rows ``mask`` of ``old``'s state that is not in :attr:`per_row` (self: the copy)."""

    def restart(
        self,
        positions: np.ndarray,
        settings: Sequence[Mapping[str, Any]],
        seeds: Sequence[int],
        horizon_steps: int,
    ) -> None:
        """Rows ``positions`` (indices into :attr:`rows`) begin a new episode of at most
        ``horizon_steps`` steps with ``settings`` (one per position, checked as a new layer's)
        and ``seeds`` (one per position): each is then what a new layer of its settings alone,
        :meth:`reset` with its seed, would be. The other rows go on as they were."""
        positions = np.asarray(positions, dtype=np.int64)
        if len(settings) != len(positions) or len(seeds) != len(positions):
            raise ValueError(f"{len(settings)} settings and {len(seeds)} seeds for {len(positions)} rows")
        if not len(positions):
            return
        fresh = type(self)(self.task, settings)
        fresh.reset(seeds, horizon_steps)
        for name in self.per_row:
            ours, theirs = _same_trailing(getattr(self, name), getattr(fresh, name))
            ours[positions] = theirs
            setattr(self, name, ours)
        self._restart_state(fresh, positions)
        for position, values in zip(positions.tolist(), fresh.settings):
            self.settings[int(self.rows[position])] = values

    def _restart_state(self, fresh: BatchLayer, positions: np.ndarray) -> None:
        """Give rows ``positions`` ``fresh``'s state that is not in :attr:`per_row`."""

    def _row_steps(self, step: Step, positions: np.ndarray | None = None) -> np.ndarray:
        """Each row's step (of the rows ``positions``, by default all), int64."""
        if isinstance(step, np.ndarray):
            rows = self.rows if positions is None else self.rows[positions]
            return step[rows].astype(np.int64, copy=False)
        return np.full(len(self.rows) if positions is None else len(positions), int(step), dtype=np.int64)

    def _seeded(
        self, seeds: Sequence[int], draw: Callable[..., Any], keys: Sequence[Any] | None = None
    ) -> tuple[list, np.ndarray]:
        """``draw(rng)`` once per distinct seed of the rows, ``rng`` seeded from it as the single
        wrapper seeds its stream; with ``keys`` (one per row: a setting the draw depends on),
        ``draw(rng, key)`` once per distinct (seed, key). Returns the draws in order of first
        appearance and, per row, the index of its draw."""
        salt = int(self.salt or 0)
        index: dict[Any, int] = {}
        draws: list = []
        which = np.empty(len(self.rows), dtype=np.int64)
        for r, i in enumerate(self.rows.tolist()):
            seed = int(seeds[i])
            key = seed if keys is None else (seed, keys[r])
            k = index.get(key)
            if k is None:
                k = index[key] = len(draws)
                rng = np.random.default_rng([seed, salt])
                draws.append(draw(rng) if keys is None else draw(rng, keys[r]))
            which[r] = k
        return draws, which

    @staticmethod
    def _take(values: dict[str, Any], name: str, default: Any = None, required: bool = True) -> Any:
        if name not in values:
            if required:
                raise ValueError(f"missing setting {name!r}")
            return default
        return values[name]


Step = int | np.ndarray  # one step for every copy, or each copy's own (an (N,) array)


def _same_trailing(ours: np.ndarray, theirs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``ours`` and ``theirs`` zero-padded to the same shape past their first axis (a ring as
    long as the longest of either's delays or windows; each row indexes its own part)."""
    if ours.shape[1:] == theirs.shape[1:]:
        return ours, theirs
    shape = tuple(max(a, b) for a, b in zip(ours.shape[1:], theirs.shape[1:]))

    def padded(array: np.ndarray) -> np.ndarray:
        out = np.zeros((array.shape[0], *shape), dtype=array.dtype)
        out[(slice(None), *(slice(0, k) for k in array.shape[1:]))] = array
        return out

    return padded(ours), padded(theirs)


def values_key(values: Mapping[str, Any]) -> tuple | None:
    """A hashable key equal only for mappings of the same values bit for bit (``1``, ``1.0``,
    ``True``, ``0.0`` and ``-0.0`` stay apart; arrays by dtype, shape and bytes), or ``None``
    where a name is not text or a value is of another kind (such a mapping shares nothing)."""
    if not all(isinstance(name, str) for name in values):
        return None
    try:
        return tuple(sorted((name, _frozen(value)) for name, value in values.items()))
    except TypeError:
        return None


def _frozen(value: Any) -> tuple:
    if isinstance(value, (bool, int, float, str, type(None), np.generic)):
        return (type(value), repr(value))  # exact: a float's repr is its shortest round trip
    if isinstance(value, np.ndarray) and value.dtype.kind != "O":
        return (np.ndarray, value.dtype.str, value.shape, value.tobytes())
    if isinstance(value, (list, tuple)):
        return (type(value), tuple(_frozen(member) for member in value))
    raise TypeError(type(value).__name__)


def _per_setting(chosen: list[dict[str, Any]], function) -> list:
    """``function(values)`` per row, computed once per distinct (shared) settings dict."""
    done: dict[int, Any] = {}
    out = []
    for values in chosen:
        key = id(values)
        if key not in done:
            done[key] = function(values)
        out.append(done[key])
    return out


def _joined_draws(
    draws: np.ndarray, which: np.ndarray, fresh: np.ndarray, positions: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """A noise layer's episode draws ``(steps + 1, streams, width)`` with ``fresh``'s streams
    added for the restarted rows ``positions`` (whose ``which`` already index ``fresh``'s), and
    the streams no row reads any more dropped once they are most of them."""
    if draws.shape[0] != fresh.shape[0]:
        raise ValueError(
            f"a restart of {fresh.shape[0] - 1} steps on a layer reset for {draws.shape[0] - 1}:"
            " reset the batch before restarting copies, with the same horizon"
        )
    which = which.copy()
    which[positions] += draws.shape[1]
    draws = np.concatenate([draws, fresh], axis=1)
    used = np.unique(which)
    if 2 * len(used) < draws.shape[1]:
        draws, which = draws[:, used], np.searchsorted(used, which)
    return draws, which


def _only(values: Mapping[str, Any], allowed: Sequence[str], wrapper: str) -> None:
    unknown = sorted(set(values) - set(allowed))
    if unknown:
        raise ValueError(f"unknown setting(s) {unknown} of {wrapper}; allowed: {list(allowed)}")


# --- compiled inner loops (the wrappers' arithmetic, element for element) ------------------


@njit(cache=True)
def _add_noise(obs, rows, noise, which, std):  # pragma: no cover - compiled
    """``obs[rows[r], j] += noise[which[r], j] * std[r, j]`` for the state columns ``j``, in
    float64 and back to float32 (the wrapper's ``astype`` round trip)."""
    for r in range(rows.shape[0]):
        i, u = rows[r], which[r]
        for j in range(std.shape[1]):
            obs[i, j] = np.float32(np.float64(obs[i, j]) + noise[u, j] * std[r, j])


@njit(cache=True)
def _delay(actions, rows, steps, ring, step, out):  # pragma: no cover - compiled
    """Queue each row's action (as float32) in slot ``step[r] % (steps[r] + 1)`` of its ring
    and write the action of ``steps[r]`` periods ago (zero before the first arrives) into
    ``out``: a row's ring holds its last ``steps[r] + 1`` actions."""
    for r in range(rows.shape[0]):
        length = steps[r] + 1
        for k in range(actions.shape[1]):
            ring[r, step[r] % length, k] = np.float32(actions[rows[r], k])
        late = step[r] - steps[r]
        for k in range(actions.shape[1]):
            out[rows[r], k] = 0.0 if late < 0 else np.float64(ring[r, late % length, k])


@njit(inline="always")
def _unit_clip(a):  # pragma: no cover - compiled
    """``numpy.clip(a, -1, 1)`` (NaN stays NaN)."""
    if a < -1.0:
        return -1.0
    if a > 1.0:
        return 1.0
    return a


@njit(cache=True)
def _noisy_actions(actions, rows, noise, which, std):  # pragma: no cover - compiled
    """``actions[rows[r], k] = clip(actions[rows[r], k] + noise[which[r], k] * std[r, k], -1, 1)``."""
    for r in range(rows.shape[0]):
        for k in range(actions.shape[1]):
            actions[rows[r], k] = _unit_clip(actions[rows[r], k] + noise[which[r], k] * std[r, k])


@njit(cache=True)
def _first_order(actions, rows, gain, previous):  # pragma: no cover - compiled
    """Each row's actuator output ``previous += gain * (clip(command, -1, 1) - previous)`` (in
    place), passed on as its action."""
    for r in range(rows.shape[0]):
        for k in range(actions.shape[1]):
            commanded = _unit_clip(actions[rows[r], k])
            previous[r, k] = previous[r, k] + gain[r, 0] * (commanded - previous[r, k])
            actions[rows[r], k] = previous[r, k]


@njit(cache=True)
def _pulsed(actions, rows, step, phase, period, duration, magnitude):  # pragma: no cover - compiled
    """``clip(action + pulse, -1, 1)`` per row, the pulse ``magnitude[r]`` while the row's pulse
    train is on at its step ``step[r]`` and ``0.0`` (still added: ``-0.0 + 0.0`` is ``0.0``)
    otherwise."""
    for r in range(rows.shape[0]):
        since = step[r] - phase[r]
        pulse = magnitude[r] if since >= 0 and since % period[r] < duration[r] else 0.0
        for k in range(actions.shape[1]):
            actions[rows[r], k] = _unit_clip(actions[rows[r], k] + pulse)


# --- observation side ----------------------------------------------------------------------


class BatchObservationNoise(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.ObservationNoise` per copy: ``{"std": ...}``."""

    wrapper = "ObservationNoise"
    salt = 7919
    per_row = ("std", "_which")

    def _check(self, values):
        _only(values, ("std",), self.wrapper)

    def _configure(self, chosen):
        n_state = 2 * self.n_dof

        def checked(values):
            std = np.broadcast_to(np.asarray(self._take(values, "std"), dtype=np.float64), (n_state,)).copy()
            if not np.all(np.isfinite(std)) or np.any(std < 0):
                raise ValueError(f"noise std = {std.tolist()} must be finite and >= 0")
            return std

        self.std = np.array(_per_setting(chosen, checked)).reshape(len(chosen), n_state)
        self._noise = np.zeros((0, len(chosen), n_state))  # (steps + 1, distinct seeds, n_state)
        self._which = np.arange(len(chosen))  # per row, its seed's column of _noise

    def reset(self, seeds, horizon_steps):
        # Draw the whole episode's noise at once (one observation per step and the reset's),
        # once per distinct seed: rows with one seed read one column.
        shape = (horizon_steps + 1, self.std.shape[1])
        draws, self._which = self._seeded(seeds, lambda rng: rng.normal(0.0, 1.0, shape))
        self._noise = np.stack(draws, axis=1) if draws else self._noise

    def _restart_state(self, fresh, positions):
        self._noise, self._which = _joined_draws(self._noise, self._which, fresh._noise, positions)

    def observe(self, obs, state, step, positions=None):
        if positions is None and not isinstance(step, np.ndarray):
            _add_noise(obs, self.rows, self._noise[step], self._which, self.std)
            return
        chosen = np.arange(len(self.rows)) if positions is None else positions
        noise = self._noise[self._row_steps(step, positions), self._which[chosen]]
        _add_noise(obs, self.rows[chosen], noise, np.arange(len(chosen)), self.std[chosen])


class BatchEncoderQuantization(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.EncoderQuantization` per copy:
    ``{"counts_per_rev": ..., "velocity_window": ...}`` (defaults 1250 and 3, the wrapper's).

    Each copy keeps a ring of its last ``window + 1`` quantised angles; below
    :data:`_VECTORISED_DIFFERENCES` differences one compiled call measures them all
    (:func:`_encoder_measure`), from it on numpy averages each copy's as the wrapper does."""

    wrapper = "EncoderQuantization"

    def _check(self, values):
        _only(values, ("counts_per_rev", "velocity_window"), self.wrapper)
        values["counts_per_rev"] = checks.integer("counts_per_rev", values.get("counts_per_rev", 1250), 1)
        values["velocity_window"] = checks.integer("velocity_window", values.get("velocity_window", 3), 1)

    per_row = ("resolution", "window", "_ring", "_filled", "_head")

    def _configure(self, chosen):
        self.resolution = np.array([2.0 * np.pi / v["counts_per_rev"] for v in chosen])
        self.window = np.array([v["velocity_window"] for v in chosen], dtype=np.int64)
        length = int(self.window.max(initial=0)) + 1
        self._ring = np.zeros((len(chosen), length, self.n_dof))  # row r uses its first window + 1
        self._filled = np.zeros(len(chosen), dtype=np.int64)  # samples in each row's ring
        self._head = np.zeros(len(chosen), dtype=np.int64)  # each row's next slot

    def reset(self, seeds, horizon_steps):
        self._filled[:] = 0
        self._head[:] = 0

    def observe(self, obs, state, step, positions=None):
        chosen = np.arange(len(self.rows)) if positions is None else np.asarray(positions, dtype=np.int64)
        long = self.window[chosen] >= _VECTORISED_DIFFERENCES
        short = chosen if not long.any() else chosen[~long]
        args = (self.resolution, self.window, self._ring, self._filled, self._head)
        if short.size:
            _encoder_measure(state, self.rows, short, *args, self.dt, obs)
        for r in chosen[long].tolist():
            _encoder_quantise(state, self.rows, np.array([r]), *args)
            filled, head, length = int(self._filled[r]), int(self._head[r]), int(self.window[r]) + 1
            angles = self._ring[r, (head - filled + np.arange(filled)) % length]  # oldest first
            if filled == 1:
                velocity = np.zeros(self.n_dof)
            else:
                with np.errstate(invalid="ignore", over="ignore"):  # a diverged copy's state
                    velocity = np.mean(np.diff(angles, axis=0) / self.dt, axis=0)
            obs[self.rows[r], : 2 * self.n_dof] = np.concatenate([angles[-1], velocity])


@njit(cache=True)
def _encoder_quantise(
    state, rows, chosen, resolution, window, ring, filled, head
):  # pragma: no cover - compiled
    """Quantise the angles of rows ``chosen`` (``floor(angle / resolution) * resolution``) into
    each one's next slot of its ring (of ``window + 1`` samples); its count and head advance."""
    for p in range(chosen.shape[0]):
        r = chosen[p]
        length = window[r] + 1
        slot = head[r]
        for j in range(ring.shape[2]):
            ring[r, slot, j] = math.floor(state[rows[r], j] / resolution[r]) * resolution[r]
        head[r] = (slot + 1) % length
        filled[r] = min(filled[r] + 1, length)


@njit(cache=True)
def _encoder_measure(
    state, rows, chosen, resolution, window, ring, filled, head, dt, obs
):  # pragma: no cover - compiled
    """:func:`_encoder_quantise`, then per row its measured angles (the newest sample) and
    velocities into ``obs``: the differences of successive samples over ``dt``, added in order
    and divided by their count (numpy's ``mean(diff(angles, axis=0) / dt, axis=0)`` below
    :data:`_VECTORISED_DIFFERENCES` differences, to the bit), zero with one sample."""
    _encoder_quantise(state, rows, chosen, resolution, window, ring, filled, head)
    d = ring.shape[2]
    for p in range(chosen.shape[0]):
        r = chosen[p]
        i = rows[r]
        n = window[r] + 1
        count = filled[r]
        newest = (head[r] - 1) % n
        oldest = (head[r] - count) % n
        for j in range(d):
            obs[i, j] = ring[r, newest, j]
            if count == 1:
                obs[i, d + j] = 0.0
                continue
            total = 0.0
            for k in range(1, count):
                later, earlier = (oldest + k) % n, (oldest + k - 1) % n
                difference = (ring[r, later, j] - ring[r, earlier, j]) / dt
                total = difference if k == 1 else total + difference
            obs[i, d + j] = total / (count - 1)


# --- action side ---------------------------------------------------------------------------


class BatchInputDelay(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.InputDelay` per copy: ``{"steps": ...}`` (the
    delayed actions are float32, as the wrapper queues them)."""

    wrapper = "InputDelay"

    def _check(self, values):
        _only(values, ("steps",), self.wrapper)
        values["steps"] = checks.integer("delay steps", self._take(values, "steps"), 0)

    per_row = ("steps", "_ring")

    def _configure(self, chosen):
        self.steps = np.array([v["steps"] for v in chosen], dtype=np.int64)
        length = int(self.steps.max(initial=0)) + 1  # row r uses its first steps + 1
        self._ring = np.zeros((len(chosen), length, self.n_actuated), dtype=np.float32)

    def act(self, actions, step):
        out = actions.copy()  # the queue holds float32 actions, as the wrapper's astype
        _delay(actions, self.rows, self.steps, self._ring, self._row_steps(step), out)
        return out


class BatchTorqueNoise(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.TorqueNoise` per copy: ``{"std": ...}``."""

    wrapper = "TorqueNoise"
    salt = 6007
    per_row = ("std", "_which")

    def _check(self, values):
        _only(values, ("std",), self.wrapper)

    def _configure(self, chosen):
        shape = (self.n_actuated,)
        self.std = np.array(
            _per_setting(
                chosen, lambda v: perturbations._finite_nonneg("torque noise std", v.get("std"), shape)
            )
        ).reshape(len(chosen), self.n_actuated)
        self._noise = np.zeros((0, len(chosen), self.n_actuated))  # (steps + 1, distinct seeds, m)
        self._which = np.arange(len(chosen))

    def reset(self, seeds, horizon_steps):
        shape = (horizon_steps + 1, self.n_actuated)
        draws, self._which = self._seeded(seeds, lambda rng: rng.normal(0.0, 1.0, shape))
        self._noise = np.stack(draws, axis=1) if draws else self._noise

    def _restart_state(self, fresh, positions):
        self._noise, self._which = _joined_draws(self._noise, self._which, fresh._noise, positions)

    def act(self, actions, step):
        actions = actions.copy()
        if isinstance(step, np.ndarray):
            noise = self._noise[self._row_steps(step), self._which]
            _noisy_actions(actions, self.rows, noise, np.arange(len(self.rows)), self.std)
        else:
            _noisy_actions(actions, self.rows, self._noise[step], self._which, self.std)
        return actions


class BatchFirstOrderActuator(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.FirstOrderActuator` per copy: ``{"k": ...}``."""

    wrapper = "FirstOrderActuator"

    def _check(self, values):
        _only(values, ("k",), self.wrapper)
        k = self._take(values, "k")
        if not checks.is_real(k):
            raise ValueError(f"actuator k = {k!r} must be a number in (0, 1]")
        if not (0.0 < float(k) <= 1.0):
            raise ValueError(f"actuator k = {k!r} must be in (0, 1]")

    per_row = ("k", "_previous")

    def _configure(self, chosen):
        self.k = np.array([float(v["k"]) for v in chosen])[:, None]
        self._previous = np.zeros((len(chosen), self.n_actuated))

    def reset(self, seeds, horizon_steps):
        self._previous = np.zeros((len(self.rows), self.n_actuated))

    def act(self, actions, step):
        actions = actions.copy()
        _first_order(actions, self.rows, self.k, self._previous)
        return actions


class BatchDisturbancePulses(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.DisturbancePulses` per copy:
    ``{"magnitude": ..., "duration": ..., "period": ...}`` (each copy's phase drawn from its seed)."""

    wrapper = "DisturbancePulses"
    salt = 8111

    def _check(self, values):
        _only(values, ("magnitude", "duration", "period"), self.wrapper)
        magnitude = self._take(values, "magnitude")
        if not checks.is_real(magnitude) or not math.isfinite(magnitude):
            raise ValueError(f"disturbance magnitude = {magnitude!r} must be a finite number")
        duration = perturbations._seconds("disturbance duration", self._take(values, "duration"))
        period = perturbations._seconds("disturbance period", self._take(values, "period"))
        duration_steps = round(duration / self.dt)
        period_steps = round(period / self.dt)
        if duration_steps < 1:
            raise ValueError(
                f"disturbance duration = {values['duration']!r} is shorter than the control period {self.dt}"
            )
        if period_steps <= duration_steps:
            raise ValueError(
                f"disturbance period = {values['period']!r} must be longer than"
                f" duration = {values['duration']!r}"
            )
        values.update(magnitude=float(magnitude), duration_steps=duration_steps, period_steps=period_steps)

    per_row = ("magnitude", "duration_steps", "period_steps", "phase_steps")

    def _configure(self, chosen):
        self.magnitude = np.array([v["magnitude"] for v in chosen])
        self.duration_steps = np.array([v["duration_steps"] for v in chosen], dtype=np.int64)
        self.period_steps = np.array([v["period_steps"] for v in chosen], dtype=np.int64)
        self.phase_steps = np.zeros(len(chosen), dtype=np.int64)

    def reset(self, seeds, horizon_steps):
        # Once per distinct (seed, period): the draw depends on both.
        periods = self.period_steps.tolist()
        draws, which = self._seeded(seeds, lambda rng, period: int(rng.integers(0, period)), keys=periods)
        self.phase_steps = np.array(draws, dtype=np.int64)[which]

    def act(self, actions, step):
        actions = actions.copy()
        _pulsed(
            actions,
            self.rows,
            self._row_steps(step),
            self.phase_steps,
            self.period_steps,
            self.duration_steps,
            self.magnitude,
        )
        return actions


# --- start side ----------------------------------------------------------------------------


class BatchInitialSpread(BatchLayer):
    """:class:`~fuzzygym.envs.perturbations.InitialSpread` per copy: ``{"spread": ...}`` (the
    nominal start plus each copy's seeded uniform draw; an explicit start still wins)."""

    wrapper = "InitialSpread"
    salt = 9173

    def _check(self, values):
        _only(values, ("spread",), self.wrapper)

    per_row = ("spread", "_draws")

    def _configure(self, chosen):
        self.nominal = np.asarray(self.task.initial_state, dtype=np.float64)
        shape = self.nominal.shape
        self.spread = np.array(
            _per_setting(
                chosen, lambda v: perturbations._finite_nonneg("initial spread", v.get("spread"), shape)
            )
        ).reshape(len(chosen), self.nominal.shape[0])
        self._draws = np.zeros_like(self.spread)

    def reset(self, seeds, horizon_steps):
        draws, which = self._seeded(seeds, lambda rng: rng.uniform(-1.0, 1.0, self.nominal.shape))
        self._draws = np.array(draws).reshape(len(draws), self.spread.shape[1])[which]

    def start(self, starts, fixed):
        free = ~fixed[self.rows]
        rows = self.rows[free]
        starts[rows] = self.nominal + self._draws[free] * self.spread[free]
        fixed[rows] = True


BATCH_LAYERS: dict[str, type[BatchLayer]] = {
    cls.wrapper: cls
    for cls in (
        BatchInputDelay,
        BatchObservationNoise,
        BatchEncoderQuantization,
        BatchTorqueNoise,
        BatchFirstOrderActuator,
        BatchDisturbancePulses,
        BatchInitialSpread,
    )
}


# --- a whole batch -------------------------------------------------------------------------


class BatchPerturbations:
    """The perturbed worlds of an N-copy batch.

    Args:
        n: the number of copies.
        layers: batched layers of ``n`` settings each, in wrapping order (innermost first, as
            ``Perturbation.wrappers``): observations pass them first to last, actions last to
            first, starts last to first (an outer :class:`BatchInitialSpread` wins).
        params: per copy, plant-parameter overrides (``None`` or ``{}``: nominal).
        engines: per copy, engine options (``{}``: the task's engine; e.g. ``{"plant":
            "pymunk", "coulomb_friction": 0.01}``, the keywords of ``FuzzyGymEnv``).
    """

    def __init__(
        self,
        n: int,
        layers: Sequence[BatchLayer] = (),
        params: Sequence[Mapping[str, Any] | None] | None = None,
        engines: Sequence[Mapping[str, Any] | None] | None = None,
    ):
        self.n = checks.integer("n", n, 1)
        self.layers = [layer for layer in layers if len(layer.rows)]  # a layer no copy has does nothing
        for layer in self.layers:
            if layer.n != self.n:
                raise ValueError(f"{layer!r} has {layer.n} settings for a batch of {self.n} copies")
        self.params = [dict(p or {}) for p in (params if params is not None else [None] * self.n)]
        self.engines = [dict(e or {}) for e in (engines if engines is not None else [None] * self.n)]
        self.spread_rows = np.zeros(0, dtype=np.int64)  # copies whose start a layer set (start())
        if len(self.params) != self.n or len(self.engines) != self.n:
            raise ValueError(
                f"{len(self.params)} parameter sets and {len(self.engines)} engines"
                f" for a batch of {self.n} copies"
            )

    def __repr__(self) -> str:
        return (
            f"BatchPerturbations(n={self.n}, layers={self.layers!r}, params={self.params!r},"
            f" engines={self.engines!r})"
        )

    def engine_groups(self) -> list[tuple[dict[str, Any], np.ndarray]]:
        """The copies by engine options, in order of first appearance: ``(options, copies)``."""
        groups: dict[tuple, tuple[dict[str, Any], list[int]]] = {}
        for i, engine in enumerate(self.engines):
            key = tuple(sorted((k, repr(v)) for k, v in engine.items()))
            groups.setdefault(key, (engine, []))[1].append(i)
        return [(engine, np.array(copies, dtype=np.int64)) for engine, copies in groups.values()]

    def subset(self, copies: Sequence[int] | np.ndarray) -> BatchPerturbations:
        """The perturbations of copies ``copies`` only, in that order."""
        copies = np.asarray(copies, dtype=np.int64)
        layers = [sub for layer in self.layers if (sub := layer.subset(copies)) is not None]
        return BatchPerturbations(
            len(copies),
            layers,
            [self.params[int(i)] for i in copies],
            [self.engines[int(i)] for i in copies],
        )

    def take(self, keep: Sequence[int] | np.ndarray) -> BatchPerturbations:
        """The batch's copies at positions ``keep`` (increasing) only, mid-episode: each layer
        :meth:`BatchLayer.take` of them, state included (this batch unchanged)."""
        keep = np.asarray(keep, dtype=np.int64)
        new = copy.copy(self)
        new.n = len(keep)
        new.layers = [taken for layer in self.layers if len((taken := layer.take(keep)).rows)]
        new.params = [self.params[i] for i in keep.tolist()]
        new.engines = [self.engines[i] for i in keep.tolist()]
        new.spread_rows = np.flatnonzero(np.isin(keep, self.spread_rows))
        return new

    def check_task(self, task: TaskSpec) -> None:
        """Refuse a task whose joints or control period differ from the layers' task."""
        for layer in self.layers:
            if layer.n_dof != task.n_dof or layer.dt != float(task.control_period):
                raise ValueError(
                    f"{layer!r} was built for {layer.task.name} (n_dof {layer.n_dof}, control period"
                    f" {layer.dt}); the batch runs {task.name}"
                )

    # --- the rollout's calls ------------------------------------------------------------------

    def reset(self, seeds: Sequence[int], horizon_steps: int) -> None:
        """Seed every layer's copies from ``seeds`` for an episode of at most ``horizon_steps``."""
        seeds = [int(seed) for seed in seeds]  # Python ints: any seed >= 0 the environment takes
        for layer in self.layers:
            layer.reset(seeds, horizon_steps)

    def restart(
        self,
        copies: Sequence[int] | np.ndarray,
        entries: Sequence[SuiteEntry | None],
        seeds: Sequence[int],
        horizon_steps: int,
    ) -> None:
        """Copies ``copies`` begin a new episode of at most ``horizon_steps`` steps, each in its
        world ``entries[k]`` (a suite entry, or ``None``: unperturbed) seeded ``seeds[k]``; the
        other copies go on. A restarted copy's layers are then, to the bit, those of a batch of
        that world alone :meth:`reset` with that seed, and its plant parameters the entry's
        (:attr:`params`; the caller's simulator takes them). Its new world must have the wrappers
        its last one had, in that order (it stays in the same layers: another chain of wrappers
        is refused) and the same engine; the start is then :meth:`start`'s, of those copies."""
        copies = np.asarray(copies, dtype=np.int64)
        if not len(entries) == len(seeds) == len(copies):
            raise ValueError(f"{len(entries)} worlds and {len(seeds)} seeds for {len(copies)} copies")
        chains, params, engines = suite_chains(entries)
        member = np.zeros((len(self.layers), self.n), dtype=np.bool_)
        for k, layer in enumerate(self.layers):
            member[k, layer.rows] = True
        restarted: dict[int, list[tuple[int, Mapping[str, Any], int]]] = {}
        for copy_, chain, engine, seed in zip(copies.tolist(), chains, engines, seeds):
            mine = np.flatnonzero(member[:, copy_]).tolist()
            had = [self.layers[k].wrapper for k in mine]
            if [name for name, _ in chain] != had or dict(engine or {}) != self.engines[copy_]:
                raise ValueError(
                    f"copy {copy_} restarts in a world of wrappers {[name for name, _ in chain]} on"
                    f" {dict(engine or {})!r}; it has {had} on {self.engines[copy_]!r} (a restart keeps"
                    " a copy's wrappers and engine: choose its worlds from one category)"
                )
            for k, (_, kwargs) in zip(mine, chain):
                restarted.setdefault(k, []).append((copy_, kwargs, int(seed)))
        for k, items in restarted.items():
            layer = self.layers[k]
            positions = np.searchsorted(layer.rows, [copy_ for copy_, _, _ in items])
            layer.restart(positions, [kw for _, kw, _ in items], [sd for _, _, sd in items], horizon_steps)
        for copy_, mismatch in zip(copies.tolist(), params):
            self.params[copy_] = dict(mismatch or {})

    def start(self, starts: np.ndarray, copies: Sequence[int] | np.ndarray | None = None) -> np.ndarray:
        """Starts with the start-side layers applied (outermost first), to every copy or to
        ``copies`` only; the copies they set are marked (:attr:`spread_rows`)."""
        starts = np.array(starts, dtype=np.float64)
        fixed = np.zeros(self.n, dtype=np.bool_)
        if copies is not None:
            fixed[:] = True
            fixed[np.asarray(copies, dtype=np.int64)] = False
        others = fixed.copy()
        for layer in reversed(self.layers):
            layer.start(starts, fixed)
        self.spread_rows = np.flatnonzero(fixed & ~others)
        return starts

    def observe(
        self, obs: np.ndarray, state: np.ndarray, step: Step, copies: np.ndarray | None = None
    ) -> np.ndarray:
        """The observations with the observation-side layers applied (innermost first). ``step``:
        every copy's step, or each copy's (``(N,)``); ``copies``: observe those only (a restarted
        copy's first observation), the others' layers untouched."""
        obs = np.array(obs, dtype=np.float32)
        if copies is None:
            for layer in self._observing:
                layer.observe(obs, state, step)
            return obs
        chosen = np.zeros(self.n, dtype=np.bool_)
        chosen[copies] = True
        for layer in self._observing:
            positions = np.flatnonzero(chosen[layer.rows])
            if positions.size:
                layer.observe(obs, state, step, positions)
        return obs

    def act(self, actions: np.ndarray, step: Step) -> np.ndarray:
        """The actions with the action-side layers applied (outermost first); ``step`` as in
        :meth:`observe`."""
        actions = np.asarray(actions, dtype=np.float64)
        for layer in self._acting:
            actions = layer.act(actions, step)
        return actions

    @property
    def _observing(self) -> list[BatchLayer]:
        """The layers that change observations, innermost first (the others' observe is a no-op)."""
        return [layer for layer in self.layers if type(layer).observe is not BatchLayer.observe]

    @property
    def _acting(self) -> list[BatchLayer]:
        """The layers that change actions, outermost first."""
        return [layer for layer in reversed(self.layers) if type(layer).act is not BatchLayer.act]

    def torque_limits(self, limits: np.ndarray) -> np.ndarray:
        """Per copy, the torque of a full action ``(N, n_actuated)``: ``limits`` (the task's)
        where no layer gives the copy its own."""
        limits = np.array(limits, dtype=np.float64)
        for layer in self.layers:
            layer.torque_limits(limits)
        return limits


def from_chains(
    task: TaskSpec,
    chains: Sequence[Sequence[tuple[str, Mapping[str, Any]]]],
    params: Sequence[Mapping[str, Any] | None] | None = None,
    engines: Sequence[Mapping[str, Any] | None] | None = None,
) -> BatchPerturbations:
    """The batch whose copy ``i`` is wrapped in ``chains[i]`` (``(wrapper name, kwargs)``,
    innermost first, the names of :data:`BATCH_LAYERS`; ``()``: unwrapped).

    The layers are the copies' chains merged in order: each copy's chain is matched, in its
    order, against the layers so far and a layer is added where none fits, so every copy meets
    its wrappers in its own order and no other.
    """
    n = len(chains)
    kinds: list[str] = []
    settings: list[list[Mapping[str, Any] | None]] = []
    for i, chain in enumerate(chains):
        at = 0
        for entry in chain:
            name, kwargs = entry
            if name not in BATCH_LAYERS:
                raise ValueError(f"unknown wrapper {name!r}; choose from {sorted(BATCH_LAYERS)}")
            found = next((j for j in range(at, len(kinds)) if kinds[j] == name), None)
            if found is None:
                kinds.insert(at, name)
                settings.insert(at, [None] * n)
                found = at
            settings[found][i] = dict(kwargs)
            at = found + 1
    layers = [BATCH_LAYERS[kind](task, values) for kind, values in zip(kinds, settings)]
    return BatchPerturbations(n, layers, params, engines)


class SuiteEntry(Protocol):
    """What :func:`batch_from_suite` reads of a ``fuzzygym.evaluation.robustness.Perturbation``."""

    @property
    def params(self) -> Mapping[str, Any]: ...

    @property
    def wrappers(self) -> Sequence[tuple[str, Mapping[str, Any]]]: ...

    @property
    def engine(self) -> Mapping[str, Any]: ...


def batch_from_suite(entries: Sequence[SuiteEntry | None], task: TaskSpec) -> BatchPerturbations:
    """One copy per entry of a robustness suite (``None``: an unperturbed copy): its plant
    parameters, its wrappers as batched layers and its engine options, so that copy ``i`` of a
    batched rollout is the episode of ``entries[i].make_env(task)``."""
    if not entries:
        raise ValueError("batch_from_suite needs at least one entry")
    chains, params, engines = suite_chains(entries)
    return from_chains(task, chains, params=params, engines=engines)


def suite_chains(entries: Sequence[SuiteEntry | None]) -> tuple[list[Any], list[Any], list[Any]]:
    """``(chains, params, engines)`` of :func:`from_chains` for the entries of a robustness suite
    (:func:`batch_from_suite`'s), to join other copies' in one batch."""
    return (
        [() if e is None else tuple(e.wrappers) for e in entries],
        [None if e is None else e.params for e in entries],
        [None if e is None else e.engine for e in entries],
    )


# --- layers of RealAIGym's robustness protocol ---------------------------------------------
#
# The perturbations of RealAIGym's robustness leaderboard (fuzzygym.evaluation.realaigym_robustness,
# after the double_pendulum project's Simulator at 1e8544e) that no wrapper above models: its
# measurement delay, its motor responsiveness (which may overshoot) and its perturbation pulses
# (added after the actuator's limit). No Gymnasium wrapper of fuzzygym.envs.perturbations stands
# behind them; tests/test_realaigym_robustness.py checks each copy against a re-implementation of
# that Simulator's step, one copy at a time.


class BatchMeasurementDelay(BatchLayer):
    """The measured state ``steps`` control periods old: at step ``k`` the controller sees the
    state of step ``max(k - steps, 0)`` (the start until that many periods have passed), as
    RealAIGym's ``Simulator.get_measurement`` (``x_values[max(-n_delay, -len_X)]`` with
    ``n_delay = steps + 1``). ``{"steps": ..., "mode": "posvel"}``: ``steps`` an integer >= 0;
    ``mode`` ``"posvel"`` delays positions and velocities, ``"vel"`` the velocities only (the
    reference's two modes). The reference part of the observation stays current."""

    wrapper = "MeasurementDelay"
    MODES = ("posvel", "vel")
    per_row = ("steps", "first", "_ring")

    def _check(self, values):
        _only(values, ("steps", "mode"), self.wrapper)
        values["steps"] = checks.integer("measurement delay steps", self._take(values, "steps"), 0)
        mode = values.get("mode", "posvel")
        if mode not in self.MODES:
            raise ValueError(f"measurement delay mode = {mode!r}; choose one of {list(self.MODES)}")
        values["mode"] = mode

    def _configure(self, chosen):
        d = self.n_dof
        self.steps = np.array([v["steps"] for v in chosen], dtype=np.int64)
        self.first = np.array([0 if v["mode"] == "posvel" else d for v in chosen], dtype=np.int64)
        length = int(self.steps.max(initial=0)) + 1  # row r uses its first steps + 1
        self._ring = np.zeros((len(chosen), length, 2 * d), dtype=np.float32)

    def observe(self, obs, state, step, positions=None):
        n_state = 2 * self.n_dof
        chosen = np.arange(len(self.rows)) if positions is None else positions
        rows, delay, steps = self.rows[chosen], self.steps[chosen], self._row_steps(step, positions)
        length = delay + 1  # each row's ring holds its last delay + 1 measurements
        self._ring[chosen, steps % length] = obs[rows, :n_state]
        delayed = self._ring[chosen, np.maximum(steps - delay, 0) % length]
        columns = np.arange(n_state)[None, :] >= self.first[chosen][:, None]  # the columns each row delays
        obs[rows, :n_state] = np.where(columns, delayed, obs[rows, :n_state])


class BatchTorqueResponse(BatchLayer):
    """RealAIGym's motor responsiveness: the applied action ``a = clip(a_prev + k (a_cmd - a_prev),
    -1, 1)``, ``a_prev`` this layer's action one control period before (0 at the start), as
    ``Simulator.get_real_applied_u`` (``nu = last_u + u_responsiveness * (u - last_u)``, clipped
    to the torque limit; ``last_u`` the torque applied last, the same where no layer inside this
    one changes the action). ``{"k": ...}`` with ``0 < k <= 2``: ``k = 1`` passes the command
    through, ``k < 1`` lags (for ``k <= 1`` this is :class:`BatchFirstOrderActuator`'s filter),
    ``k > 1`` overshoots (beyond 2 the filter's own pole ``1 - k`` leaves the unit circle).
    In action units (torque / torque limit); the command is clipped to ``[-1, 1]`` first."""

    wrapper = "TorqueResponse"
    per_row = ("k", "_previous")

    def _check(self, values):
        _only(values, ("k",), self.wrapper)
        k = self._take(values, "k")
        if not checks.is_real(k) or not math.isfinite(k):
            raise ValueError(f"torque responsiveness k = {k!r} must be a number in (0, 2]")
        if not (0.0 < float(k) <= 2.0):
            raise ValueError(f"torque responsiveness k = {k!r} must be in (0, 2]")
        values["k"] = float(k)

    def _configure(self, chosen):
        self.k = np.array([v["k"] for v in chosen])[:, None]
        self._previous = np.zeros((len(chosen), self.n_actuated))

    def reset(self, seeds, horizon_steps):
        self._previous = np.zeros((len(self.rows), self.n_actuated))

    def act(self, actions, step):
        commanded = np.clip(actions[self.rows], -1.0, 1.0)
        self._previous = np.clip(self._previous + self.k * (commanded - self._previous), -1.0, 1.0)
        actions = actions.copy()
        actions[self.rows] = self._previous
        return actions


class BatchAddedTorque(BatchLayer):
    """A torque added to the actuated joints after the actuator's own limit, which does not cut
    it: RealAIGym's perturbation pulses (``Simulator.get_real_applied_u`` clips the motor torque
    to its limit, then adds ``perturbation_array[j][int(t / dt)]``, "can exceed joint limits").

    ``{"torque": ..., "limit": ..., "torque_limit": ...}``: ``torque`` the added torque (plant
    unit) per control period, ``(T,)`` or ``(T, n_actuated)``, zero after its last period;
    ``limit`` the actuator's limit (plant unit, a number or one per actuated joint);
    ``torque_limit`` (optional, default the task's) the copy's torque of a full action, which
    its simulator takes instead of the task's. The command is clipped to ``±limit``, the torque
    added, and the sum passed on as an action of ``torque_limit``, which must leave room for it:
    ``limit + max |torque| <= torque_limit`` on every joint (else refused: the simulator's own
    clip would cut the pulse). A copy is then what it is on the task with that torque limit
    (``configure(task, torque_limit=...)``), beside copies of the task's own in one batch."""

    wrapper = "AddedTorque"
    per_row = ("torque", "limit", "_room")

    def _check(self, values):
        _only(values, ("torque", "limit", "torque_limit"), self.wrapper)
        m = self.n_actuated
        torque = checks.real_array(self._take(values, "torque"))
        if (
            torque is None
            or torque.ndim not in (1, 2)
            or (torque.ndim == 2 and torque.shape[1] != m)
            or (torque.ndim == 1 and m != 1)
        ):
            raise ValueError(
                f"added torque = {values['torque']!r} must be numbers, one per control period"
                f" ((T,) or (T, {m}))"
            )
        torque = np.asarray(torque, dtype=np.float64).reshape(len(torque), m)
        if not np.all(np.isfinite(torque)):
            raise ValueError("added torque must be finite")
        limit = perturbations._finite_nonneg("actuator limit", self._take(values, "limit"), (m,))
        task_limit = np.asarray(self.task.torque_limit, dtype=np.float64)
        given = self._take(values, "torque_limit", None, required=False)
        room = task_limit if given is None else perturbations._finite_nonneg("torque_limit", given, (m,))
        if not np.all(room > 0):
            raise ValueError(f"torque_limit = {given!r} must be > 0")
        peak = np.abs(torque).max(axis=0, initial=0.0)
        if np.any(limit + peak > room):
            whose = "the task's" if given is None else "the copy's"
            raise ValueError(
                f"actuator limit {limit.tolist()} plus the added torque's peak {peak.tolist()} exceeds"
                f" {whose} torque_limit {room.tolist()}: widen it (the setting torque_limit)"
            )
        values.update(torque=torque, limit=limit, torque_limit=room)

    def _configure(self, chosen):
        length = max((len(v["torque"]) for v in chosen), default=0)
        self.torque = np.zeros((len(chosen), length, self.n_actuated))
        for r, v in enumerate(chosen):
            self.torque[r, : len(v["torque"])] = v["torque"]
        self.limit = np.array([v["limit"] for v in chosen]).reshape(len(chosen), self.n_actuated)
        self._room = np.array([v["torque_limit"] for v in chosen]).reshape(len(chosen), self.n_actuated)

    def torque_limits(self, limits):
        limits[self.rows] = self._room

    def act(self, actions, step):
        commanded = np.clip(actions[self.rows] * self._room, -self.limit, self.limit)
        length = self.torque.shape[1]
        steps = self._row_steps(step)
        inside = steps < length
        if inside.any():
            added = self.torque[np.arange(len(self.rows)), np.minimum(steps, length - 1)]
            commanded = np.where(inside[:, None], commanded + added, commanded)
        actions = actions.copy()
        actions[self.rows] = commanded / self._room
        return actions


BATCH_LAYERS.update(
    {cls.wrapper: cls for cls in (BatchMeasurementDelay, BatchTorqueResponse, BatchAddedTorque)}
)
