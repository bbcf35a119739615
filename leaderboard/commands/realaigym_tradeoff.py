"""The fast-against-robust trade-off on realaigym-pendubot: front, validation, choice, ablation.

    python scripts/realaigym_tradeoff.py --storage sqlite:///runs/tradeoff/tradeoff.db \\
        --study tradeoff/stage1 --study tradeoff/stage2 --min-v2 0.60

Reads multi-objective studies of ``tune.py --objectives v2,robustness_v2`` (their commands are
in the written record), takes their joint front, scores each front set's robustness_v2 on the
board's draws (seed 0) and on a validation seed's (1), chooses the most robust on the
validation draws among the sets with v2 >= ``--min-v2``, switches each of its options off in
turn (the ablation) and writes the record (``tuned/realaigym-pendubot/tradeoff/record.yaml``)
and the chosen set beside it (``tradeoff/pendubot-fuzzy.yaml``, the board's ``tradeoff`` row).
The logic is :mod:`fuzzygym.leaderboard.tradeoff`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from fuzzygym.leaderboard import tradeoff


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--storage", required=True, help="the studies' Optuna storage URL")
    parser.add_argument("--study", action="append", required=True, help="a study's name (repeatable)")
    parser.add_argument("--min-v2", type=float, default=0.60, help="the choice's least v2 score")
    parser.add_argument("--commands", default=None, help="a file of the commands that ran the studies")
    parser.add_argument("--out", default=str(tradeoff.record_path()), help="where the record goes")
    args = parser.parse_args(argv)
    try:
        record = tradeoff.build_record(args.storage, args.study, args.min_v2)
    except ValueError as error:
        print(f"realaigym_tradeoff.py: error: {error}", file=sys.stderr)
        return 2
    if args.commands:
        record["commands"] = Path(args.commands).read_text().strip().splitlines()
    out, target = tradeoff.write(record, args.out)
    chosen = record["chosen"]
    print(f"front: {len(record['front'])} sets; chosen {chosen}")
    for row in record["ablation"]:
        print(
            f"  {row['variant']:>22}: v2 {row['v2']:.3f}, robustness_v2 {row['robustness_v2']:.3f}"
            f" (validation {row['validation']:.3f})"
        )
    print(f"wrote {out} and {target}")
    return 0
