"""Write docs/TASKS.md: every task's documentation, generated from the task registry.

python scripts/document_tasks.py          # rewrite docs/TASKS.md
python scripts/document_tasks.py --check  # exit 1 if docs/TASKS.md is out of date
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from fuzzygym.envs.task_docs import render

TARGET = Path(__file__).resolve().parents[2] / "docs" / "TASKS.md"


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--check", action="store_true", help="only check that the file is current")
    args = parser.parse_args()
    text = render()
    if args.check:
        current = TARGET.read_text() if TARGET.exists() else ""
        if current != text:
            print(f"{TARGET} is out of date: run python scripts/document_tasks.py", file=sys.stderr)
            return 1
        return 0
    TARGET.parent.mkdir(exist_ok=True)
    TARGET.write_text(text)
    print(f"wrote {TARGET}")
    return 0
