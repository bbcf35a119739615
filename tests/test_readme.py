"""Every Python snippet of the README and of the hand-written docs pages runs as written, each in
a fresh interpreter (docs/TASKS.md, generated from the registry, is checked by its own test)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

# Every test here runs a command in a subprocess.
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted(p for p in (ROOT / "docs").glob("*.md") if p.name != "TASKS.md")]
SNIPPETS = [
    snippet for page in PAGES for snippet in re.findall(r"```python\n(.*?)```", page.read_text(), flags=re.S)
]


def test_the_readme_has_snippets():
    assert re.search(r"```python\n", (ROOT / "README.md").read_text()) and len(SNIPPETS) >= 4


@pytest.mark.parametrize("index", range(len(SNIPPETS)))
def test_readme_snippet_runs_as_written(index, tmp_path):
    # A fresh interpreter outside the checkout: a snippet may not lean on an import made by an
    # earlier snippet, a test, or the repository's folders being on the path.
    result = subprocess.run(
        [sys.executable, "-c", SNIPPETS[index]], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    failure = f"README snippet {index} failed:\n{SNIPPETS[index]}\n{result.stderr[-3000:]}"
    assert result.returncode == 0, failure
