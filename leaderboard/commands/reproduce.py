"""Regenerate the seeds' experiments as PNG plots (docs/figures/), one function per figure.

    python scripts/reproduce.py                      # every figure into docs/figures/
    python scripts/reproduce.py --only 000-fig4.5    # one figure (comma-separate for several)
    python scripts/reproduce.py --out /tmp/figs --metrics /tmp/figs/metrics.json
    python scripts/reproduce.py --list               # the figure names

The figures live in ``fuzzygym.leaderboard.reproduction`` (one module per seed); this is the
command line over them. ``--metrics`` writes the numbers read off the traces to JSON, and the
run ends with a table of them. docs/REPRODUCTION.md compares them with the theses.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from fuzzygym.leaderboard.reproduction import FIGURES, run_figures

DEFAULT_OUT = Path(__file__).resolve().parents[2] / "docs" / "figures"

# The numbers of a per-controller entry worth a glance in the closing table (all are in JSON).
SUMMARY_KEYS = (
    "final",
    "overshoot_pct",
    "sse",
    "late_p2p",
    "success",
    "diverged",
    "caught",
    "catch_time_s",
    "elbow_turns",
    "runs",
    "max_abs_err_q1_last5s",
)


def _formatted(key: str, value: Any) -> str:
    return f"{key}={value:.3g}" if isinstance(value, float) else f"{key}={value}"


def summary_line(name: str, numbers: dict[str, Any]) -> str:
    """One line of the closing table: a figure's headline numbers."""
    parts = []
    for key, value in numbers.items():
        if isinstance(value, dict):
            picked = [_formatted(k, value[k]) for k in SUMMARY_KEYS if value.get(k) is not None]
            parts.append(f"{key}: " + " ".join(picked))
        elif key not in ("wall_s", "ours_every_0.1s"):
            parts.append(_formatted(key, value))
    return f"{name:12s} ({numbers.get('wall_s', 0):.1f} s) " + " | ".join(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--only",
        action="append",
        default=None,
        metavar="NAME",
        help="figure name(s) to draw, comma-separated or repeated (see --list)",
    )
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="output folder (default docs/figures)")
    parser.add_argument("--metrics", type=Path, default=None, help="also write the numbers as JSON here")
    parser.add_argument("--list", action="store_true", help="list the figure names and exit")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.list:
        for spec in FIGURES.values():
            print(f"{spec.name:12s} {spec.title}")
        return 0
    names = [name.strip() for chunk in (args.only or []) for name in chunk.split(",") if name.strip()]
    start = time.perf_counter()
    try:
        results = run_figures(names, args.out, progress=not args.no_progress)
    except ValueError as error:
        parser.error(str(error))
    total = time.perf_counter() - start
    print()
    for name, numbers in results.items():
        print(summary_line(name, numbers))
    print(f"\n{len(results)} figure(s) written to {args.out}, {total:.1f} s wall")
    if args.metrics:
        args.metrics.parent.mkdir(parents=True, exist_ok=True)
        args.metrics.write_text(
            json.dumps({"wall_s": round(total, 1), "figures": results}, indent=1, default=float)
        )
    return 0
