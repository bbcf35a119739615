"""scripts/tuned_recheck.py: the studies behind the shipped tuned sets repeat through today's
tuner, and a table that does not is reported cell by cell."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest
import yaml

from fuzzygym.tuned import SHIPPED_TUNED_DIR

# How closely a re-run must repeat the shipped table, relative, per cell. Measured on this AMD
# EPYC (AVX2), which ran the shipped studies: the first 50 trials of dr106-step/fpid repeat to the
# bit, also with numba compiling for a generic x86-64 and numpy's AVX2 paths off
# (NUMBA_CPU_NAME=generic NPY_DISABLE_CPU_FEATURES=X86_V3); no AVX-512 machine was at hand. Every
# plant parameter nudged by 1 and by 4 ulps (a bias at every step, where another CPU's libm gives
# other last bits in some) moved the cells by at most 2.4e-7 and 1.5e-7, the same trials asked;
# 1e-6 is 4x that. The tampered cell below (1e-5) is caught.
RTOL = 1e-6


@pytest.mark.slow
def test_the_shipped_dr106_fpid_study_repeats_its_first_two_batches(tmp_path, command_module):
    """The base set, TPE's 24 random start-up trials and one batch it asked with a constant
    liar: 50 trials, each on the nominal plant and 48 worlds, against the shipped table."""
    shipped = SHIPPED_TUNED_DIR / "dr106-step" / "fpid.yaml"
    result = command_module("tuned_recheck").recheck(shipped, 50, RTOL, tmp_path)
    # number, state, value_0, periods, its 13 parameters and 54 metrics
    assert result["rows"] == 50 and result["cells"] == 50 * 71
    assert result["matches"], result["beyond"]


def _shipped_copy(folder: Path) -> Path:
    """The shipped dr106-step/fpid set and trials table copied into ``folder``; their folder."""
    target = folder / "dr106-step"
    target.mkdir(parents=True)
    for name in ("fpid.yaml", "fpid.trials.csv"):
        shutil.copy(SHIPPED_TUNED_DIR / "dr106-step" / name, target / name)
    return target


def _tampered_copy(folder: Path, line: int, column: str, factor: float) -> str:
    """:func:`_shipped_copy` with one cell of the table scaled; the cell's shipped text."""
    target = _shipped_copy(folder)
    with (target / "fpid.trials.csv").open(newline="") as handle:
        rows = list(csv.reader(handle))
    index = rows[0].index(column)
    original = rows[line - 1][index]
    rows[line - 1][index] = repr(float(original) * factor)
    with (target / "fpid.trials.csv").open("w", newline="") as handle:
        csv.writer(handle).writerows(rows)
    return original


def test_a_cell_that_differs_is_named_and_a_tolerance_admits_it(tmp_path, capsys, command_module):
    script = command_module("tuned_recheck")
    original = _tampered_copy(tmp_path / "tuned", 4, "metric:itae", 1 + 1e-5)
    args = ["--tuned", str(tmp_path / "tuned"), "--only", "dr106-step/fpid", "--trials", "5"]
    assert script.main([*args, "--rtol", str(RTOL)]) == 1
    out = capsys.readouterr().out
    assert f"dr106-step/fpid: line 4, metric:itae: shipped '{float(original) * (1 + 1e-5)!r}', re-run" in out
    assert f"'{original}'" in out  # the re-run gives the shipped value back
    assert script.main([*args, "--rtol", "1e-4", "--json"]) == 0
    (result,) = json.loads(capsys.readouterr().out)
    assert result["differing"] == 1 and result["worst"] == pytest.approx(1e-5, rel=1e-3)


def test_sets_without_a_trials_table_are_skipped_and_bad_input_is_named(tmp_path, capsys, command_module):
    script = command_module("tuned_recheck")
    unreadable, garbled = tmp_path / "unreadable", tmp_path / "garbled"
    (_shipped_copy(unreadable) / "fpid.yaml").write_text("task: [dr106-step\n")
    (_shipped_copy(garbled) / "fpid.yaml").write_text("command: python scripts/tune.py --trials many\n")
    assert script.main(["--only", "realaigym-pendubot/pendubot-fuzzy", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == [
        {"set": "realaigym-pendubot/pendubot-fuzzy", "skipped": "no trials table"}
    ]
    for argv, message in (
        (["--tuned", str(unreadable), "--only", "dr106-step/fpid"], "cannot be read"),
        (["--tuned", str(garbled), "--only", "dr106-step/fpid"], "does not parse as tune.py's"),
        (["--trials", "0"], "--trials 0: give at least 1"),
        (["--rtol", "nan"], "--rtol nan: give a finite number >= 0"),
        (["--only", "dr106-step/nothing"], "--only dr106-step/nothing: no such shipped set"),
    ):
        assert script.main(argv) == 2
        assert message in capsys.readouterr().err


def test_a_chain_of_studies_records_what_it_cost_in_the_sets_file(tmp_path, capsys, command_module):
    """--record-cost on a set without a trials table: its tune.py command is re-run in a fresh
    folder and its periods and CPU-seconds go into the file, its comments kept; the top-level
    keys only where the re-run saved the shipped parameters."""
    script = command_module("tuned_recheck")
    folder = tmp_path / "tuned" / "hpend-step"
    folder.mkdir(parents=True)
    path = folder / "fpd.yaml"
    command = "python scripts/tune.py --task hpend-step --controller fpd --trials 3 --seed 4"
    text = "# a note on the set\ntask: hpend-step\ntrials: 3\ntrial_seconds: 1.0\n"
    text += f"params:\n  Emax: 1.0\ncommand: {command}\n"
    path.write_text(text)
    other = script.record_chain(path, tmp_path / "run-1")
    saved = path.read_text()
    assert saved.startswith("# a note on the set\ntask: hpend-step\n")
    data = yaml.safe_load(saved)
    (study,) = data["making_cost"]["studies"]
    assert study["trials"] == 3 and study["simulated_periods"] == other["simulated_periods"] > 0
    assert data["making_cost"]["reproduced"] is False and "simulated_periods" not in data
    # with the parameters the study saves, the same command reproduces the set
    run = yaml.safe_load((tmp_path / "run-1" / "runs" / "tuned" / "hpend-step" / "fpd.yaml").read_text())
    path.write_text(text.replace("params:\n  Emax: 1.0\n", yaml.safe_dump({"params": run["params"]})))
    same = script.record_chain(path, tmp_path / "run-2")
    data = yaml.safe_load(path.read_text())
    assert same["reproduced"] and data["making_cost"]["reproduced"] is True
    assert data["simulated_periods"] == other["simulated_periods"] == run["simulated_periods"]
    assert list(data)[:5] == ["task", "trials", "trial_seconds", "simulated_periods", "cpu_seconds"]
    assert script.main(["--tuned", str(tmp_path / "tuned"), "--record-cost"]) == 0
    assert json.loads(capsys.readouterr().out)[0]["set"] == "hpend-step/fpd"
