"""Animate controllers side by side on one task, as a GIF from the environments' rgb_array frames.

    python scripts/animate.py --task pendubot-swingup \\
        --controller pendubot-fuzzy:tuned --controller energy-lqr:paper
    python scripts/animate.py --task pendubot-swingup --controller pendubot-fuzzy:tuned \\
        --controller energy-lqr:paper --seconds 4 --out docs/leaderboard/swingup.gif

Each ``--controller NAME:PARAMS`` is a controller and its parameter set as the leaderboard names
them (``paper``, ``tuned``, ``trained`` for a learned policy, or a file). Episodes start from the
task's seed-``--seed`` state (``fuzzygym.leaderboard.animation``).
"""

from __future__ import annotations

import argparse

from fuzzygym.leaderboard.animation import save_gif, side_by_side


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--task", required=True, help="task name, e.g. pendubot-swingup")
    parser.add_argument(
        "--controller", action="append", required=True, metavar="NAME:PARAMS", help="one panel (repeatable)"
    )
    parser.add_argument("--seconds", type=float, default=4.0, help="simulated seconds (default 4)")
    parser.add_argument("--fps", type=float, default=25.0, help="frames per simulated second (default 25)")
    parser.add_argument("--seed", type=int, default=0, help="episode seed (default 0)")
    parser.add_argument("--out", default="docs/leaderboard/animation.gif", help="the GIF to write")
    args = parser.parse_args(argv)
    entries = []
    for entry in args.controller:
        name, _, params = entry.partition(":")
        entries.append((name, params or "paper"))
    if not args.seconds > 0 or not args.fps > 0:
        parser.error(f"--seconds {args.seconds} and --fps {args.fps} must be > 0")

    try:
        images = side_by_side(entries, args.task, args.seconds, args.fps, args.seed)
    except ValueError as error:
        parser.error(str(error))
    path = save_gif(images, args.out, args.fps)
    print(f"wrote {path} ({len(images)} frames, {path.stat().st_size / 1e6:.2f} MB)")
    return 0
