"""RealAIGym's robustness board of one controller, beside the published board: robustness_v2
(design C.1, ``realaigym-pendubot``, the default) or the archived robustness_v1 (design A.0,
``--task realaigym-pendubot-a0``).

    python scripts/realaigym_robustness.py --controller energy-lqr
    python scripts/realaigym_robustness.py --controller pendubot-fuzzy --params my_set.yaml
    python scripts/realaigym_robustness.py --controller energy-lqr --seed 3 --json

Runs the protocol's 722 episodes as batched rollouts
(:func:`fuzzygym.evaluation.realaigym_robustness.robustness_v2`) and prints the six category
scores and the overall score in the published board's columns, the controller ranked among the
board's entries (read from real_ai_gym_leaderboard, the commit and file printed under the
table). ``--json`` prints the whole result (per-level successes included) as JSON instead.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from fuzzygym.envs.tasks import get_task
from fuzzygym.evaluation import realaigym_robustness as rr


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


def board_table(result: rr.RobustnessResult, board: rr.RobustnessBoard) -> str:
    """The board's columns, best first, with the evaluated controller among the published rows."""
    ours = {
        "controller": f"{result.controller} (this run)",
        "percent": tuple(100.0 * result.categories[name] for name in board.categories),
        "score": result.score,
    }
    published = [
        {
            "controller": entry["controller"],
            "percent": rr.published_percent(entry, board.categories),
            "score": entry["score"],
        }
        for entry in board.published.entries
    ]
    rows = sorted([*published, ours], key=lambda row: -row["score"])
    titles = ["Controller", *(rr.BOARD_COLUMNS[name] for name in board.categories), "Overall"]
    width = max(len(row["controller"]) for row in rows)
    lines = ["  ".join([titles[0].ljust(width), *titles[1:]])]
    for row in rows:
        cells = [f"{value:>{len(title)}.1f}" for value, title in zip(row["percent"], titles[1:-1])]
        lines.append("  ".join([row["controller"].ljust(width), *cells, f"{row['score']:>7.3f}"]))
    source = board.published
    lines.append(f"published: {source.repo}@{source.commit[:7]} {source.file}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        board = rr.board_for(get_task(args.task))
        if board is None:
            raise ValueError(f"task {args.task!r} is on no RealAIGym robustness board's design")
        result = rr.robustness_v2(
            args.controller, args.task, args.params, seed=args.seed, protocol=board.protocol
        )
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.json:
        payload: dict[str, Any] = result.as_dict()
        source = board.published
        payload["published"] = {
            "source": {"repo": source.repo, "commit": source.commit, "file": source.file},
            "board": [dict(entry) for entry in source.entries],
        }
        print(json.dumps(payload, indent=1))
        return 0
    print(
        f"RealAIGym {board.name}: {result.controller} on {result.task}, seed {result.seed}:"
        f" {result.episodes} episodes in {result.seconds:.1f} s"
    )
    for name in board.categories:
        print(f"  {rr.BOARD_COLUMNS[name]:26s} {100.0 * result.categories[name]:6.1f}")
    print(f"  {'Overall Robustness Score':26s} {result.score:8.3f}")
    print()
    print(board_table(result, board))
    return 0
