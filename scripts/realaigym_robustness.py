"""RealAIGym's robustness_v2 (Pendubot, design C.1) of one controller, beside the published board.

    python scripts/realaigym_robustness.py --controller energy-lqr
    python scripts/realaigym_robustness.py --controller pendubot-fuzzy --params my_set.yaml
    python scripts/realaigym_robustness.py --controller energy-lqr --seed 3 --json

Runs the protocol's 722 episodes as batched rollouts
(:func:`fuzzygym.leaderboard.realaigym_robustness.robustness_v2`) and prints the six category
scores and the overall score in the published board's columns, the controller ranked among the
board's entries (read from real_ai_gym_leaderboard, the commit and file printed under the
table). ``--json`` prints the whole result (per-level successes included) as JSON instead.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")  # before numpy loads its BLAS

from fuzzygym.leaderboard import realaigym_robustness as rr  # noqa: E402


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        description="RealAIGym robustness_v2 score of a controller on realaigym-pendubot (design C.1)"
    )
    parser.add_argument("--controller", required=True, help="controller name (e.g. energy-lqr)")
    parser.add_argument("--params", default=None, help="a parameter file (YAML/JSON); default: the paper set")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise and perturbation draws (>= 0)")
    parser.add_argument("--task", default="realaigym-pendubot", help="task (default realaigym-pendubot)")
    parser.add_argument("--json", action="store_true", help="print the whole result as JSON")
    return parser


def board_table(result: rr.RobustnessResult) -> str:
    """The board's columns, best first, with the evaluated controller among the published rows."""
    ours = {
        "controller": f"{result.controller} (this run)",
        "percent": tuple(100.0 * result.categories[name] for name in rr.CATEGORIES),
        "score": result.score,
    }
    published = [
        {"controller": entry["controller"], "percent": rr.published_percent(entry), "score": entry["score"]}
        for entry in rr.PUBLISHED.entries
    ]
    rows = sorted([*published, ours], key=lambda row: -row["score"])
    titles = ["Controller", *(rr.BOARD_COLUMNS[name] for name in rr.CATEGORIES), "Overall"]
    width = max(len(row["controller"]) for row in rows)
    lines = ["  ".join([titles[0].ljust(width), *titles[1:]])]
    for row in rows:
        cells = [f"{value:>{len(title)}.1f}" for value, title in zip(row["percent"], titles[1:-1])]
        lines.append("  ".join([row["controller"].ljust(width), *cells, f"{row['score']:>7.3f}"]))
    board = rr.PUBLISHED
    lines.append(f"published: {board.repo}@{board.commit[:7]} {board.file}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        result = rr.robustness_v2(args.controller, args.task, args.params, seed=args.seed)
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.json:
        payload: dict[str, Any] = result.as_dict()
        board = rr.PUBLISHED
        payload["published"] = {
            "source": {"repo": board.repo, "commit": board.commit, "file": board.file},
            "board": [dict(entry) for entry in board.entries],
        }
        print(json.dumps(payload, indent=1))
        return 0
    print(
        f"RealAIGym robustness_v2: {result.controller} on {result.task}, seed {result.seed}:"
        f" {result.episodes} episodes in {result.seconds:.1f} s"
    )
    for name in rr.CATEGORIES:
        print(f"  {rr.BOARD_COLUMNS[name]:26s} {100.0 * result.categories[name]:6.1f}")
    print(f"  {'Overall Robustness Score':26s} {result.score:8.3f}")
    print()
    print(board_table(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
