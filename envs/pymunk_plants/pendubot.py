"""The Pendubot (:mod:`fuzzygym.envs.plants.pendubot`) as two pymunk rigid bodies.

The analytic model has five grouped parameters (V s^2 and V s^2/m, the torque being in
amplifier volts). For two links with masses ``m1, m2``, shoulder-elbow length ``l1``,
centre-of-mass distances ``lc1, lc2`` from each link's pivot and moments ``I1, I2`` about the
centres of mass, the standard two-link dynamics group as (002 §3.2)::

    theta1 = m1 lc1^2 + m2 l1^2 + I1      theta4 = m1 lc1 + m2 l1
    theta2 = m2 lc2^2 + I2                theta5 = m2 lc2
    theta3 = m2 l1 lc2

Seven physical numbers, five equations: the build fixes two free choices so that every
parameter set with a positive-definite mass matrix (``theta1 theta2 > theta3^2``, which any
physical Pendubot has) maps onto positive masses and moments, and reproduces theta1..theta5
exactly (to rounding):

1. ``l1 = theta3 / theta5`` (forced).
2. Link 2: ``m2 = k theta5^2 / theta2`` with ``k = (1 + theta1 theta2 / theta3^2) / 2``, then
   ``lc2 = theta5 / m2`` and ``I2 = theta2 - theta5 lc2 = theta2 (1 - 1/k) > 0``.
3. Link 1: with ``A = theta4 - m2 l1`` (= ``m1 lc1``) and ``B = theta1 - m2 l1^2``
   (= ``I1 + m1 lc1^2``, which the choice of ``k`` makes ``(theta1 - theta3^2/theta2) / 2 > 0``):
   ``lc1 = B / (2 A)``, ``m1 = 2 A^2 / B``, ``I1 = B / 2`` (if ``A = 0`` the centre of mass sits
   on the shoulder: ``lc1 = 0``, ``m1 = theta4``, ``I1 = B``). A negative ``A`` puts link 1's centre
   of mass behind the shoulder, which is physical (a counterweight).

With the default parameters: ``l1 = 0.1508 m``, ``m1 = 1.1016``, ``lc1 = 0.0711 m``,
``I1 = 0.00557``, ``m2 = 0.8645``, ``lc2 = 0.0729 m``, ``I2 = 0.00601`` (masses in V s^2/m^2,
moments in V s^2). Link 2 is drawn to twice its centre-of-mass distance. Parameters with
``theta1 theta2 <= theta3^2`` raise ``ValueError``: no rigid bodies reproduce them.

State mapping: ``q1`` (rad, unwrapped, from the horizontal, counter-clockwise, y up so that
gravity ``(0, -g)`` makes ``(-pi/2, 0)`` the hanging rest) is body 1's angle; ``q2`` (rad,
relative) is body 2's angle minus body 1's; ``dq1`` and ``dq2`` likewise from the angular
velocities (rad/s). Each link lies along its body's +x axis. The motor torque (V) acts on the
shoulder, between the ground and link 1.
"""

from __future__ import annotations

import numpy as np

from fuzzygym.envs.pymunk_plants.simulator import Link, PymunkBuild


def physical_links(p: np.ndarray) -> dict[str, float]:
    """``m1, m2, l1, lc1, lc2, I1, I2`` reproducing the packed ``PendubotParams`` ``p``."""
    theta1, theta2, theta3, theta4, theta5 = (float(v) for v in p[:5])
    ratio = theta1 * theta2 / theta3**2
    if not ratio > 1.0:
        raise ValueError(
            f"Pendubot parameters theta1 = {theta1}, theta2 = {theta2}, theta3 = {theta3} give a mass "
            "matrix that is not positive definite (theta1 theta2 <= theta3^2): no rigid bodies "
            "reproduce them, so there is no pymunk build"
        )
    l1 = theta3 / theta5
    k = 0.5 * (1.0 + ratio)
    m2 = k * theta5**2 / theta2
    lc2 = theta5 / m2
    i2 = theta2 - theta5 * lc2
    a = theta4 - m2 * l1
    b = theta1 - m2 * l1**2
    if a == 0.0:
        lc1, m1, i1 = 0.0, theta4, b
    else:
        lc1, m1, i1 = b / (2.0 * a), 2.0 * a * a / b, 0.5 * b
    return {"m1": m1, "m2": m2, "l1": l1, "lc1": lc1, "lc2": lc2, "I1": i1, "I2": i2}


def links(p: np.ndarray) -> tuple[Link, ...]:
    """The two links for the packed ``PendubotParams``."""
    q = physical_links(p)
    return (
        Link(mass=q["m1"], moment=q["I1"], centre_of_mass=(q["lc1"], 0.0), distal_joint=(q["l1"], 0.0)),
        Link(mass=q["m2"], moment=q["I2"], centre_of_mass=(q["lc2"], 0.0), distal_joint=(2 * q["lc2"], 0.0)),
    )


def gravity(p: np.ndarray) -> tuple[float, float]:
    """``(0, -g)`` (m/s^2), ``g`` the last packed parameter."""
    return (0.0, -float(p[5]))


BUILD = PymunkBuild(
    plant="pendubot",
    links=links,
    gravity=gravity,
    default_substeps=10,
)
