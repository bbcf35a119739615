"""Smoke test of scripts/reproduce.py: one cheap figure into a temporary folder."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "reproduce.py"


def load_script():
    spec = importlib.util.spec_from_file_location("reproduce", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["reproduce"] = module
    spec.loader.exec_module(module)
    return module


def test_one_cheap_figure_writes_a_png(tmp_path):
    reproduce = load_script()
    assert "000-fig4.8" in reproduce.FIGURES
    results = reproduce.run_figures(["000-fig4.8"], tmp_path, progress=False)
    png = tmp_path / "000-fig4.8.png"
    assert png.is_file() and png.stat().st_size > 1000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    metrics = results["000-fig4.8"]
    assert "skipped" not in metrics
    # The FPD's QCEA peaks near Table 4.1's 4.1 on the unit step.
    assert 3.0 < metrics["peak_qcea"] < 5.0


def test_delay_fifo_applies_torques_late():
    reproduce = load_script()

    class Echo:
        task = None

        def reset(self, seed=None):
            pass

        def act(self, observation):
            return observation[:1] * 1.0

    import numpy as np

    from fuzzygym.envs.tasks import get_task

    Echo.task = get_task("hpend-step")
    delayed = reproduce.DelayedController(Echo(), 2)
    delayed.reset(0)
    applied = [float(delayed.act(np.array([k, 0.0, 0.0, 0.0]))[0]) for k in range(1, 6)]
    assert applied == [0.0, 0.0, 1.0, 2.0, 3.0]
