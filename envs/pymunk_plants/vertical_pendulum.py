"""The vertical pendulum (:mod:`fuzzygym.envs.plants.vertical_pendulum`) as one pymunk rigid body.

The analytic model, per unit inertia, is ``th'' + (g/L) sin th = tau / J``: a pendulum whose
inertia about the pin is ``J`` and whose gravity moment is ``J (g/L) sin th``. A rigid body of
mass ``m``, centre of mass at ``r`` from the pin and moment ``J`` about the pin gives
``J th'' = tau - m g r sin th``, so it needs ``m r = J / L`` and ``I_cm + m r^2 = J``. A uniform
rod of length ``l = 3 L / 2`` does both: ``r = l/2``, ``m = 4 J / (3 L^2)``, moment about the pin
``m l^2 / 3 = J`` and ``m r = J / L`` (the classic result that a physical pendulum of length
``l`` swings like a simple one of length ``2 l / 3``). Gravity is ``(0, -g)``.

State mapping: ``theta`` (rad, unwrapped, 0 hanging straight down, positive counter-clockwise
so that the tip moves to +x as in the analytic ``link_points``) is the body's angle, the rod
pointing along the body's -y axis; ``dtheta`` (rad/s) its angular velocity. Torque in N m.

Inertia schedules: reproduced, not refused. The analytic equation keeps its form when ``J``
varies (no ``dJ/dt`` or ``dJ/dth`` term, and the gravity term ``g/L`` does not scale with ``J``),
which is exactly a rod whose mass and moment are both multiplied by ``J(t, th) / J`` while its
angular velocity is kept: :data:`BUILD` scales them before every engine substep with the
analytic :func:`~envs.plants.vertical_pendulum.inertia` law at the substep's midpoint time.
The schedule is then held piecewise constant over each substep, where RK4 samples it at its
stages: ``constant`` and ``switch`` (which switches on a substep boundary) agree with the
analytic engine to the engine's accuracy, ``oscillate`` and ``angle`` to first order in the
substep.
"""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

from fuzzygym.envs.plants.vertical_pendulum import inertia
from fuzzygym.envs.pymunk_plants.simulator import Link, PymunkBuild


def links(p: np.ndarray) -> tuple[Link, ...]:
    """The rod for the packed ``VerticalPendulumParams`` ``p = (g, L, J, schedule)``."""
    pendulum_length, inertia_about_pin = float(p[1]), float(p[2])
    rod = 1.5 * pendulum_length
    mass = 4.0 * inertia_about_pin / (3.0 * pendulum_length**2)
    return (
        Link(
            mass=mass,
            moment=mass * rod**2 / 12.0,
            centre_of_mass=(0.0, -rod / 2.0),
            distal_joint=(0.0, -rod),
        ),
    )


def inertia_schedule(p: np.ndarray) -> Callable[[float, np.ndarray], float] | None:
    """``(t, state) -> J(t, th) / J``, the factor on the rod's mass and moment at time ``t`` (s),
    or ``None`` for the ``constant`` schedule (index 0)."""
    if p[3] == 0.0:
        return None
    return functools.partial(_inertia_factor, p=p, nominal=float(p[2]))


def _inertia_factor(t: float, state: np.ndarray, p: np.ndarray, nominal: float) -> float:
    """``J(t, th) / J`` (a module-level function, so that a build with a schedule pickles)."""
    return inertia(t, float(state[0]), p) / nominal


def gravity(p: np.ndarray) -> tuple[float, float]:
    """``(0, -g)`` (m/s^2), ``g`` the first packed parameter."""
    return (0.0, -float(p[0]))


BUILD = PymunkBuild(
    plant="vertical-pendulum",
    links=links,
    gravity=gravity,
    default_substeps=10,
    inertia_schedule=inertia_schedule,
)
