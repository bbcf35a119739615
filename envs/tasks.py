"""The task registry: every benchmark task as a named configuration (BENCHMARK.md).

This is the only module that knows a specific task. A task fixes the plant and its parameters,
the initial state (a nominal point and a uniform spread around it), the reference, the horizon,
the control period, the actuator limit, the reward weights, the goal region that decides
success, and the bounds past which a simulation counts as diverged. Adding a task is adding an
entry to :data:`TASKS`; the Gymnasium id, its documentation and its batched version follow.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from fuzzygym.envs import checks
from fuzzygym.envs.plants import Plant, PlantParams, get_plant
from fuzzygym.envs.pymunk_plants import get_build

PI = math.pi

# The physics engines a task can run on (``configure(task, plant=...)``): the plant's analytic
# ``derivative`` under RK4, or its rigid-body build in pymunk (:mod:`fuzzygym.envs.pymunk_plants`).
ENGINES = ("analytic", "pymunk")

# Caps on the sizes a task may ask for (each far beyond any benchmark; past them a run would
# not end, or the counts would overflow the compiled kernels' 64-bit integers).
MAX_EPISODE_STEPS = 10**9  # control periods per episode (horizon / control_period)
MAX_SUBSTEPS = 10**6  # RK4 substeps (or pymunk engine substeps) per control period
# How close horizon / control_period must be to a whole number (relative): 10 s at 5 ms is
# 2000.0000000000002 periods in floating point, which is 2000.
PERIODS_TOLERANCE = 1e-9

# The peer benchmarks' boards a task can declare in ``peer_scores``: each is one published
# board whose score the leaderboard computes for the task's episodes (RealAIGym's Pendubot
# simulation boards: ``realaigym-v1`` scores ``score_v1`` on design A.0, ``realaigym-v2``
# ``score_v2`` on design C.1; :mod:`fuzzygym.evaluation.realaigym`).
PEER_SCORES = ("realaigym-v1", "realaigym-v2")

# What changed between a task's id versions (every task's docstring shows it).
VERSION_HISTORY = """\
- v1: the reward is bounded and positive (closeness to the reference: a bell as wide as the
  goal tolerance and a slope out to the region's bound, minus the action cost), so that RL
  learns it and ending early never pays; the success bonus pays only while the goal has been
  held for `hold_time`, never for passing through it; balance and tracking tasks end when the
  Pendubot leaves a region about the upright, step tasks when a link runs away more than pi
  from its reference (`info["left_region"]`; regions no successful controller on the board
  leaves, on the nominal plant or in the robustness suite). Plant, start, reference, horizon,
  goal and success are as in v0; the leaderboard scores an episode that ends early as a
  failure, its last error held to the horizon, so no row gets easier.
- v0: reward `-(sum w_p e^2 + sum w_v de^2 + sum w_a a^2) dt`, plus the bonus on every step in
  the goal region; episodes ended only on divergence or at the horizon."""


@dataclass(frozen=True)
class Reference:
    """Joint-position reference ``offset + amplitude * sin(2 pi frequency t + phase)`` (rad).

    A step task has ``amplitude = 0``; its velocity reference is then zero.
    """

    offset: tuple[float, ...]
    amplitude: tuple[float, ...] | None = None
    frequency: float = 0.0
    phase: tuple[float, ...] | None = None

    def arrays(self) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
        """``(offset, amplitude, omega, phase)`` as the simulator consumes them."""
        n = len(self.offset)
        amplitude = self.amplitude if self.amplitude is not None else (0.0,) * n
        phase = self.phase if self.phase is not None else (0.0,) * n
        return (
            np.asarray(self.offset, dtype=np.float64),
            np.asarray(amplitude, dtype=np.float64),
            2.0 * PI * self.frequency,
            np.asarray(phase, dtype=np.float64),
        )

    def __str__(self) -> str:
        offset, amplitude, _omega, _ = self.arrays()
        if not amplitude.any():
            return f"constant {offset.tolist()} rad"
        return (
            f"{offset.tolist()} + {amplitude.tolist()} sin(2 pi {self.frequency:g} t"
            f" + {list(self.phase or (0.0,) * len(offset))}) rad"
        )

    def at(self, t: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Reference positions and velocities at time(s) ``t``; shapes ``(..., n_dof)``."""
        offset, amplitude, omega, phase = self.arrays()
        arg = omega * np.asarray(t, dtype=np.float64)[..., None] + phase
        return offset + amplitude * np.sin(arg), amplitude * omega * np.cos(arg)


# The extra figures a task's leaderboard section can show (drawn by scripts/leaderboard.py with
# fuzzygym.leaderboard.plots): an fpd-style controller's (QE, QCEA) phase portrait over its rule
# grid, and its rule base's control surface QI(QE, QCEA).
FIGURE_KINDS = ("phase-portrait", "control-surface")


@dataclass(frozen=True)
class TaskFigure:
    """An extra figure of a task's leaderboard section: ``kind`` (one of :data:`FIGURE_KINDS`)
    of controller ``controller`` with its paper set (seed 0's episode), titled
    ``"<task>: <caption>"`` and saved as ``<controller>-<kind>.png``."""

    kind: str
    controller: str
    caption: str


@dataclass(frozen=True)
class TaskSpec:
    """One benchmark task. Angles in radians, times in seconds, torques in the plant's unit.

    Attributes:
        name: short name (``hpend-step``); ``env_id`` is its Gymnasium id.
        description: what the task is and where it comes from.
        plant: plant registry name; ``params`` overrides its nominal parameters.
        initial_state: nominal start ``(positions, velocities)``; ``initial_spread`` half-widths
            of the uniform distribution around it that ``reset`` draws from.
        reference: the joint-position reference.
        horizon, control_period, substeps: episode length, torque sample period, RK4 steps per
            control period.
        torque_limit: per actuated joint; the action ``[-1, 1]`` maps onto ``[-limit, limit]``.
        wrap: per joint, whether the error to the reference is taken modulo 2 pi (revolute
            joints that may turn over, as in swing-up).
        position_weight, action_weight: reward weights of each joint's closeness to its
            reference (normalised to sum 1) and of the squared normalised action (see
            :data:`REWARD`).
        goal_position_tolerance, goal_velocity_tolerance, hold_time: the goal region, and how
            long an episode must end inside it to count as a success.
        success_bonus: reward per second while the goal region has been held for ``hold_time``
            (never for passing through it).
        termination_error: per joint, the region ``|e_j| <= termination_error_j`` (rad; ``e`` the
            error as the reward takes it) that the episode ends outside, with
            ``info["left_region"]`` (``None``: no region); it must contain the goal region.
        divergence_penalty: the reward of the step on which the simulation diverges (negated),
            so that ending an episode by blowing up never pays.
        position_bound, velocity_bound: beyond these (or on a non-finite state) the simulation has
            diverged and the episode terminates; they also bound the observation space.
        tuning_metric: the metric a tuner minimises by default.
        peer_scores: the peer benchmarks' boards the leaderboard also scores the task on (names
            in :data:`PEER_SCORES`), each on its own plant: declare only a board whose plant is
            the task's.
        engine: ``"analytic"`` (RK4 on the plant's equations; ``substeps`` RK4 steps per control
            period) or ``"pymunk"`` (the plant's rigid-body build, :mod:`fuzzygym.envs.pymunk_plants`);
            set through ``configure(task, plant=...)`` / ``gymnasium.make(id, plant=...)``.
        viscous_friction, coulomb_friction: pymunk engine only; per joint, the viscous
            coefficient (torque per rad/s) and the Coulomb torque (torque unit) of each joint.
        engine_substeps: pymunk engine only; engine steps per control period (``None``: the
            build's default, :attr:`pymunk_substeps`).
        figures: the extra figures the task's leaderboard section shows (:class:`TaskFigure`).
        board_note: a paragraph the leaderboard page adds about the task's scores (Markdown).
        reward_note: a sentence the Rewards section adds about this task's reward.
        version_note: this task's own entries of the Version History (Markdown list items, newest
            first), shown above the entries every task shares (:data:`VERSION_HISTORY`).
    """

    name: str
    env_id: str
    description: str
    plant: str
    initial_state: tuple[float, ...]
    reference: Reference
    horizon: float
    control_period: float
    torque_limit: tuple[float, ...]
    goal_position_tolerance: tuple[float, ...]
    goal_velocity_tolerance: tuple[float, ...]
    hold_time: float
    position_bound: tuple[float, ...]
    velocity_bound: tuple[float, ...]
    params: Mapping[str, Any] = field(default_factory=dict)
    initial_spread: tuple[float, ...] | None = None
    substeps: int = 1
    wrap: tuple[bool, ...] | None = None
    position_weight: tuple[float, ...] | None = None
    action_weight: tuple[float, ...] | None = None
    success_bonus: float = 0.0
    termination_error: tuple[float, ...] | None = None
    divergence_penalty: float = 100.0
    tuning_metric: str = "itae"
    peer_scores: tuple[str, ...] = ()
    source: str = ""
    engine: str = "analytic"
    viscous_friction: tuple[float, ...] | None = None
    coulomb_friction: tuple[float, ...] | None = None
    engine_substeps: int | None = None
    figures: tuple[TaskFigure, ...] = ()
    board_note: str = ""
    reward_note: str = ""
    version_note: str = ""

    # --- derived ---------------------------------------------------------------------------

    @property
    def plant_model(self) -> Plant:
        return get_plant(self.plant)

    @property
    def n_dof(self) -> int:
        return self.plant_model.n_dof

    @property
    def horizon_steps(self) -> int:
        return round(self.horizon / self.control_period)

    @property
    def pymunk_substeps(self) -> int:
        """Engine steps per control period on the pymunk engine (the build's default unless
        ``engine_substeps`` says)."""
        return self.engine_substeps or get_build(self.plant).default_substeps

    def plant_params(self, overrides: Mapping[str, Any] | None = None) -> PlantParams:
        return self.plant_model.params({**self.params, **(overrides or {})})

    def per_joint(self, value: tuple | None, default: float) -> np.ndarray:
        return np.asarray(value if value is not None else (default,) * self.n_dof, dtype=np.float64)

    def observation_names(self) -> tuple[str, ...]:
        joints = self.plant_model.joint_names
        return (
            self.plant_model.state_names
            + tuple(f"{j}_ref" for j in joints)
            + tuple(f"d{j}_ref" for j in joints)
        )

    def replace(self, **changes: Any) -> TaskSpec:
        """A copy with ``changes`` applied (validated; used for keyword overrides)."""
        task = dataclasses.replace(self, **changes)
        task.validate()
        return task

    def validate(self) -> None:
        """Raise ``ValueError`` naming the first setting that is outside its meaning."""
        self._validate_times()
        self._validate_periods()
        self._validate_annotations()
        why = "RK4 substeps per control period"
        checks.integer("substeps", self.substeps, 1, MAX_SUBSTEPS, why)
        if not self.control_period / self.substeps > 0:
            raise ValueError(
                f"control_period / substeps = {self.control_period!r} / {self.substeps} underflows to"
                " a zero RK4 step; use a longer control_period or fewer substeps"
            )
        self._validate_per_joint()
        self._validate_reward()
        if np.any(np.asarray(self.torque_limit) <= 0) or not np.all(
            np.isfinite(np.asarray(self.torque_limit))
        ):
            raise ValueError(f"torque_limit = {self.torque_limit!r} must be finite and > 0")
        self._validate_start()
        plant = self.plant_model
        if len(self.reference.offset) != plant.n_dof:
            raise ValueError(
                f"reference has {len(self.reference.offset)} joints; {plant.name} has {plant.n_dof}"
            )
        self.plant_params()
        self._validate_engine()

    def _validate_times(self) -> None:
        for name in ("horizon", "control_period", "hold_time"):
            value = getattr(self, name)
            if not checks.is_real(value):
                raise ValueError(f"{name} = {value!r} must be a number of seconds")
            if not math.isfinite(value) or value < 0 or (value == 0 and name != "hold_time"):
                raise ValueError(f"{name} = {value!r} must be a finite number of seconds > 0")
        if self.control_period > self.horizon:
            raise ValueError(
                f"control_period = {self.control_period} is longer than horizon = {self.horizon}"
            )

    def _validate_annotations(self) -> None:
        """The registry's data for the reports: figures, notes, peer scores."""
        for figure in self.figures:
            if not isinstance(figure, TaskFigure) or figure.kind not in FIGURE_KINDS or not figure.caption:
                raise ValueError(
                    f"figures: {figure!r} must be a TaskFigure of a kind in {FIGURE_KINDS} with a caption"
                )
        for name in ("board_note", "reward_note", "version_note"):
            if not isinstance(getattr(self, name), str):
                raise ValueError(f"{name} = {getattr(self, name)!r} must be a string")
        if not isinstance(self.peer_scores, tuple) or not set(self.peer_scores) <= set(PEER_SCORES):
            raise ValueError(f"peer_scores = {self.peer_scores!r} must be a tuple of names in {PEER_SCORES}")

    def _validate_per_joint(self) -> None:
        """Each per-state, per-actuator and per-joint setting has one entry each, finite or
        non-negative as it means."""
        plant = self.plant_model
        lengths = {
            "initial_state": plant.n_state,
            "initial_spread": plant.n_state,
            "torque_limit": plant.n_actuated,
            "action_weight": plant.n_actuated,
            "goal_position_tolerance": plant.n_dof,
            "goal_velocity_tolerance": plant.n_dof,
            "position_bound": plant.n_dof,
            "velocity_bound": plant.n_dof,
            "wrap": plant.n_dof,
            "position_weight": plant.n_dof,
            "termination_error": plant.n_dof,
        }
        for name, length in lengths.items():
            value = getattr(self, name)
            if value is None:
                continue
            array = np.asarray(value, dtype=np.float64) if not isinstance(value, str) else None
            if array is None or array.shape != (length,):
                raise ValueError(f"{name} = {value!r} must have {length} entries for plant {plant.name}")
            if name in ("initial_state", "initial_spread") and not np.all(np.isfinite(array)):
                raise ValueError(f"{name} = {value!r} must be finite")
            if (
                name != "initial_state"
                and name != "wrap"
                and (not np.all(np.isfinite(array) | (array == np.inf)) or np.any(array < 0))
            ):
                raise ValueError(f"{name} = {value!r} must be non-negative")

    def _validate_reward(self) -> None:
        """The reward needs a positive sum of position weights; a termination region must hold
        the goal region (an episode that ends when it reaches the goal could never succeed)."""
        weights = self.per_joint(self.position_weight, 1.0)
        if not (np.all(np.isfinite(weights)) and weights.sum() > 0):
            raise ValueError(f"position_weight = {self.position_weight!r} must be finite with a positive sum")
        if self.termination_error is None:
            return
        region = np.asarray(self.termination_error, dtype=np.float64)
        goal = np.asarray(self.goal_position_tolerance, dtype=np.float64)
        for j in np.flatnonzero(~(region > goal)):
            raise ValueError(
                f"termination_error = {self.termination_error!r}: joint {j + 1}'s region"
                f" {float(region[j])!r} must be wider than its goal_position_tolerance {float(goal[j])!r}"
            )

    def _validate_periods(self) -> None:
        """The horizon must be a whole number of control periods (at most ``MAX_EPISODE_STEPS``):
        an episode is truncated after whole periods, so any other horizon would be rounded."""
        periods = self.horizon / self.control_period
        if not periods <= MAX_EPISODE_STEPS:
            raise ValueError(
                f"horizon = {self.horizon!r} at control_period = {self.control_period!r} is"
                f" {periods:.4g} control periods; the cap is {MAX_EPISODE_STEPS:,} per episode"
            )
        steps = round(periods)
        if abs(periods - steps) > PERIODS_TOLERANCE * max(steps, 1):
            lower, upper = max(1, math.floor(periods)), math.ceil(periods)
            raise ValueError(
                f"horizon = {self.horizon!r} is {periods:.12g} control periods of {self.control_period!r} s,"
                f" not a whole number; use horizon = {lower * self.control_period:.12g}"
                f" or {upper * self.control_period:.12g} ({lower} or {upper} steps)"
            )

    def _validate_start(self) -> None:
        """Every start ``reset`` can draw (``initial_state ± initial_spread``) lies inside the
        observation's bounds ``position_bound`` and ``velocity_bound`` (beyond them the
        observation would be clipped, misreporting the state, and the episode diverged)."""
        names = self.plant_model.state_names
        bound = np.concatenate([self.position_bound, self.velocity_bound]).astype(np.float64)
        start = np.asarray(self.initial_state, dtype=np.float64)
        reach = np.abs(start) + np.asarray(self.initial_spread or (0.0,) * len(names), dtype=np.float64)
        for j in np.flatnonzero(~(reach <= bound)):
            kind = "position_bound" if j < len(self.position_bound) else "velocity_bound"
            spread = f" ± initial_spread {self.initial_spread[j]!r}" if self.initial_spread else ""
            raise ValueError(
                f"initial_state {names[j]} = {float(start[j])!r}{spread} reaches {float(reach[j])!r},"
                f" outside the {kind} |{names[j]}| <= {float(bound[j])!r} of {self.name}"
                " (the observation's bound)"
            )

    def _validate_engine(self) -> None:
        if self.engine not in ENGINES:
            raise ValueError(f"plant = {self.engine!r} is not an engine; choose one of {list(ENGINES)}")
        pymunk_options = ("viscous_friction", "coulomb_friction", "engine_substeps")
        if self.engine == "analytic":
            given = [name for name in pymunk_options if getattr(self, name) is not None]
            if given:
                raise ValueError(
                    f"{given} need the pymunk engine (plant='pymunk'); the analytic {self.plant} has"
                    " no joint friction or engine substeps"
                )
            return
        get_build(self.plant)  # ValueError naming a plant that has no pymunk build
        n_dof = self.plant_model.n_dof
        for name in ("viscous_friction", "coulomb_friction"):
            value = getattr(self, name)
            if value is None:
                continue
            array = np.asarray(value, dtype=np.float64)
            if array.shape != (n_dof,):
                raise ValueError(f"{name} = {value!r} must have {n_dof} entries (one per joint)")
            if not np.all(np.isfinite(array)) or np.any(array < 0):
                raise ValueError(f"{name} = {value!r} must be finite and >= 0")
        if self.engine_substeps is not None:
            checks.integer(
                "engine_substeps", self.engine_substeps, 1, MAX_SUBSTEPS, "pymunk steps per control period"
            )
        if not self.control_period / self.pymunk_substeps > 0:
            raise ValueError(
                f"control_period / engine_substeps = {self.control_period!r} / {self.pymunk_substeps}"
                " underflows to a zero engine step; use a longer control_period or fewer engine_substeps"
            )
        # The build may refuse parameters it cannot reproduce (e.g. a non-physical Pendubot).
        get_build(self.plant).links(self.plant_params().to_array())

    def version_history(self) -> str:
        """The Version History of this task's id: its own entries, then every task's."""
        return f"{self.version_note}\n{VERSION_HISTORY}" if self.version_note else VERSION_HISTORY

    def reward_weights(self) -> np.ndarray:
        """The reward's weight per joint: the position weights normalised to sum 1."""
        weights = self.per_joint(self.position_weight, 1.0)
        return weights / weights.sum()

    def reward_reach(self) -> np.ndarray:
        """``E_j`` (rad) of the reward's slope: the region's bound where finite, else pi."""
        region = self.per_joint(self.termination_error, np.inf)
        return np.where(np.isfinite(region), region, PI)


def _task(**kwargs: Any) -> TaskSpec:
    task = TaskSpec(**kwargs)
    task.validate()
    return task


TASKS: dict[str, TaskSpec] = {
    task.name: task
    for task in (
        _task(
            name="hpend-step",
            env_id="fuzzygym/HorizontalPendulumStep-v1",
            description="Unit step of the horizontal pendulum (no gravity), torque in in-oz.",
            source="seed 000 §4.1 (Figs. 4.5-4.12)",
            plant="horizontal-pendulum",
            figures=(
                TaskFigure("phase-portrait", "fpd", "fpd phase portrait QE vs QCEA (seed 000 Fig. 4.8)"),
                TaskFigure("control-surface", "fpd", "fpd control surface QI(QE, QCEA) (seed 000 Fig. 4.6)"),
            ),
            initial_state=(0.0, 0.0),
            reference=Reference(offset=(1.0,)),
            horizon=12.0,
            control_period=0.05,
            torque_limit=(150.0,),
            position_weight=(1.0,),
            action_weight=(0.01,),
            goal_position_tolerance=(0.02,),
            goal_velocity_tolerance=(0.1,),
            hold_time=1.2,
            termination_error=(PI,),
            position_bound=(100.0,),
            velocity_bound=(500.0,),
        ),
        _task(
            name="vpend-step",
            env_id="fuzzygym/VerticalPendulumStep-v1",
            description="Step of the vertical pendulum from hanging at rest to 1 rad, against gravity.",
            source="seed 000 §4.2 (Figs. 4.13-4.16)",
            plant="vertical-pendulum",
            initial_state=(0.0, 0.0),
            reference=Reference(offset=(1.0,)),
            horizon=12.0,
            control_period=0.01,
            torque_limit=(20.0,),
            position_weight=(1.0,),
            action_weight=(0.01,),
            goal_position_tolerance=(0.02,),
            goal_velocity_tolerance=(0.1,),
            hold_time=1.2,
            termination_error=(PI,),
            position_bound=(100.0,),
            velocity_bound=(200.0,),
        ),
        _task(
            name="vpend-gerber",
            env_id="fuzzygym/VerticalPendulumGerber-v1",
            description=(
                "Step of the vertical pendulum to 1.0 rad from the atypical start (2.0 rad, -1.0 rad/s);"
                " params={'inertia_schedule': 'switch' | 'oscillate' | 'angle'} gives seed 001 Fig. 18."
            ),
            source="seed 001 ch. III (Figs. 12-19)",
            plant="vertical-pendulum",
            initial_state=(2.0, -1.0),
            reference=Reference(offset=(1.0,)),
            horizon=10.0,
            control_period=0.01,
            torque_limit=(20.0,),
            position_weight=(1.0,),
            action_weight=(0.01,),
            goal_position_tolerance=(0.02,),
            goal_velocity_tolerance=(0.1,),
            hold_time=1.0,
            termination_error=(PI,),
            position_bound=(100.0,),
            velocity_bound=(200.0,),
        ),
        _task(
            name="dr106-step",
            env_id="fuzzygym/DR106Step-v1",
            description="Steps of the DR-106 three-link arm from rest at 0 to (1, 1, -1) rad.",
            source="seed 000 ch. 5 and appendix 8.1; seed 001 ch. IV",
            plant="dr106",
            initial_state=(0.0,) * 6,
            reference=Reference(offset=(1.0, 1.0, -1.0)),
            horizon=10.0,
            control_period=0.01,
            torque_limit=(500.0, 500.0, 150.0),
            position_weight=(1.0, 1.0, 1.0),
            action_weight=(0.01, 0.01, 0.01),
            goal_position_tolerance=(0.05, 0.05, 0.05),
            goal_velocity_tolerance=(0.2, 0.2, 0.2),
            hold_time=1.0,
            termination_error=(PI, PI, PI),
            position_bound=(100.0, 100.0, 100.0),
            velocity_bound=(200.0, 200.0, 200.0),
        ),
        _task(
            name="pendubot-swingup",
            env_id="fuzzygym/PendubotSwingup-v1",
            description="Swing the Pendubot up from hanging at rest and hold it upright; torque in volts.",
            source="seed 002 ch. 4, 5, 7",
            plant="pendubot",
            initial_state=(-PI / 2, 0.0, 0.0, 0.0),
            reference=Reference(offset=(PI / 2, 0.0)),
            horizon=10.0,
            control_period=0.005,
            torque_limit=(9.95,),
            wrap=(True, True),
            position_weight=(1.0, 1.0),
            action_weight=(0.01,),
            goal_position_tolerance=(0.1, 0.2),
            goal_velocity_tolerance=(1.0, 1.0),
            hold_time=1.0,
            success_bonus=10.0,
            position_bound=(1000.0, 1000.0),
            velocity_bound=(200.0, 200.0),
            tuning_metric="swingup",
            reward_note=(
                "On a swing-up the slope is the angle part of RealAIGym's published SAC reward (its"
                " quadratic cost in the wrapped angle errors), normalised; that reward's velocity terms,"
                " control-line bonus and LQR-basin bonus are not in it (the basin belongs to the catch"
                " controller, `sac-lqr`), and the bonus pays only for holding the goal."
            ),
        ),
        _task(
            name="pendubot-balance",
            env_id="fuzzygym/PendubotBalance-v1",
            description="Hold the Pendubot upright from a start near the top; torque in volts.",
            source="seed 002 ch. 5",
            plant="pendubot",
            initial_state=(PI / 2, 0.0, 0.0, 0.0),
            initial_spread=(0.05, 0.05, 0.1, 0.1),
            reference=Reference(offset=(PI / 2, 0.0)),
            horizon=10.0,
            control_period=0.005,
            torque_limit=(9.95,),
            wrap=(True, True),
            position_weight=(1.0, 1.0),
            action_weight=(0.01,),
            goal_position_tolerance=(0.1, 0.2),
            goal_velocity_tolerance=(1.0, 1.0),
            hold_time=5.0,
            termination_error=(0.8, 1.2),
            success_bonus=10.0,
            position_bound=(1000.0, 1000.0),
            velocity_bound=(200.0, 200.0),
            tuning_metric="ise",
        ),
        _task(
            name="pendubot-track",
            env_id="fuzzygym/PendubotTrack-v1",
            description=(
                "Track q1 = pi/2 + 0.3 sin(pi t) about the upright equilibrium, the elbow following the"
                " equilibrium manifold q2 = -0.3 sin(pi t); torque in volts."
            ),
            source="seed 002 ch. 6 (amplitude and frequency are not printed; chosen here)",
            plant="pendubot",
            initial_state=(PI / 2, 0.0, 0.0, 0.0),
            reference=Reference(offset=(PI / 2, 0.0), amplitude=(0.3, -0.3), frequency=0.5),
            horizon=10.0,
            control_period=0.005,
            torque_limit=(9.95,),
            wrap=(True, True),
            position_weight=(1.0, 0.1),
            action_weight=(0.01,),
            goal_position_tolerance=(0.1, 0.5),
            goal_velocity_tolerance=(np.inf, np.inf),
            hold_time=5.0,
            termination_error=(0.8, 1.2),
            position_bound=(1000.0, 1000.0),
            velocity_bound=(200.0, 200.0),
            tuning_metric="ise",
        ),
        _task(
            name="realaigym-pendubot",
            env_id="fuzzygym/RealAIGymPendubot-v2",
            description=(
                "The RealAIGym Pendubot swing-up on the v2 simulation board's plant (design C.1 /"
                " model 1.0, the reference's exact parameters): from hanging at rest to (pi, 0), 6 N m"
                " on joint 1, 10 s at 2 ms under RK4 as the board simulates it. Scored on the v2 board;"
                " the v1 board is `realaigym-pendubot-a0`."
            ),
            source="RealAIGym double_pendulum simulation leaderboard v2 (leaderboard/pendubot/simulation_v2)",
            plant="realaigym-pendubot",
            initial_state=(0.0, 0.0, 0.0, 0.0),
            reference=Reference(offset=(PI, 0.0)),
            horizon=10.0,
            control_period=0.002,
            torque_limit=(6.0,),
            wrap=(True, True),
            position_weight=(1.0, 1.0),
            action_weight=(0.01,),
            goal_position_tolerance=(0.2, 0.3),
            goal_velocity_tolerance=(2.0, 2.0),
            hold_time=1.0,
            success_bonus=10.0,
            position_bound=(1000.0, 1000.0),
            velocity_bound=(200.0, 200.0),
            tuning_metric="swingup",
            reward_note=(
                "On a swing-up the slope is the angle part of RealAIGym's published SAC reward (its"
                " quadratic cost in the wrapped angle errors), normalised; that reward's velocity terms,"
                " control-line bonus and LQR-basin bonus are not in it (the basin belongs to the catch"
                " controller, `sac-lqr`), and the bonus pays only for holding the goal."
            ),
            peer_scores=("realaigym-v2",),
            version_note=(
                "- v2: the plant's parameters are the reference's own to the last digit (its"
                " `model_parameters.yml` of design C.1 / model 1.0; the 4-significant-digit values of"
                " v1 drifted 3.2e-4 rad from the reference's free motion over 2 s, so episodes differ),"
                " and the task is scored on the v2 board only: the v1 board's plant, design A.0, is its"
                " own task, `realaigym-pendubot-a0` (`fuzzygym/RealAIGymPendubotA0-v1`). Reward, start,"
                " goal, horizon and success are as in v1."
            ),
            board_note=(
                "On `realaigym-pendubot` our rows are scored on the v2 board only, on its own plant:"
                " design C.1 / model 1.0 with the reference's exact parameters, `Ir`, `b` and `cf` zero,"
                " 6 N m on joint 1. The v1 board's plant, design A.0 / model 2.0, is the task"
                " `realaigym-pendubot-a0`, scored on the v1 board only."
            ),
        ),
    )
}
# The v1 board: the same swing-up on its own plant (its sim_parameters.py: design A.0 / model 2.0,
# Ir, b and cf zero, torque limit [6, 0] N m, 10 s at 2 ms, RK4, from rest at (0, 0, 0, 0)).
TASKS["realaigym-pendubot-a0"] = TASKS["realaigym-pendubot"].replace(
    name="realaigym-pendubot-a0",
    env_id="fuzzygym/RealAIGymPendubotA0-v1",
    description=(
        "The RealAIGym Pendubot swing-up on the v1 simulation board's plant (design A.0 / model 2.0,"
        " the reference's exact parameters): from hanging at rest to (pi, 0), 6 N m on joint 1, 10 s"
        " at 2 ms under RK4 as the board simulates it. Scored on the v1 board; the v2 board is"
        " `realaigym-pendubot`."
    ),
    source="RealAIGym double_pendulum simulation leaderboard v1 (leaderboard/pendubot/simulation_v1)",
    params={"preset": "A.0"},
    peer_scores=("realaigym-v1",),
    version_note="",
    board_note=(
        "On `realaigym-pendubot-a0` our rows are scored on the v1 board only, on its own plant:"
        " design A.0 / model 2.0 with the reference's exact parameters, `Ir`, `b` and `cf` zero,"
        " 6 N m on joint 1."
    ),
)

ENV_IDS: dict[str, str] = {task.env_id: name for name, task in TASKS.items()}


def get_task(name: str) -> TaskSpec:
    """The task called ``name`` (short name or Gymnasium id)."""
    if name in TASKS:
        return TASKS[name]
    if name in ENV_IDS:
        return TASKS[ENV_IDS[name]]
    raise ValueError(f"unknown task {name!r}; choose one of {sorted(TASKS)}")


# Keyword arguments that `gymnasium.make` passes through to a task (besides params/render_mode).
OVERRIDABLE = (
    "horizon",
    "control_period",
    "substeps",
    "torque_limit",
    "initial_state",
    "initial_spread",
    "termination_error",
)
# The engine choice and its options. `plant` names the engine (`TaskSpec.engine`): the task's
# plant model is fixed, `plant="pymunk"` only says which physics simulates it.
ENGINE_OPTIONS = ("plant", "viscous_friction", "coulomb_friction", "engine_substeps")


def configure(task: TaskSpec | str, **overrides: Any) -> TaskSpec:
    """``task`` with keyword overrides applied and checked (what ``gymnasium.make`` kwargs do)."""
    task = get_task(task) if isinstance(task, str) else task
    unknown = sorted(set(overrides) - set(OVERRIDABLE) - set(ENGINE_OPTIONS) - {"params"})
    if unknown:
        raise ValueError(
            f"unknown argument(s) {unknown} for {task.env_id}; allowed: "
            f"{['params', 'render_mode', 'observation', *OVERRIDABLE, *ENGINE_OPTIONS]}"
        )
    changes: dict[str, Any] = {}
    engine = overrides.get("plant", task.engine)
    if engine == "pymunk" and "substeps" in overrides:
        raise ValueError(
            f"substeps = {overrides['substeps']!r} sets the analytic engine's RK4 substeps; "
            "the pymunk engine takes engine_substeps"
        )
    for name, value in overrides.items():
        if name == "plant":
            changes["engine"] = value
        elif name in ("viscous_friction", "coulomb_friction"):
            changes[name] = _per_joint_option(name, value, task.n_dof)
        elif name == "params":
            if value is not None and not isinstance(value, Mapping):
                raise ValueError(f"params = {value!r} must be a dict of plant parameters")
            changes["params"] = {**task.params, **(value or {})}
        elif name == "termination_error":  # None: no region (as MuJoCo's terminate_when_unhealthy=False)
            changes[name] = None if value is None else _per_joint_option(name, value, task.n_dof)
        elif name in ("torque_limit", "initial_state", "initial_spread"):
            try:
                changes[name] = tuple(float(v) for v in np.atleast_1d(np.asarray(value, dtype=float)))
            except (TypeError, ValueError):
                raise ValueError(f"{name} = {value!r} must be a number or a list of numbers") from None
        elif name in ("horizon", "control_period") and checks.is_real(value) and not isinstance(value, int):
            changes[name] = float(value)  # a numpy scalar (np.float32(5)) as the Python number
        elif name in ("substeps", "engine_substeps") and checks.is_integer(value):
            changes[name] = int(value)
        else:
            changes[name] = value
    return task.replace(**changes) if changes else task


def _per_joint_option(name: str, value: Any, n_dof: int) -> tuple[float, ...] | None:
    """A scalar (every joint) or one number per joint, as a tuple; ``None`` stays ``None``."""
    if value is None:
        return None
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} must be a number or {n_dof} numbers (one per joint)") from None
    if array.ndim == 0:
        array = np.full(n_dof, float(array))
    if array.ndim != 1:
        raise ValueError(f"{name} = {value!r} must be a number or {n_dof} numbers (one per joint)")
    return tuple(float(v) for v in array)
