"""Every task's documentation, from the task registry: one renderer for ``docs/TASKS.md`` (all
tasks, :func:`render`) and for each environment's own ``__doc__`` (:func:`render_task`), in the
sections of Gymnasium's environment pages."""

from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
from gymnasium import spaces

from fuzzygym.envs.observation import (
    VELOCITY_DIVISOR,
    has_phase,
    rl_observation_high,
    rl_observation_names,
    velocity_scale,
)
from fuzzygym.envs.pymunk_plants import PYMUNK_BUILDS, get_build
from fuzzygym.envs.tasks import MAX_EPISODE_STEPS, MAX_SUBSTEPS, TASKS, TaskSpec

ENGINES = """
## Physics engines

Every task runs on the plant's analytic equations under RK4 (`plant="analytic"`, the default).
The pendulums and the Pendubot also have a rigid-body build in pymunk (`envs/pymunk_plants/`):
`gymnasium.make(id, plant="pymunk")` (also `FuzzyGymEnv(task, plant="pymunk")` and
`gymnasium.make_vec(id, ..., vectorization_mode="vector_entry_point", plant="pymunk")`). Its
bodies reproduce the analytic masses, centres of mass and inertias exactly (the Pendubot's
grouped parameters are split into link masses and lengths as `envs/pymunk_plants/pendubot.py`
documents); observation, action, reward, goal, divergence, `info` and truncation are computed
by the same compiled code as on the analytic engine, so every controller runs unchanged. Only
the pymunk engine takes `viscous_friction` (torque per rad/s) and `coulomb_friction` (torque),
per joint as a number or a tuple, and `engine_substeps` (engine steps per control period; 10
by default). pymunk integrates with semi-implicit Euler: with friction off it follows the
analytic model to about 1e-2 rad over 1 s and keeps a free motion's energy to well under 1 %
over 10 s (`tests/test_pymunk.py`). Tasks on the DR-106 arm and the RealAIGym Pendubot have no
pymunk build and raise `ValueError` for `plant="pymunk"`.
"""


def _num(x: float) -> str:
    """A number as text: ``1``, ``0.05``, ``1e+03`` read as ``1000``; infinity as ``any``."""
    x = float(x)
    if math.isinf(x):
        return "any"
    return f"{x:g}" if abs(x) < 1e6 else f"{x:,.0f}"


def _angle(x: float) -> str:
    """An angle in rad, as a multiple of pi where it is one (``π/2``, ``-π``)."""
    for den in (1, 2, 4):
        k = x * den / math.pi
        if round(k) != 0 and abs(k - round(k)) < 1e-9:
            k = round(k)
            top = {1: "π", -1: "-π"}.get(k, f"{k}π")
            return top if den == 1 else f"{top}/{den}"
    return _num(x)


def _count(n: int, thing: str) -> str:
    return f"{n} {thing}{'' if n == 1 else 's'}"


def _list(values, fmt=_num, unit: str = "") -> str:
    text = ", ".join(fmt(v) for v in values)
    return f"{text} {unit}".rstrip()


def _table(header: list[str], body: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return lines + ["| " + " | ".join(cells) + " |" for cells in body]


def _code_fragments(text: str) -> str:
    """Python written into a description (``params={'preset': 'A.0'}``) as inline code."""
    return re.sub(r"(?<!`)\b(\w+=\{[^{}]*\})", r"`\1`", text)


def _reference(task: TaskSpec, joint: int) -> str:
    ref = task.reference
    offset = _angle(ref.offset[joint])
    amplitude = ref.amplitude[joint] if ref.amplitude is not None else 0.0
    if amplitude == 0.0:
        return offset
    phase = ref.phase[joint] if ref.phase is not None else 0.0
    arg = f"2π · {_num(ref.frequency)} t" + (f" + {_angle(phase)}" if phase else "")
    wave = f"{_num(abs(amplitude))} sin({arg})"
    if ref.offset[joint] == 0.0:
        return f"-{wave}" if amplitude < 0 else wave
    return f"{offset} {'-' if amplitude < 0 else '+'} {wave}"


def _header(task: TaskSpec) -> list[str]:
    n_act = task.plant_model.n_actuated
    high = np.concatenate([task.position_bound, task.velocity_bound] * 2).astype(np.float32)
    observation = spaces.Box(-high, high, dtype=np.float32)
    action = spaces.Box(-1.0, 1.0, (n_act,), dtype=np.float32)
    return _table(
        ["", ""],
        [
            ["Action Space", f"`{action}`"],
            ["Observation Space", f"`{observation}`"],
            ["import", f'`gymnasium.make("{task.env_id}")`'],
        ],
    )


def _description(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    joints = ", ".join(f"`{j}`" for j in plant.joint_names)
    lines = [
        f"Plant `{plant.name}`, {'joints' if plant.n_dof > 1 else 'joint'} {joints}. Source: {task.source}.",
        "",
        "The reference each joint is to follow (rad; its velocity is the reference's derivative):",
        "",
    ]
    references = [[f"`{j}`", _reference(task, i)] for i, j in enumerate(plant.joint_names)]
    metric = task.tuning_metric
    ranked = f"The leaderboard ranks the task by `{metric}`, the metric a tuner minimises by default."
    if task.peer_scores:
        ranked += " It also computes the scores of " + ", ".join(f"`{p}`" for p in task.peer_scores) + "."
    lines += [*_table(["Joint", "Reference"], references), "", ranked]
    return lines


def _action_space(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    n = plant.n_actuated
    lines = [
        f"An ndarray of shape `({n},)`: the torque on each actuated joint as a fraction of its limit.",
        "",
    ]
    body = [
        [str(i), f"torque on `{plant.joint_names[j]}`", "-1", "1", f"±{_num(limit)} {plant.torque_unit}"]
        for i, (j, limit) in enumerate(zip(plant.actuated, task.torque_limit))
    ]
    lines += _table(["Num", "Action", "Min", "Max", "Torque at ±1"], body)
    if task.engine == "pymunk":
        integration = _count(task.pymunk_substeps, "pymunk engine substep")
    else:
        integration = _count(task.substeps, "RK4 substep")
    lines += [
        "",
        f"The torque is held for the control period of {_num(task.control_period)} s ({integration}). Actions"
        " outside [-1, 1] are clipped. A NaN or infinite action raises `ValueError` before the state changes,"
        f" as does anything but real numbers of exactly shape `({n},)`: there is no broadcasting, and"
        " booleans, complex numbers, strings and `None` are refused (the batched environment takes exactly"
        f" `(num_envs, {n})`).",
    ]
    return lines


def _observation_space(task: TaskSpec) -> list[str]:
    n = task.n_dof
    bounds = list(task.position_bound) + list(task.velocity_bound)
    body = []
    for i, name in enumerate(task.observation_names()):
        block, joint = divmod(i, n)
        bound = bounds[(block % 2) * n + joint]
        kind = ("position", "velocity", "reference position", "reference velocity")[block]
        unit = "rad" if block % 2 == 0 else "rad/s"
        body.append([str(i), f"`{name}`: {kind}", f"-{_num(bound)}", _num(bound), unit])
    return [
        f"An ndarray of shape `({2 * task.plant_model.n_state},)`: the physical state (positions, then"
        " velocities), then the reference (positions, then velocities). Angles are not wrapped.",
        "",
        *_table(["Num", "Observation", "Min", "Max", "Unit"], body),
        "",
        *_rl_observation(task),
    ]


def _rl_observation(task: TaskSpec) -> list[str]:
    """The ``observation="rl"`` layout: what an RL library gets (``fuzzygym.envs.observation``)."""
    d = task.n_dof
    joints = task.plant_model.joint_names
    wrap = task.wrap or (False,) * d
    scale = velocity_scale(task)
    high = rl_observation_high(task)
    meanings = [f"{f} of `{j}`" for j in joints for f in ("cosine", "sine")]
    meanings += [f"error of `{j}` ({'modulo 2π' if w else 'as is'})" for j, w in zip(joints, wrap)]
    meanings += [f"velocity of `{j}` / {_num(s)} rad/s" for j, s in zip(joints, scale)]
    meanings += [f"velocity error of `{j}` / {_num(s)} rad/s" for j, s in zip(joints, scale)]
    units = ["", ""] * d + ["rad"] * d + [""] * (2 * d)
    if has_phase(task):
        meanings += ["cosine of the reference phase ω t", "sine of the reference phase ω t"]
        units += ["", ""]
    body = [
        [str(i), f"`{name}`: {meaning}", f"-{high[i]:.6g}", f"{high[i]:.6g}", unit]
        for i, (name, meaning, unit) in enumerate(zip(rl_observation_names(task), meanings, units))
    ]
    phase = (
        " and the reference's phase `cos(ω t), sin(ω t)`, which fixes the moving reference"
        if has_phase(task)
        else " (the reference is constant)"
    )
    return [
        f'With `observation="rl"`, for a reinforcement-learning library: an ndarray of shape'
        f" `({high.size},)`, the cosine and sine of each angle (as Acrobot gives them), the tracking"
        " error (position minus reference, wrapped into [-π, π) where the reward wraps it), the"
        " velocities and the velocity errors divided by the velocity scale"
        f" s = velocity_bound / {_num(VELOCITY_DIVISOR)} ({_list(scale, unit='rad/s')}){phase}."
        " It is Markov: with the time-invariant dynamics it fixes the next reward and observation."
        " Entries leave their box only once the state has diverged, and are then clipped into it"
        ' (NaN reads 0); `info["state"]` stays the physical state and the controllers read the'
        ' default `observation="state"`.',
        "",
        *_table(["Num", "Observation", "Min", "Max", "Unit"], body),
    ]


def _rewards(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    w = task.reward_weights()
    reach = task.reward_reach()
    w_a = task.action_weight or (0.0,) * plant.n_actuated
    wrap = task.wrap or (False,) * plant.n_dof
    body = []
    for j, name in enumerate(plant.joint_names):
        a = _num(w_a[plant.actuated.index(j)]) if j in plant.actuated else "-"
        error = "modulo 2π" if wrap[j] else "as is"
        body.append(
            [
                f"`{name}`",
                _num(w[j]),
                f"{_num(task.goal_position_tolerance[j])} rad",
                f"{_num(reach[j])} rad",
                a,
                error,
            ]
        )
    low, high = -sum(w_a) * task.control_period, (1 + task.success_bonus) * task.control_period
    return [
        "Each step of length `dt` earns",
        "`(Σ w_j (exp(-(e_j/g_j)²) + 1 - min(1, (e_j/E_j)²)) / 2 - Σ w_a a² + bonus · held) · dt`,",
        "where `e` is the position minus the reference, `a` the normalised action, `g` the goal tolerance (a"
        " bell that pays for precision), `E` the region's bound or π (a slope that reaches every state) and"
        f" `held` 1 on the steps where the goal region has been held for the last {_num(task.hold_time)} s"
        f" (never for passing through it); the bonus is {_num(task.success_bonus)} per second. The reward"
        f" lies in [{_num(low)}, {_num(high)}] and closeness is positive, so ending early never pays.",
        f"The step that diverges earns -{_num(task.divergence_penalty)} instead."
        + (f" {task.reward_note}" if task.reward_note else ""),
        "",
        *_table(["Joint", "w (normalised)", "g", "E", "w_a (its torque)", "position error"], body),
    ]


def _starting_state(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    spread = task.initial_spread or (0.0,) * plant.n_state
    body = []
    for i, name in enumerate(plant.state_names):
        position = i < plant.n_dof
        fmt = _angle if position else _num
        unit = "rad" if position else "rad/s"
        body.append([f"`{name}`", fmt(task.initial_state[i]), _num(spread[i]), unit])
    return [
        "`reset` draws each state uniformly from its nominal value ± its spread:",
        "",
        *_table(["State", "Nominal", "Spread (±)", "Unit"], body),
        "",
        '`reset(options={"state": [...]})` sets the state exactly. A state that is not'
        f" {plant.n_state} finite real numbers inside the observation's bounds raises `ValueError`, as do an"
        " `initial_state` or `initial_spread` whose draws could leave them, and a non-finite spread.",
    ]


def _episode_end(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    body = [
        [f"`{name}`", f"{_num(p)} rad", f"{_num(v)} rad/s"]
        for name, p, v in zip(plant.joint_names, task.goal_position_tolerance, task.goal_velocity_tolerance)
    ]
    return [
        f"- Truncation: at the horizon of {_num(task.horizon)} s ({task.horizon_steps} steps).",
        '- Termination: with `info["diverged"] = True` when the state turns non-finite or leaves the'
        " observation's bounds (the Min and Max of the Observation Space)"
        + (
            f'; with `info["left_region"] = True` when the error leaves the region |e| ≤'
            f" {_list(task.termination_error, unit='rad')} (as the reward takes it)."
            if task.termination_error is not None
            else "."
        ),
        f'- Success (`info["is_success"]` at the end): the last {_num(task.hold_time)} s were spent in the'
        " goal region, every joint within its tolerances:",
        "",
        *_table(["Joint", "Largest position error", "Largest velocity error"], body),
    ]


def _arguments(task: TaskSpec) -> list[str]:
    plant = task.plant_model
    unit = plant.torque_unit
    n = plant.n_dof
    state = list(task.initial_state)
    spread = task.initial_spread or (0.0,) * plant.n_state
    substeps = f"{MAX_SUBSTEPS:,}"
    rows = [
        ["`params`", "the plant's (below)", "plant parameters, a dict"],
        [
            "`horizon`",
            f"{_num(task.horizon)} s",
            "episode length: a whole number of control periods (to a relative 1e-9),"
            f" at most {MAX_EPISODE_STEPS:,} of them",
        ],
        ["`control_period`", f"{_num(task.control_period)} s", "how long each action is held"],
        ["`substeps`", str(task.substeps), f"RK4 substeps per control period, an integer in [1, {substeps}]"],
        ["`torque_limit`", _list(task.torque_limit, unit=unit), "per actuated joint: torque at action ±1"],
        [
            "`initial_state`",
            f"{_list(state[:n], _angle, 'rad')}; {_list(state[n:], unit='rad/s')}",
            "the nominal start: positions, then velocities",
        ],
        ["`initial_spread`", _list(spread), "half-widths of the uniform draw around it"],
        [
            "`termination_error`",
            _list(task.termination_error, unit="rad") if task.termination_error is not None else "`None`",
            "the region the episode ends outside (see Episode End); `None`: no region",
        ],
    ]
    if task.plant in PYMUNK_BUILDS:
        default = get_build(task.plant).default_substeps
        per_joint = "pymunk only: per joint (a number sets every joint),"
        rows += [
            ["`plant`", '`"analytic"`', '`"pymunk"`: the rigid-body build of `envs/pymunk_plants`'],
            ["`viscous_friction`", "none", f"{per_joint} {unit} per rad/s"],
            ["`coulomb_friction`", "none", f"{per_joint} {unit}"],
            ["`engine_substeps`", str(default), f"pymunk only: engine steps per period, in [1, {substeps}]"],
        ]
    else:
        rows.append(["`plant`", '`"analytic"`', f"the only engine: plant `{task.plant}` has no pymunk build"])
    rows.append(["`render_mode`", "`None`", '`"rgb_array"` renders frames'])
    rows.append(
        ["`observation`", '`"state"`', '`"rl"`: the observation for a reinforcement-learning library (above)']
    )
    lines = [
        "```python",
        f'gymnasium.make("{task.env_id}", params={{...}}, horizon=..., control_period=..., substeps=...,',
        "               torque_limit=..., initial_state=..., initial_spread=..., termination_error=...,",
        '               render_mode="rgb_array", observation="rl")',
        "```",
        "",
        *_table(["Argument", "Default", "Meaning"], rows),
        "",
        "Numbers may be Python or numpy scalars; a value outside its meaning raises `ValueError` naming it"
        " (for a horizon that is not a whole number of control periods, the message names the nearest"
        " valid ones).",
        "",
        f"Plant parameters (`params`) of `{plant.name}` and their defaults:",
        "",
    ]
    values = task.plant_params()
    body = []
    for f in dataclasses.fields(values):
        value = getattr(values, f.name)
        choices = f.metadata.get("choices")
        shown = f"`{value}`" if isinstance(value, str) else _num(value)
        meaning = f.metadata.get("meaning", "")
        if choices:
            meaning += "; one of " + ", ".join(f"`{c}`" for c in choices)
        body.append([f"`{f.name}`", shown, f.metadata.get("unit", ""), meaning])
    lines += _table(["Parameter", "Default", "Unit", "Meaning"], body)
    if values.presets:
        names = ", ".join(f"`{name}`" for name in values.presets)
        how = '`params={"preset": name, ...}`'
        lines += ["", f"Presets, whole parameter sets applied before the other parameters ({how}): {names}."]
    return lines


SECTIONS = {
    "Description": _description,
    "Action Space": _action_space,
    "Observation Space": _observation_space,
    "Rewards": _rewards,
    "Starting State": _starting_state,
    "Episode End": _episode_end,
    "Arguments": _arguments,
}


def render_task(task: TaskSpec) -> str:
    """One task's page, in the layout of Gymnasium's environment pages: a header table, then
    Description, Action Space, Observation Space, Rewards, Starting State, Episode End,
    Arguments and Version History."""
    lines = [f"## `{task.name}` — `{task.env_id}`", "", _code_fragments(task.description), "", *_header(task)]
    for title, section in SECTIONS.items():
        lines += ["", f"### {title}", "", *section(task)]
    lines += ["", "### Version History", "", task.version_history()]
    return "\n".join(lines) + "\n"


def render() -> str:
    parts = [
        "# Tasks\n",
        "\nGenerated by `python scripts/document_tasks.py` from `envs/tasks.py`; do not edit by hand.\n",
        ENGINES,
    ]
    parts += ["\n" + render_task(task) for task in TASKS.values()]
    return "".join(parts)
