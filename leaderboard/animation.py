"""Controllers side by side as an animation: the same task, one panel per controller.

Each panel is the environment's own ``rgb_array`` frame (:func:`fuzzygym.envs.env.render_copy`)
of one closed-loop episode, the controller resolved by the leaderboard's protocol (``paper``,
``tuned``, ``trained`` or a file), captioned with its name, its parameter set and the time. The
frames are sampled at ``fps`` (the episode's control period is finer) and written as a looping
GIF with Pillow.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from fuzzygym import controllers
from fuzzygym.controllers.adapter import torque_to_action
from fuzzygym.envs.env import FuzzyGymEnv
from fuzzygym.envs.tasks import get_task
from fuzzygym.leaderboard.protocol import resolve

PANEL = 280  # pixels per side of each panel


def episode_frames(
    controller: str, task: str, params: str, seconds: float, fps: float, seed: int = 0
) -> list[np.ndarray]:
    """RGB frames ``(H, W, 3)`` uint8 of one episode of ``controller`` (``params``: paper, tuned,
    trained or a path) on ``task``, ``fps`` per simulated second for ``seconds`` (or until the
    episode ends; the last frame is then held)."""
    spec = get_task(task)
    _name, values, _ = resolve(controller, spec.name, params)
    ctrl = controllers.make(controller, spec, values)
    env = FuzzyGymEnv(spec, render_mode="rgb_array")
    limit = np.asarray(spec.torque_limit, dtype=np.float64)
    every = max(1, round(1.0 / (fps * spec.control_period)))
    steps = min(spec.horizon_steps, round(seconds / spec.control_period))
    ctrl.reset(seed)
    obs, _ = env.reset(seed=seed)
    frames = [env.render()]
    for step in range(1, steps + 1):
        obs, _, terminated, truncated, _ = env.step(torque_to_action(ctrl.act(obs), limit))
        if step % every == 0:
            frames.append(env.render())
        if terminated or truncated:
            break
    wanted = steps // every + 1
    return frames + [frames[-1]] * (wanted - len(frames))


def side_by_side(
    entries: Sequence[tuple[str, str]], task: str, seconds: float = 4.0, fps: float = 25.0, seed: int = 0
) -> list[Image.Image]:
    """One image per sampled instant: a captioned panel per ``(controller, params)`` entry."""
    runs = [episode_frames(c, task, p, seconds, fps, seed) for c, p in entries]
    images = []
    for k in range(len(runs[0])):
        canvas = Image.new("RGB", (PANEL * len(runs), PANEL + 24), "white")
        draw = ImageDraw.Draw(canvas)
        for i, ((controller, params), frames) in enumerate(zip(entries, runs)):
            panel = Image.fromarray(frames[k]).resize((PANEL, PANEL), Image.Resampling.LANCZOS)
            canvas.paste(panel, (i * PANEL, 24))
            draw.text((i * PANEL + 6, 5), f"{controller} ({params})", fill="black")
        draw.text((PANEL * len(runs) - 64, 5), f"t = {k / fps:4.2f} s", fill="black")
        images.append(canvas.quantize(colors=64))
    return images


def save_gif(images: Sequence[Image.Image], path: str | Path, fps: float = 25.0) -> Path:
    """``images`` as a looping GIF at ``fps`` frames per second."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    first, *rest = images
    first.save(path, save_all=True, append_images=rest, duration=round(1000 / fps), loop=0, optimize=True)
    return path
