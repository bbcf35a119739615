"""The shared pymunk machinery: a serial chain of rigid links on revolute joints.

Every pymunk build in this package is a chain: link 0 turns about a pivot fixed to the ground
at the origin, link ``k`` about a pivot on link ``k - 1``. A plant module only says, from its
packed parameter vector (the one its analytic ``derivative`` reads), what each link is — a
:class:`Link` — and which way gravity points; this module turns that into one
``pymunk.Space`` per copy, places the bodies at an analytic state, applies the motor and
friction torques, steps the engine, and reads the analytic state back.

State mapping (all plants): the analytic positions ``q`` are joint angles, relative to the
previous link (the Pendubot's ``q2``) or to the ground (the first joint), in radians, unwrapped;
the velocities ``dq`` in rad/s. Body ``k``'s angle is ``q_0 + ... + q_k`` (pymunk's angle,
counter-clockwise, y up), its origin ``body.position`` is its proximal pivot, and its
``center_of_gravity`` sits at the link's :attr:`Link.centre_of_mass` in that frame; each plant
orients a link's local frame so that zero angles are the analytic model's zero. Reading back,
``q_k = angle_k - angle_{k-1}`` and ``dq_k = omega_k - omega_{k-1}``; pymunk's angles are never
wrapped, so neither are the analytic ones.

Torques: the motor torque of an actuated joint and the friction torques act on the two bodies
the joint connects, equal and opposite (the ground's share goes to the static body, which
ignores it). pymunk clears ``body.torque`` after every ``space.step``, so they are applied
before every engine substep (a zero-order hold over the control period, as on the analytic
engine). Viscous friction is the applied torque ``-b (omega_k - omega_{k-1})``; Coulomb friction
is a ``pymunk.SimpleMotor`` of rate 0 whose ``max_force`` is the Coulomb torque, so it holds the
joint still until the other torques exceed it and otherwise resists with exactly that torque.
Chipmunk bounds the motor's impulse by ``max_force`` times the substep, so the torque does not
depend on the substeps (an LQR on ``pendubot-balance`` with an elbow Coulomb torque of 0.01 V:
ISE 1.2405, 1.2461, 1.2439 at 10, 20, 40 substeps). Checked against the analytic Pendubot with
RealAIGym's smooth law ``cf atan(100 q')`` (``envs/plants/pendubot.py``, ``FRICTION_PLANT``):
a free swing with 0.05 V on both joints follows the smooth law of the same sliding torque
(``cf = 0.05 / (pi/2)``) to 0.005 rad over 1 s, and the LQR holds an elbow friction of 0.003 V
and fails 0.01 V on both (``tests/test_robustness_engine.py``). The two laws differ near rest:
this one sticks, the smooth law creeps, so a joint held short of its target by friction stays
there here (the horizontal pendulum's tuned ``fpd`` with 0.5 % of its torque limit: ITAE
2.25 here, 0.62 with the smooth law of the same ``cf`` applied as a torque instead).

Units are the plant's own: whatever its parameters' mass, length and torque units are (in-oz
for the horizontal pendulum, amplifier volts for the Pendubot), the link masses, lengths and
moments are expressed consistently with them, and the engine is unit-agnostic.
"""

from __future__ import annotations

import functools
import math
from array import array
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pymunk
from PIL import Image, ImageDraw

from fuzzygym.envs.render import BACKGROUND, GOAL, JOINT, LINK

# Solver settings, measured on the free (zero-torque) Pendubot and pendulums at the tasks'
# control periods (tests/test_pymunk.py checks the result). pymunk moves the bodies with their
# velocities first and then solves the joints at velocity level, correcting the joints'
# position error by a bias velocity. With its default error bias (about 0.18 % of the error
# left after one second, i.e. 3 % corrected per 5 ms step) the links drift off their pivots
# and the velocity projection back onto the constraint loses energy: a free Pendubot lost 17 %
# in 10 s with 10 substeps. An error bias of 0 corrects the whole error every substep, which
# makes the joint solve a position projection as well, and the same run keeps its energy to
# 0.03 %. More iterations than pymunk's default 10 changed nothing measurable on these chains.
SOLVER_ITERATIONS = 10
JOINT_ERROR_BIAS = 0.0  # fraction of a joint's position error left after one second
# Shapes only draw the links: they must never collide with each other or anything else.
NO_COLLISIONS = pymunk.ShapeFilter(categories=0, mask=0)


@dataclass(frozen=True)
class Link:
    """One rigid link, in its own frame: origin at its proximal pivot, angle 0 at ``q = 0``.

    Attributes:
        mass: in the plant's mass unit (e.g. kg, or V s^2/m^2 for the Pendubot).
        moment: moment of inertia about the centre of mass (mass unit x length^2), > 0.
        centre_of_mass: ``(x, y)`` of the centre of mass in the link frame (length unit).
        distal_joint: ``(x, y)`` of the next link's pivot, or of the tip on the last link.
    """

    mass: float
    moment: float
    centre_of_mass: tuple[float, float]
    distal_joint: tuple[float, float]

    def __post_init__(self) -> None:
        values = (self.mass, self.moment, *self.centre_of_mass, *self.distal_joint)
        if not all(math.isfinite(v) for v in values) or self.mass <= 0 or self.moment <= 0:
            raise ValueError(f"{self} must have finite geometry and mass, moment > 0")


@dataclass(frozen=True)
class PymunkBuild:
    """How one analytic plant is built from rigid bodies.

    Attributes:
        plant: the analytic plant's registry name.
        links: ``p -> links``: the chain for the packed parameters ``p`` (float64 vector in the
            order of the plant's parameter dataclass); raises ``ValueError`` for parameters the
            build cannot reproduce.
        gravity: ``p -> (gx, gy)`` in length unit / s^2 (y up).
        default_substeps: engine substeps per control period when the task does not say.
        inertia_schedule: optional ``p -> scale``, where ``scale`` is ``None`` (a fixed inertia) or
            ``(t, state) -> factor`` multiplying every link's mass and moment from substep to
            substep (a time- or angle-varying inertia; ``t`` in s, ``state`` analytic).
    """

    plant: str
    links: Callable[[np.ndarray], tuple[Link, ...]]
    gravity: Callable[[np.ndarray], tuple[float, float]]
    default_substeps: int
    inertia_schedule: Callable[[np.ndarray], Callable[[float, np.ndarray], float] | None] | None = None


def _chipmunk_calls(space: pymunk.Space, bodies: Sequence[pymunk.Body]) -> tuple[Callable, tuple]:
    """``(step, (get_torque, set_torque, handles))``: ``space.step`` and the bodies' torque as the
    Chipmunk calls that pymunk makes for them (``cpSpaceStep``, ``cpBodyGetTorque``,
    ``cpBodySetTorque`` on each body's handle), without the Python around them, which was most of
    an engine substep here (the space's locking, its queues of later additions, removals and
    post-step callbacks, none of which a chain uses, and two property calls per torque). The same
    C calls, so the same bits (test). Where this pymunk lays its objects out otherwise,
    :func:`_pymunk_calls`."""
    lib = getattr(getattr(pymunk, "_chipmunk", None), "lib", None)
    handle = getattr(space, "_space", None)
    handles = [getattr(body, "_body", None) for body in bodies]
    calls: list[Callable[..., Any] | None] = [
        getattr(lib, name, None) for name in ("cpSpaceStep", "cpBodyGetTorque", "cpBodySetTorque")
    ]
    step, get_torque, set_torque = calls
    if handle is None or space.threaded or None in handles or step is None or None in calls:
        return _pymunk_calls(space, bodies)
    return functools.partial(step, handle), (get_torque, set_torque, handles)


def _pymunk_calls(space: pymunk.Space, bodies: Sequence[pymunk.Body]) -> tuple[Callable, tuple]:
    """:func:`_chipmunk_calls` through pymunk's own methods."""

    def set_torque(body: pymunk.Body, torque: float) -> None:
        body.torque = torque

    return space.step, (lambda body: body.torque, set_torque, list(bodies))


class PymunkChain:
    """One copy of a plant as a ``pymunk.Space``: build, place, step, read, draw.

    Args:
        build: the plant's build.
        params: packed plant parameters ``(n_params,)``.
        viscous: per joint viscous coefficient ``b`` (torque per rad/s), ``(n_dof,)``.
        coulomb: per joint Coulomb torque (torque unit), ``(n_dof,)``.
        actuated: joint indices the motor torques drive, in the order of the torque vector.
    """

    def __init__(
        self,
        build: PymunkBuild,
        params: np.ndarray,
        viscous: np.ndarray,
        coulomb: np.ndarray,
        actuated: Sequence[int],
    ):
        self.build = build
        self.params = np.array(params, dtype=np.float64)
        self.links = build.links(self.params)
        self.n_dof = len(self.links)
        self.actuated = tuple(actuated)
        self.viscous = [float(b) for b in viscous]
        self.coulomb = [float(c) for c in coulomb]
        # Since the last ``place``: the placed state and, per ``advance``, its motor torques,
        # t, h and substeps, from which a pickled copy replays its way to this very space.
        self._placed: np.ndarray | None = None
        self._log = array("d")
        self.space = space = pymunk.Space()
        space.gravity = build.gravity(self.params)
        space.iterations = SOLVER_ITERATIONS
        self.bodies: list[pymunk.Body] = []
        parent, anchor = space.static_body, (0.0, 0.0)
        for k, link in enumerate(self.links):
            body = pymunk.Body(link.mass, link.moment)
            body.center_of_gravity = link.centre_of_mass
            rod = pymunk.Segment(body, (0.0, 0.0), link.distal_joint, 0.0)
            rod.filter = NO_COLLISIONS
            pivot = pymunk.PivotJoint(parent, body, anchor, (0.0, 0.0))
            pivot.error_bias = JOINT_ERROR_BIAS
            space.add(body, rod, pivot)
            if coulomb[k] > 0:
                stiction = pymunk.SimpleMotor(parent, body, 0.0)
                stiction.max_force = float(coulomb[k])
                space.add(stiction)
            self.bodies.append(body)
            parent, anchor = body, link.distal_joint
        # The joints' parent bodies: None for the ground (whose torque share is dropped).
        self.parents: list[pymunk.Body | None] = [None, *self.bodies[:-1]]
        self._nominal = [(link.mass, link.moment) for link in self.links]
        self._any_viscous = any(b > 0 for b in self.viscous)
        self._step_space, self._torques = _chipmunk_calls(space, self.bodies)
        schedule = build.inertia_schedule
        self._inertia_scale = schedule(self.params) if schedule is not None else None

    # --- state <-> bodies ---------------------------------------------------------------------

    # --- pickling ----------------------------------------------------------------------------

    def __getstate__(self) -> dict:
        """What rebuilds this copy exactly: the build's arguments, the state placed last and the
        ``advance`` calls since. pymunk's own pickling keeps the bodies but not the joints'
        accumulated impulses (the solver's warm start), so an unpickled space would step
        differently in the last digits; replaying the calls on a fresh chain gives this one to
        the last bit (chains are built fresh before they are placed, as :class:`PymunkBatch`
        does). The log costs ``(n_dof + 3) * 8`` bytes per control period of the episode."""
        return {
            "build": self.build,
            "params": self.params,
            "viscous": self.viscous,
            "coulomb": self.coulomb,
            "actuated": self.actuated,
            "placed": self._placed,
            "log": self._log,
        }

    def __setstate__(self, state: dict) -> None:
        self.__init__(  # type: ignore[misc]
            state["build"], state["params"], state["viscous"], state["coulomb"], state["actuated"]
        )
        if state["placed"] is None:
            return
        self.place(state["placed"])
        d, log = self.n_dof, state["log"]
        scratch = np.zeros(2 * d)
        for start in range(0, len(log), d + 3):
            *motor, t, h, substeps = log[start : start + d + 3]
            self._advance(motor, t, h, int(substeps), scratch)

    def poses(self, state: np.ndarray) -> list[tuple[tuple[float, float], float]]:
        """Each body's ``(origin, angle)`` at the analytic ``state`` (forward kinematics)."""
        poses = []
        origin, angle = (0.0, 0.0), 0.0
        for k, link in enumerate(self.links):
            angle += float(state[k])
            poses.append((origin, angle))
            c, s = math.cos(angle), math.sin(angle)
            x, y = link.distal_joint
            origin = (origin[0] + c * x - s * y, origin[1] + s * x + c * y)
        return poses

    def place(self, state: np.ndarray) -> None:
        """Put every body exactly at the analytic ``state`` ``(2 n_dof,)``: angles, pivots,
        angular velocities and the matching centre-of-mass velocities."""
        d = self.n_dof
        pivot_velocity = (0.0, 0.0)
        omega = 0.0
        for k, ((origin, angle), body, link) in enumerate(zip(self.poses(state), self.bodies, self.links)):
            omega += float(state[d + k])
            # Angle before position: pymunk rotates a body about its centre of gravity, and
            # setting the position afterwards puts the origin (the pivot) where it belongs.
            body.angle = angle
            body.position = origin
            body.angular_velocity = omega
            c, s = math.cos(angle), math.sin(angle)
            rx, ry = (
                c * link.centre_of_mass[0] - s * link.centre_of_mass[1],
                (s * link.centre_of_mass[0] + c * link.centre_of_mass[1]),
            )
            body.velocity = (pivot_velocity[0] - omega * ry, pivot_velocity[1] + omega * rx)
            dx, dy = (
                c * link.distal_joint[0] - s * link.distal_joint[1],
                (s * link.distal_joint[0] + c * link.distal_joint[1]),
            )
            pivot_velocity = (pivot_velocity[0] - omega * dy, pivot_velocity[1] + omega * dx)
            body.torque = 0.0
            body.force = (0.0, 0.0)
        self._placed = np.array(state, dtype=np.float64)
        self._log = array("d")

    def read(self, out: np.ndarray) -> None:
        """Write the analytic state ``(2 n_dof,)`` of the bodies into ``out``."""
        d = self.n_dof
        previous_angle = previous_omega = 0.0
        for k, body in enumerate(self.bodies):
            angle, omega = body.angle, body.angular_velocity
            out[k] = angle - previous_angle
            out[d + k] = omega - previous_omega
            previous_angle, previous_omega = angle, omega

    # --- dynamics -----------------------------------------------------------------------------

    def advance(self, torque: np.ndarray, t: float, h: float, substeps: int, scratch: np.ndarray) -> None:
        """``substeps`` engine steps of ``h`` seconds from time ``t`` under the held ``torque``
        ``(n_actuated,)`` (plant unit); ``scratch`` ``(2 n_dof,)`` holds the state for an
        inertia schedule."""
        motor = [0.0] * self.n_dof
        for k, joint in enumerate(self.actuated):
            motor[joint] += float(torque[k])
        self._advance(motor, t, h, substeps, scratch)

    def _advance(self, motor: list[float], t: float, h: float, substeps: int, scratch: np.ndarray) -> None:
        """:meth:`advance` with the torque per joint ``motor`` ``(n_dof,)``, logged for pickling."""
        self._log.extend(motor)
        self._log.extend((t, h, substeps))
        bodies, parents = self.bodies, self.parents
        step_space, (get_torque, set_torque, handles) = self._step_space, self._torques
        scale = self._inertia_scale
        for n in range(substeps):
            if scale is not None:
                # Zero-order hold of the inertia over the substep, taken at its midpoint time.
                self.read(scratch)
                factor = scale(t + (n + 0.5) * h, scratch)
                for body, (mass, moment) in zip(bodies, self._nominal):
                    body.mass = mass * factor
                    body.moment = moment * factor
            for k in range(self.n_dof):
                tau = motor[k]
                if self._any_viscous:
                    body, parent = bodies[k], parents[k]
                    relative = body.angular_velocity - (parent.angular_velocity if parent else 0.0)
                    tau -= self.viscous[k] * relative
                if tau != 0.0:
                    handle = handles[k]
                    set_torque(handle, get_torque(handle) + tau)
                    if k > 0:  # the parent body (the ground's share is dropped)
                        handle = handles[k - 1]
                        set_torque(handle, get_torque(handle) - tau)
            step_space(h)

    # --- drawing ------------------------------------------------------------------------------

    def render(self, goal_state: np.ndarray | None = None, size: int = 400) -> np.ndarray:
        """An image ``(size, size, 3)`` uint8 of the space's link shapes (and faintly the goal).

        Drawn from the bodies and their ``pymunk.Segment`` shapes, with the colours and layout
        of :func:`fuzzygym.envs.render.render_links`.
        """
        reach = sum(math.hypot(*link.distal_joint) for link in self.links)
        scale = 0.45 * size / max(reach, 1e-9)
        centre = size / 2

        def pixel(point: tuple[float, float]) -> tuple[float, float]:
            return (centre + scale * point[0], centre - scale * point[1])

        image = Image.new("RGB", (size, size), BACKGROUND)
        draw = ImageDraw.Draw(image)
        if goal_state is not None:
            index = {id(body): k for k, body in enumerate(self.bodies)}
            poses = self.poses(goal_state)
            for shape in self.space.shapes:
                (ox, oy), angle = poses[index[id(shape.body)]]
                c, s = math.cos(angle), math.sin(angle)
                ends = [(ox + c * x - s * y, oy + s * x + c * y) for x, y in (shape.a, shape.b)]
                draw.line([pixel(p) for p in ends], fill=GOAL, width=3)
        radius = max(2, size // 80)
        for shape in self.space.shapes:
            body = shape.body
            assert body is not None  # every shape is a link's rod, attached to its body
            ends = [pixel(body.local_to_world(p)) for p in (shape.a, shape.b)]
            draw.line(ends, fill=LINK, width=max(2, size // 60))
            x, y = ends[0]  # the link's proximal pivot
            draw.ellipse((x - radius, y - radius, x + radius, y + radius), fill=JOINT)
        return np.asarray(image, dtype=np.uint8)


class PymunkBatch:
    """``num_envs`` independent :class:`PymunkChain` copies, read and written as the batched
    state ``(N, 2 n_dof)`` of :class:`fuzzygym.envs.core.TaskSimulator`.

    Each copy is rebuilt whenever it is placed (``reset``/``set_state``), from its own row of
    the parameter array: a fresh space carries no warm-start impulses from the last episode, so
    a seed gives the same trajectory however the copy was used before.
    """

    def __init__(
        self,
        build: PymunkBuild,
        num_envs: int,
        viscous: np.ndarray,
        coulomb: np.ndarray,
        actuated: Sequence[int],
        substeps: int,
        control_period: float,
        params: np.ndarray,
    ):
        self.build = build
        self.viscous = np.asarray(viscous, dtype=np.float64)
        self.coulomb = np.asarray(coulomb, dtype=np.float64)
        self.actuated = tuple(actuated)
        self.substeps = int(substeps)
        self.h = control_period / self.substeps
        self.chains = [self._chain(params[i]) for i in range(num_envs)]
        self._scratch = np.zeros(2 * self.chains[0].n_dof)

    def _chain(self, params: np.ndarray) -> PymunkChain:
        return PymunkChain(self.build, params, self.viscous, self.coulomb, self.actuated)

    def place(self, rows: np.ndarray, states: np.ndarray, params: np.ndarray) -> None:
        """Rebuild copies ``rows`` from ``params[rows]`` and put their bodies at ``states``
        (one analytic state row each)."""
        for row, state in zip(rows, states):
            chain = self.chains[row] = self._chain(params[row])
            chain.place(state)

    def advance(self, active: np.ndarray, t: np.ndarray, torque: np.ndarray, x: np.ndarray) -> None:
        """One control period for every active copy; writes the new states into ``x``."""
        for i, chain in enumerate(self.chains):
            if active[i]:
                chain.advance(torque[i], float(t[i]), self.h, self.substeps, self._scratch)
                chain.read(x[i])
