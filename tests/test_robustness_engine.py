"""The robustness suite's engine category: its friction, where the numbers come from, and what it
tells apart (evaluation/robustness.py's docstring has the measurements these tests keep).

The finding they pin: Coulomb friction on the Pendubot's passive elbow lets link 2 rest tilted
within a band, and the shipped balancing laws (no friction compensation) come to rest in it off
the top. That is the physics: the analytic equations carrying RealAIGym's smooth law
``cf atan(100 q')`` (``pendubot.FRICTION_PLANT``) fail and hold the same controllers at the same
friction as pymunk's sticking Coulomb friction does.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fuzzygym import controllers
from fuzzygym.envs import FuzzyGymEnv, get_task, simulate
from fuzzygym.envs.plants import PLANTS, pendubot
from fuzzygym.envs.plants.realaigym_pendubot import IDENTIFIED
from fuzzygym.evaluation import robustness
from fuzzygym.evaluation.metrics import compute
from fuzzygym.evaluation.robustness import ENGINE_FRICTION_LEVELS, engine_friction, suite

THETA5_G = pendubot.PendubotParams().theta5 * pendubot.PendubotParams().g  # 0.618 V


@pytest.fixture
def friction_plant(monkeypatch):
    """``on(task, coulomb, viscous)``: the seed-002 Pendubot task on the analytic equations with
    RealAIGym's smooth friction law (RK4 at 10 substeps: the law is stiff near q' = 0)."""
    monkeypatch.setitem(PLANTS, pendubot.FRICTION_PLANT.name, pendubot.FRICTION_PLANT)

    def on(task, coulomb, viscous=(0.0, 0.0)):
        params = {"cf1": coulomb[0], "cf2": coulomb[1], "b1": viscous[0], "b2": viscous[1]}
        return get_task(task).replace(plant=pendubot.FRICTION_PLANT.name, params=params, substeps=10)

    return on


def episode(controller, task, env, params="paper"):
    """``(success, ise, trace)`` of seed 0 of ``controller`` (its ``params`` set) in ``env``."""
    spec = get_task(task)
    trace = controllers.run_episode(controllers.make(controller, spec, params), env, seed=0)
    return bool(trace.success), compute(trace, spec)["ise"], trace


def test_the_friction_is_realaigyms_identified_friction_scaled_to_each_plant():
    c1 = IDENTIFIED["C.1"]
    elbow_gravity = c1["m2"] * c1["g"] * c1["r2"]  # 1.569 N m
    assert robustness._REALAIGYM_LIMIT == get_task("realaigym-pendubot").torque_limit[0]
    # Pendubot (volts): the shoulder's share of the torque limit, the elbow's of theta5 g
    friction = engine_friction("pendubot-balance")
    assert friction["coulomb_friction"] == pytest.approx((0.16 / 6 * 9.95, 0.12 / elbow_gravity * THETA5_G))
    assert friction["viscous_friction"] == pytest.approx((0.001 / 6 * 9.95, 0.001 / elbow_gravity * THETA5_G))
    assert friction["coulomb_friction"][1] / THETA5_G == pytest.approx(c1["cf2"] / elbow_gravity)  # 7.65 %
    # the pendulums' one actuated joint: 2.67 % of the limit (150 in-oz, 20 N m)
    assert engine_friction("hpend-step")["coulomb_friction"] == pytest.approx((4.0,))
    assert engine_friction("vpend-gerber")["coulomb_friction"] == pytest.approx((0.16 / 6 * 20,))
    for task in ("hpend-step", "vpend-step", "vpend-gerber", "pendubot-swingup", "pendubot-track"):
        worlds = suite(task, categories=["engine"])
        assert [w.level for w in worlds] == ["pymunk", "pymunk+friction/10", "pymunk+friction"]
        for world, (level, scale) in zip(worlds[1:], ENGINE_FRICTION_LEVELS):
            assert world.level == level
            assert dict(world.engine) == {"plant": "pymunk", **engine_friction(task, scale)}
    assert ENGINE_FRICTION_LEVELS == (("pymunk+friction/10", 0.1), ("pymunk+friction", 1.0))
    with pytest.raises(ValueError, match="no pymunk build"):
        engine_friction("dr106-step")


def test_the_friction_plant_without_friction_is_the_pendubot_to_the_bit():
    rng = np.random.default_rng(0)
    torques = rng.uniform(-9.95, 9.95, (400, 1))
    for start in ((-1.0, 0.3, 0.0, 0.0), (1.2, 0.4, 2.0, -3.0)):
        plain = simulate(pendubot.PLANT, pendubot.PendubotParams(), np.array(start), torques, 0.005)
        frictionless = simulate(
            pendubot.FRICTION_PLANT, pendubot.PendubotFrictionParams(), np.array(start), torques, 0.005
        )
        assert plain.tobytes() == frictionless.tobytes()
        rough = simulate(
            pendubot.FRICTION_PLANT,
            pendubot.PendubotFrictionParams(cf2=0.05, b2=0.01),
            np.array(start),
            torques,
            0.0005,
            substeps=10,
        )
        assert np.abs(rough[-1] - plain[-1]).max() > 0.1  # and the friction does something


def test_the_elbows_coulomb_friction_holds_below_its_torque_and_slides_with_the_excess():
    """pymunk's elbow friction (a SimpleMotor of rate 0) on the right joint, with the right sign
    and size: link 1 locked by a large shoulder friction, link 2 released from rest tilted by d
    off the top, where its gravity torque about the elbow is theta5 g sin d."""
    cf2 = 0.05  # holds up to d = asin(0.05 / 0.618) = 0.081 rad
    theta2 = pendubot.PendubotParams().theta2
    for tilt in (0.07, 0.1, -0.1):
        env = FuzzyGymEnv(
            "pendubot-balance", plant="pymunk", coulomb_friction=(1000.0, cf2), termination_error=None
        )
        _, info = env.reset(seed=0, options={"state": [math.pi / 2, tilt, 0.0, 0.0]})
        for _ in range(4):  # 20 ms
            *_, info = env.step(np.zeros(1, dtype=np.float32))
        drive = THETA5_G * math.sin(tilt)
        expected = 0.0 if abs(drive) <= cf2 else (drive - math.copysign(cf2, drive)) / theta2
        assert info["state"][3] / 0.02 == pytest.approx(expected, rel=0.02, abs=1e-9)
        assert abs(info["state"][0] - math.pi / 2) < 1e-6  # the shoulder stayed locked


def test_lqr_holds_and_fails_the_same_elbow_friction_on_both_friction_laws(friction_plant):
    """The LQR's static equilibrium in the elbow's friction band puts q1 16.4 times link 2's tilt
    off the top, inside the goal's 0.1 rad for an elbow Coulomb torque below 0.0038 V."""
    for cf2, holds in ((0.003, True), (0.01, False)):
        rigid = episode(
            "lqr",
            "pendubot-balance",
            FuzzyGymEnv("pendubot-balance", plant="pymunk", coulomb_friction=(0.0, cf2)),
        )
        smooth = episode(
            "lqr", "pendubot-balance", FuzzyGymEnv(friction_plant("pendubot-balance", (0.0, cf2)))
        )
        assert rigid[0] is smooth[0] is holds, cf2
        assert rigid[1] == pytest.approx(smooth[1], rel=0.2), cf2  # ISE 0.107 / 0.101, 1.24 / 1.38
        if not holds:
            # at rest in the band 4-7 s in (it slips out and sticks on the other side later):
            # link 2's gravity torque within the friction, q1 off the goal
            trace = rigid[2]
            resting = trace.state[(trace.time >= 4.0) & (trace.time <= 7.0)]
            assert np.abs(resting[:, 2:]).max() < 1e-2
            q1, q2 = resting[-1, :2]
            assert abs(THETA5_G * math.cos(q1 + q2)) <= cf2 * 1.001  # at the band's edge
            assert abs(q1 - math.pi / 2) > 0.1


def test_the_suites_friction_tells_the_pendubot_balancers_apart_and_its_full_level_fails_them_on_both_laws(
    friction_plant,
):
    worlds = {w.level: w for w in suite("pendubot-balance", categories=["engine"])}
    for level, fuzzy_holds in (("pymunk", True), ("pymunk+friction/10", True), ("pymunk+friction", False)):
        env = worlds[level].make_env("pendubot-balance")
        assert episode("pendubot-fuzzy", "pendubot-balance", env)[0] is fuzzy_holds, level
        assert episode("lqr", "pendubot-balance", env)[0] is (level == "pymunk"), level
    # RealAIGym's level on the analytic equations with its own smooth law: the same verdicts
    rough = engine_friction("pendubot-balance")
    env = FuzzyGymEnv(
        friction_plant("pendubot-balance", rough["coulomb_friction"], rough["viscous_friction"])
    )
    assert not episode("pendubot-fuzzy", "pendubot-balance", env)[0]
    assert not episode("lqr", "pendubot-balance", env)[0]


def test_realaigyms_own_catch_fails_on_its_plant_with_its_identified_friction():
    """energy-lqr's LQR from near the top of RealAIGym's C.1 Pendubot: it holds the board's plant
    (no friction) and not the same plant with the identified friction, the elbow's alone."""
    start = {"initial_state": (math.pi, 0.0, 0.0, 0.0), "initial_spread": (0.05, 0.05, 0.1, 0.1)}
    c1 = IDENTIFIED["C.1"]
    for params, holds in (
        ({}, True),
        ({"cf2": c1["cf2"]}, False),
        ({"cf1": c1["cf1"], "cf2": c1["cf2"]}, False),
    ):
        env = FuzzyGymEnv("realaigym-pendubot", params=params, substeps=4, **start)
        trace = controllers.run_episode(controllers.make("energy-lqr", "realaigym-pendubot"), env, seed=0)
        assert bool(trace.success) is holds, params


def test_the_suites_full_friction_tells_the_horizontal_pendulums_rows_apart():
    (world,) = suite("hpend-step", categories=["engine"], levels={"engine": ["pymunk+friction"]})
    outcomes = {}
    for name in ("adaptive", "pd"):
        trace = controllers.run_episode(
            controllers.make(name, "hpend-step"), world.make_env("hpend-step"), seed=0
        )
        outcomes[name] = bool(trace.success)
    assert outcomes == {"adaptive": True, "pd": False}
