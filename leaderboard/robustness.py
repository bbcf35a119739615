"""The robustness suite (BENCHMARK.md, "Robustness suite") as data.

Each :class:`Perturbation` is one perturbed world at one level: plant-parameter overrides and
a chain of wrappers from :mod:`fuzzygym.envs.perturbations`. The controller keeps its nominal
parameters; ``perturbation.make_env(task)`` builds the world it is evaluated in. The grid is
small on purpose (two to four levels per category, model mismatch aside) so that a whole suite
for one controller on one task runs in reasonable time; ``suite(task, categories=...,
levels=...)`` selects a subset. :func:`robustness_score` turns run outcomes into the score: per
category the fraction of successful runs, overall their mean.

Categories and levels:

- ``mismatch``: each positive numeric plant parameter x0.75 and x1.25, plus the seeds' cases:
  horizontal pendulum ``J = 6.58`` and ``12.58`` (seed 000 Fig. 4.10); vertical pendulum
  ``inertia_schedule`` ``switch`` / ``oscillate`` / ``angle`` (seed 001 Fig. 18).
- ``delay``: input delay of 1, 3 and 10 control periods (000 Figs. 4.11-4.12, 001 Fig. 19).
- ``noise``: Gaussian measurement noise of 0.001, 0.01 and 0.05 (rad, rad/s) on the state.
- ``encoder``: 1250 counts/rev, velocity averaged over 3 finite differences (002 §7.2).
- ``torque_noise``: Gaussian noise of 0.05 and 0.2 torque limits on the action.
- ``actuator``: first-order response with k = 0.5, 0.2, 0.1 per control period.
- ``disturbance``: pulses of 0.2 and 0.5 torque limits, 0.1 s long, every 2 s.
- ``initial_state``: uniform spreads of ±0.05 and ±0.2 around the nominal start (rad, rad/s).
- ``engine``: the same task on the pymunk rigid-body build of its plant (:mod:`fuzzygym.envs.pymunk_plants`),
  without and with joint friction on every joint: Coulomb 0.5 % of the actuator's torque limit
  and viscous 0.05 % of it per rad/s. On the Pendubot the passive elbow's Coulomb torque is
  then 8 % of its gravity torque theta5 g, near what RealAIGym identified on its Pendubots'
  passive joints (cf2 against m2 g r2: A.0 0.078 N m against 1.09 N m, 7.2 %; C.1 0.12 N m
  against 1.57 N m, 7.6 %). Only tasks whose plant has a
  pymunk build (the pendulums and the Pendubot) have this category.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

from fuzzygym.envs import perturbations
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS
from fuzzygym.envs.tasks import TaskSpec, get_task

MISMATCH_SCALES = (0.75, 1.25)
HPEND_J = (6.58, 12.58)  # seed 000 Fig. 4.10
INERTIA_SCHEDULES = ("switch", "oscillate", "angle")  # seed 001 Fig. 18
DELAYS = (1, 3, 10)
NOISE_STDS = (0.001, 0.01, 0.05)
ENCODER = ((1250, 3),)
TORQUE_NOISE_STDS = (0.05, 0.2)
ACTUATOR_KS = (0.5, 0.2, 0.1)
DISTURBANCES = ((0.2, 0.1, 2.0), (0.5, 0.1, 2.0))  # magnitude (torque limits), duration, period (s)
INITIAL_SPREADS = (0.05, 0.2)
ENGINE_FRICTION = (0.005, 0.0005)  # Coulomb torque, viscous torque per rad/s; in torque limits

CATEGORIES = (
    "mismatch",
    "delay",
    "noise",
    "encoder",
    "torque_noise",
    "actuator",
    "disturbance",
    "initial_state",
    "engine",
)

WRAPPERS = {
    "InputDelay": perturbations.InputDelay,
    "ObservationNoise": perturbations.ObservationNoise,
    "EncoderQuantization": perturbations.EncoderQuantization,
    "TorqueNoise": perturbations.TorqueNoise,
    "FirstOrderActuator": perturbations.FirstOrderActuator,
    "DisturbancePulses": perturbations.DisturbancePulses,
    "InitialSpread": perturbations.InitialSpread,
}


@dataclass(frozen=True)
class Perturbation:
    """One perturbed world: ``params`` (absolute plant-parameter overrides), ``engine`` (the
    physics engine and its options, e.g. ``{"plant": "pymunk"}``) and ``wrappers``
    (``(name in WRAPPERS, kwargs)``, applied innermost first)."""

    category: str
    level: str
    params: Mapping[str, Any] = field(default_factory=dict)
    wrappers: tuple[tuple[str, Mapping[str, Any]], ...] = ()
    engine: Mapping[str, Any] = field(default_factory=dict)

    @property
    def name(self) -> str:
        return f"{self.category}/{self.level}"

    def make_env(self, task: TaskSpec | str) -> gym.Env:
        env: gym.Env = FuzzyGymEnv(task, params=dict(self.params), **dict(self.engine))
        for wrapper, kwargs in self.wrappers:
            env = WRAPPERS[wrapper](env, **kwargs)
        return env


def _mismatch(task: TaskSpec) -> list[Perturbation]:
    nominal = task.plant_params().as_dict()
    out = []
    for name, value in nominal.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0:
            continue
        for scale in MISMATCH_SCALES:
            out.append(Perturbation("mismatch", f"{name}x{scale:g}", {name: value * scale}))
    if task.plant == "horizontal-pendulum":
        out += [Perturbation("mismatch", f"J={j:g}", {"J": j}) for j in HPEND_J]
    if task.plant == "vertical-pendulum":
        out += [Perturbation("mismatch", f"inertia={s}", {"inertia_schedule": s}) for s in INERTIA_SCHEDULES]
    return out


def _engines(task: TaskSpec) -> list[Perturbation]:
    if task.plant not in PYMUNK_BUILDS:
        return []
    limit = float(task.torque_limit[0])
    coulomb, viscous = (fraction * limit for fraction in ENGINE_FRICTION)
    friction = {"coulomb_friction": coulomb, "viscous_friction": viscous}
    return [
        Perturbation("engine", "pymunk", engine={"plant": "pymunk"}),
        Perturbation("engine", "pymunk+friction", engine={"plant": "pymunk", **friction}),
    ]


def _wrapped(category: str, level: str, wrapper: str, **kwargs: Any) -> Perturbation:
    return Perturbation(category, level, {}, ((wrapper, kwargs),))


def _all(task: TaskSpec) -> list[Perturbation]:
    out = _mismatch(task)
    out += [_wrapped("delay", f"{d}T", "InputDelay", steps=d) for d in DELAYS]
    out += [_wrapped("noise", f"std={s:g}", "ObservationNoise", std=s) for s in NOISE_STDS]
    out += [
        _wrapped("encoder", f"{c}cpr/{w}", "EncoderQuantization", counts_per_rev=c, velocity_window=w)
        for c, w in ENCODER
    ]
    out += [_wrapped("torque_noise", f"std={s:g}", "TorqueNoise", std=s) for s in TORQUE_NOISE_STDS]
    out += [_wrapped("actuator", f"k={k:g}", "FirstOrderActuator", k=k) for k in ACTUATOR_KS]
    out += [
        _wrapped(
            "disturbance", f"{m:g}x{d:g}s/{p:g}s", "DisturbancePulses", magnitude=m, duration=d, period=p
        )
        for m, d, p in DISTURBANCES
    ]
    out += [_wrapped("initial_state", f"±{s:g}", "InitialSpread", spread=s) for s in INITIAL_SPREADS]
    return out + _engines(task)


# The categories drawn_suite draws from: all but ``engine``, whose pymunk plant runs one copy
# after another in a batched rollout (it stays in the suite: a category a robust study never sees).
DRAWN_CATEGORIES = tuple(name for name in CATEGORIES if name != "engine")


def _drawn_level(task: TaskSpec, category: str, rng: np.random.Generator) -> Perturbation:
    """One world of ``category`` at a level drawn within the span of the suite's levels."""
    wrapped = _wrapped
    if category == "mismatch":
        nominal = task.plant_params().as_dict()
        named = [  # the seeds' cases (hpend J, vpend inertia schedules) as the suite has them
            p for p in _mismatch(task) if not p.level.rsplit("x", 1)[-1][:1].isdigit()
        ]
        scaled = [n for n, v in nominal.items() if not isinstance(v, bool) and isinstance(v, float) and v > 0]
        pick = int(rng.integers(len(scaled) + len(named)))
        if pick >= len(scaled):
            return named[pick - len(scaled)]
        name, scale = scaled[pick], float(rng.uniform(*MISMATCH_SCALES))
        return Perturbation("mismatch", f"{name}x{scale:.3f}", {name: nominal[name] * scale})
    if category == "delay":
        steps = int(rng.integers(min(DELAYS), max(DELAYS) + 1))
        return wrapped("delay", f"{steps}T", "InputDelay", steps=steps)
    if category == "noise":
        low, high = min(NOISE_STDS), max(NOISE_STDS)
        std = float(np.exp(rng.uniform(np.log(low), np.log(high))))
        return wrapped("noise", f"std={std:.4f}", "ObservationNoise", std=std)
    if category == "encoder":
        counts, window = ENCODER[0]
        counts = int(rng.integers(counts, 2 * counts + 1))  # at least the suite's 1250 counts
        window = int(rng.integers(2, window + 2))
        return wrapped(
            "encoder",
            f"{counts}cpr/{window}",
            "EncoderQuantization",
            counts_per_rev=counts,
            velocity_window=window,
        )
    if category == "torque_noise":
        std = float(rng.uniform(min(TORQUE_NOISE_STDS), max(TORQUE_NOISE_STDS)))
        return wrapped("torque_noise", f"std={std:.3f}", "TorqueNoise", std=std)
    if category == "actuator":
        k = float(rng.uniform(min(ACTUATOR_KS), max(ACTUATOR_KS)))
        return wrapped("actuator", f"k={k:.3f}", "FirstOrderActuator", k=k)
    if category == "disturbance":
        (low, duration, period), (high, _, _) = DISTURBANCES
        m = float(rng.uniform(low, high))
        return wrapped(
            "disturbance",
            f"{m:.3f}x{duration:g}s/{period:g}s",
            "DisturbancePulses",
            magnitude=m,
            duration=duration,
            period=period,
        )
    if category == "initial_state":
        spread = float(rng.uniform(min(INITIAL_SPREADS), max(INITIAL_SPREADS)))
        return wrapped("initial_state", f"±{spread:.3f}", "InitialSpread", spread=spread)
    raise ValueError(f"category {category!r} is not drawn; choose from {list(DRAWN_CATEGORIES)}")


def _end_level(task: TaskSpec, category: str, rng: np.random.Generator) -> Perturbation:
    """One world of ``category`` at an end of the span :func:`_drawn_level` draws from: the
    suite's own first or last level of it (each category lists its levels from one end of its
    span to the other), any of the suite's mismatch worlds, or encoder 1250 or 2500 counts with
    a 2 or 4 sample window (the drawn span's corners; the suite has 1250 with 3)."""
    if category not in DRAWN_CATEGORIES:
        raise ValueError(f"category {category!r} is not drawn; choose from {list(DRAWN_CATEGORIES)}")
    if category == "encoder":
        counts, window = ENCODER[0]
        choices = [
            _wrapped("encoder", f"{c}cpr/{w}", "EncoderQuantization", counts_per_rev=c, velocity_window=w)
            for c in (counts, 2 * counts)
            for w in (2, window + 1)
        ]
    else:
        levels = [p for p in _all(task) if p.category == category]
        # the low end first (the actuator lists k from 0.5 down), as the stored studies drew them
        choices = levels if category == "mismatch" else sorted((levels[0], levels[-1]), key=_first_value)
    return choices[int(rng.integers(len(choices)))]


def _first_value(world: Perturbation) -> float:
    """The first argument of the world's one wrapper: its level (a delay, a std, k, a magnitude)."""
    return float(next(iter(world.wrappers[0][1].values())))


def drawn_suite(task: TaskSpec | str, n: int, seed: int, ends: float = 0.0) -> list[Perturbation]:
    """``n`` worlds of the suite's kinds at drawn levels (a robust study's worlds, and other
    draws for a check on worlds a study never saw): category ``k % 8`` of
    :data:`DRAWN_CATEGORIES` for world ``k`` (16 worlds are two a category), each at a level
    drawn within the span of the suite's levels of it: mismatch one plant parameter x U(0.75,
    1.25) or one of the seeds' cases, delay 1-10 periods, noise log-uniform 0.001-0.05, encoder
    1250-2500 counts/rev with a 2-4 sample velocity window, torque noise 0.05-0.2, actuator k
    0.1-0.5, disturbance 0.2-0.5 torque limits, initial spread 0.05-0.2.

    ``ends`` (in [0, 1]) is the chance that a world sits at an end of its span instead
    (:func:`_end_level`: the suite's extreme levels, any of its mismatch worlds, where a level
    drawn inside the span seldom goes: e.g. one Pendubot inertia at x0.75). Which worlds do is
    drawn from a stream of its own, so ``ends = 0`` gives the worlds it gave before it existed."""
    task = get_task(task) if isinstance(task, str) else task
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n = {n!r} must be an integer >= 1")
    if isinstance(ends, bool) or not isinstance(ends, (int, float)) or not 0.0 <= ends <= 1.0:
        raise ValueError(f"ends = {ends!r} must be a share in [0, 1]")
    rng, at_ends = np.random.default_rng([seed, 2027]), np.random.default_rng([seed, 2028])
    worlds = []
    for k in range(n):
        category = DRAWN_CATEGORIES[k % len(DRAWN_CATEGORIES)]
        end = ends > 0 and at_ends.random() < ends
        worlds.append(_end_level(task, category, at_ends) if end else _drawn_level(task, category, rng))
    return worlds


def suite(
    task: TaskSpec | str,
    categories: Iterable[str] | None = None,
    levels: Mapping[str, Sequence[str]] | None = None,
) -> list[Perturbation]:
    """The suite for ``task``; ``categories`` keeps only those, ``levels`` maps a category to
    the level labels to keep (categories it does not name keep all theirs)."""
    task = get_task(task) if isinstance(task, str) else task
    chosen = list(CATEGORIES) if categories is None else list(categories)
    for name in chosen:
        if name not in CATEGORIES:
            raise ValueError(f"unknown robustness category {name!r}; choose from {list(CATEGORIES)}")
    everything = [p for p in _all(task) if p.category in chosen]
    for name, wanted in (levels or {}).items():
        if name not in CATEGORIES:
            raise ValueError(f"unknown robustness category {name!r}; choose from {list(CATEGORIES)}")
        if isinstance(wanted, str):
            wanted = [wanted]
        known = [p.level for p in everything if p.category == name]
        for level in wanted:
            if level not in known:
                raise ValueError(f"unknown level {level!r} of {name!r} for {task.name}; choose from {known}")
        everything = [p for p in everything if p.category != name or p.level in wanted]
    return everything


def _outcome(result: Any) -> tuple[str, bool]:
    if isinstance(result, Mapping):
        category = result.get("category")
        success = result.get("success", result.get("is_success"))
    elif isinstance(result, Sequence) and not isinstance(result, str) and len(result) == 2:
        category, success = result
    else:
        category = getattr(result, "category", None)
        success = getattr(result, "success", None)
    if isinstance(category, Perturbation):
        category = category.category
    if not isinstance(category, str) or success is None:
        raise ValueError(
            f"result {result!r} must give a category and a success ((category, success), a mapping"
            " with 'category' and 'success', or an object with those attributes)"
        )
    if isinstance(success, float) and math.isnan(success):
        raise ValueError(f"result {result!r} has a NaN success")
    return category, bool(success)


def robustness_score(results: Iterable[Any]) -> dict[str, Any]:
    """``{"categories": {category: fraction of successful runs}, "overall": their mean}``.

    Each result is ``(category or Perturbation, success)``, a mapping with ``category`` and
    ``success`` (or ``is_success``), or an object with those attributes. Every category counts
    once in the mean, however many runs it has.
    """
    counts: dict[str, list[int]] = {}
    for result in results:
        category, success = _outcome(result)
        tally = counts.setdefault(category, [0, 0])
        tally[0] += int(success)
        tally[1] += 1
    if not counts:
        raise ValueError("results is empty: no runs to score")
    per_category = {name: won / total for name, (won, total) in counts.items()}
    return {"categories": per_category, "overall": sum(per_category.values()) / len(per_category)}
