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
  without friction (``pymunk``) and with joint friction at two levels: ``pymunk+friction``, the
  friction RealAIGym identified on its Pendubot (design C.1, ``IDENTIFIED`` in
  :mod:`fuzzygym.envs.plants.realaigym_pendubot`: ``cf = (0.16, 0.12)`` N m, ``b = 0.001``
  N m s on both joints) scaled to each plant, and ``pymunk+friction/10``, a tenth of it. pymunk's
  Coulomb friction sticks below its torque (:mod:`fuzzygym.envs.pymunk_plants.simulator`);
  RealAIGym's ``cf`` is the coefficient of its smooth law ``cf atan(100 q')``, taken here as the
  Coulomb torque. The scaling keeps each joint's friction at RealAIGym's fraction of the torque
  that loads the joint, a ratio that is the same in the seed-002 Pendubot's volts as in N m: on
  an actuated joint the fraction of the torque limit (the boards' 6 N m: Coulomb 2.67 %,
  viscous 0.0167 % per rad/s, :data:`ENGINE_FRICTION`), on a passive joint the fraction of the
  gravity torque of the link it carries (``m2 g r2`` = 1.569 N m: Coulomb 7.65 %, viscous
  0.064 % per rad/s, :data:`ENGINE_PASSIVE_FRICTION`). So at ``pymunk+friction`` the seed-002
  Pendubot has 0.265 V on the shoulder and 0.0473 V on the elbow (``theta5 g`` = 0.618 V), the
  horizontal pendulum 4 in-oz, the vertical one 0.533 N m (:func:`engine_friction`).

  What it measures (one episode each at seed 0, as the protocol runs them): at RealAIGym's level
  no shipped row holds any Pendubot task, and that is the physics, not the engine. The same
  controllers fail the same way on the analytic equations carrying RealAIGym's smooth law of the
  same size (:data:`fuzzygym.envs.plants.pendubot.FRICTION_PLANT`), and RealAIGym's own
  ``energy-lqr`` and ``sac-lqr`` fail on its plant with its identified friction: the elbow's
  friction lets link 2 rest tilted by up to ``asin(cf2 / (theta5 g))``, and a balancing law
  without friction compensation comes to rest in that band far from the top (the LQR's static
  equilibrium there puts ``q1`` 16.4 times the tilt off, inside the goal's 0.1 rad only for an
  elbow Coulomb torque below 0.0038 V, 0.6 % of ``theta5 g``; it holds 0.003 V and fails
  0.01 V). Seed 002's remedy, the dither (``pendubot-fuzzy``'s ``dither_*``, off in every
  shipped set), keeps the paper set within 0.06 rad of the top at RealAIGym's level (2 V at
  50 rad/s: ISE 0.039 against 4.7), but its own swing, up to 2.7 rad/s, is outside the goal's
  1 rad/s. A tenth separates the rows: on ``pendubot-balance`` ``pendubot-fuzzy`` (paper and
  tuned) holds and ``lqr`` and ``ppo`` fail, on ``pendubot-track`` both ``pendubot-ts`` sets
  hold, on ``pendubot-swingup`` every row fails (with the smooth law instead, the tuned
  ``pendubot-fuzzy`` and the paper ``pendubot-ts`` fail a tenth too). On the pendulums
  RealAIGym's level tells the rows apart (``hpend-step``: ``adaptive``, ``fpd-capture`` paper
  and ``ppo`` hold, ``fpd``, ``pd`` and ``fpd-capture`` tuned fail; on the vertical pendulum
  only ``fpd-capture`` tuned on ``vpend-gerber`` loses its success).
  ``tests/test_robustness_engine.py`` keeps these cases. Until this change the category had one
  friction level, Coulomb 0.5 % and viscous 0.05 % of the torque limit on every joint:
  RealAIGym's level on the Pendubot's elbow (8 % of ``theta5 g``), which every Pendubot row
  failed, and about a fifth of it on the actuated joints.
  Only tasks whose plant has a pymunk build (the pendulums and the Pendubot) have this category.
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
from fuzzygym.envs.plants.realaigym_pendubot import IDENTIFIED
from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS, get_build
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
# The engine category's friction: RealAIGym's identified friction of design C.1 (the v2 board's
# plant) as fractions of the torque that loads each joint (module docstring), at each level's scale.
_C1 = IDENTIFIED["C.1"]
_REALAIGYM_LIMIT = 6.0  # N m: the boards' torque limit (the realaigym-pendubot task's)
_REALAIGYM_ELBOW_GRAVITY = _C1["m2"] * _C1["g"] * _C1["r2"]  # N m: link 2's gravity torque
# (Coulomb torque, viscous torque per rad/s) of an actuated joint, in torque limits
ENGINE_FRICTION = (_C1["cf1"] / _REALAIGYM_LIMIT, _C1["b1"] / _REALAIGYM_LIMIT)
# ... of a passive joint, in gravity torques of the link it carries
ENGINE_PASSIVE_FRICTION = (_C1["cf2"] / _REALAIGYM_ELBOW_GRAVITY, _C1["b2"] / _REALAIGYM_ELBOW_GRAVITY)
ENGINE_FRICTION_LEVELS = (("pymunk+friction/10", 0.1), ("pymunk+friction", 1.0))  # level, scale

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


def engine_friction(task: TaskSpec | str, scale: float = 1.0) -> dict[str, tuple[float, ...]]:
    """The pymunk engine's ``coulomb_friction`` and ``viscous_friction`` (per joint, the plant's
    torque unit) of the engine category at ``scale`` times RealAIGym's identified friction: an
    actuated joint's as :data:`ENGINE_FRICTION` of the torque limit, a passive joint's as
    :data:`ENGINE_PASSIVE_FRICTION` of the gravity torque of the link it carries (mass times the
    distance of its centre of mass from the joint times g, of the pymunk build's bodies: ``theta5
    g`` on the Pendubot). ``ValueError`` for a plant with no pymunk build, or a passive joint
    that carries more than the last link."""
    task = get_task(task) if isinstance(task, str) else task
    build = get_build(task.plant)
    params = task.plant_params().to_array()
    links, gravity = build.links(params), math.hypot(*build.gravity(params))
    actuated = task.plant_model.actuated
    coulomb, viscous = [], []
    for joint in range(len(links)):
        if joint in actuated:
            reference, (c, b) = float(task.torque_limit[actuated.index(joint)]), ENGINE_FRICTION
        elif joint == len(links) - 1:
            link = links[joint]
            reference = link.mass * math.hypot(*link.centre_of_mass) * gravity
            c, b = ENGINE_PASSIVE_FRICTION
        else:
            raise ValueError(f"{task.plant}: joint {joint} is passive and carries more than one link")
        coulomb.append(scale * c * reference)
        viscous.append(scale * b * reference)
    return {"coulomb_friction": tuple(coulomb), "viscous_friction": tuple(viscous)}


def _engines(task: TaskSpec) -> list[Perturbation]:
    if task.plant not in PYMUNK_BUILDS:
        return []
    return [Perturbation("engine", "pymunk", engine={"plant": "pymunk"})] + [
        Perturbation("engine", level, engine={"plant": "pymunk", **engine_friction(task, scale)})
        for level, scale in ENGINE_FRICTION_LEVELS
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


# The worlds of the choice among candidates (robust fuzzy trials, a training's checkpoints): a
# draw neither a robust study (seed 0) nor the leaderboard's check on unseen worlds uses.
VALIDATION_SEED = 7
VALIDATION_WORLDS = 256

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
