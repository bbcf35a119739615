"""Every command-line script starts: its imports resolve (scripts/leaderboard.py shares its
name with the leaderboard package, so a script that let its own folder shadow the package
would fail here) and its --help reads."""

import argparse
import dataclasses
import os
import subprocess
import sys
from pathlib import Path

import pytest

SCRIPTS = sorted((Path(__file__).resolve().parent.parent / "scripts").glob("*.py"))


@pytest.mark.slow
@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_script_help(script):
    result = subprocess.run(
        [sys.executable, str(script), "--help"],
        capture_output=True,
        text=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert "usage:" in result.stdout


@pytest.mark.slow
def test_tune_imports_the_leaderboard_package_not_the_script():
    script = SCRIPTS[0].parent / "tune.py"  # validates its arguments through tuners -> leaderboard
    result = subprocess.run(
        [sys.executable, str(script), "--trials", "0"],
        capture_output=True,
        text=True,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
        timeout=120,
    )
    assert "cannot import name" not in result.stderr and result.returncode == 2, result.stderr


# --- one source of defaults: each command's options are its dataclasses' fields ---------------


def subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(actions[0].choices) if actions else {}


def option_dests(parser: argparse.ArgumentParser) -> set[str]:
    skip = (argparse._HelpAction, argparse._SubParsersAction)
    return {a.dest for a in parser._actions if not isinstance(a, skip)}


def commands(command_module):
    """Each command: (name, parser, its dataclasses, arguments its required options need, the
    fields that are deliberately not options); ``command_module``: conftest's fixture."""
    from fuzzygym.baselines.optimize import OptimizeConfig
    from fuzzygym.baselines.train import TrainCommand, TrainConfig
    from fuzzygym.leaderboard.cli_config import SUBCOMMANDS, BoardOptions
    from fuzzygym.tuners.config import TuneConfig, TuneOutput

    tune = command_module("tune").build_parser()
    yield "tune.py", tune, (TuneConfig, TuneOutput), [], {"progress"}
    train = command_module("train_baseline").build_parser()
    not_options = {"overrides", "checkpoints", "run_dir", "score", "command", "train", "evaluations"}
    yield (
        "train_baseline.py",
        train,
        (TrainConfig, TrainCommand, OptimizeConfig),
        ["--task", "x"],
        not_options,
    )
    board = command_module("leaderboard").build_parser()
    yield "leaderboard.py", board, (BoardOptions,), [], set()
    required = {"evaluate": ["--task", "x", "--controller", "y"]}
    assert set(subparsers(board)) == set(SUBCOMMANDS)
    for name, sub in subparsers(board).items():
        yield f"leaderboard.py {name}", sub, (SUBCOMMANDS[name][0],), required.get(name, []), set()


def test_every_option_is_a_field_with_the_fields_default(command_module):
    from fuzzygym.envs.cli_args import default_of, flag_of, options, values

    seen = []
    for name, parser, classes, required, not_options in commands(command_module):
        seen.append(name)
        fields = [f for cls in classes for f in options(cls)]
        everything = {f.name for cls in classes for f in dataclasses.fields(cls)}
        # every field is an option or deliberately not one; the parser has no option without a field
        assert everything - {f.name for f in fields} == not_options, name
        assert option_dests(parser) - {"command"} == {f.name for f in fields}, name
        args = parser.parse_args(required + (["show"] if name == "leaderboard.py" else []))
        for cls in classes:
            parsed = values(cls, args)
            for f in options(cls):
                action = parser._option_string_actions[flag_of(f)]
                assert action.dest == f.name, (name, f.name)
                default = default_of(f)
                if default is dataclasses.MISSING:
                    assert action.required, (name, f.name)
                    continue
                # not given, the option is the field's default (through its conversion, if any)
                assert parsed[f.name] == default, (name, f.name, parsed[f.name], default)
                if "convert" not in f.metadata:
                    assert parser.get_default(f.name) == default, (name, f.name)
    assert len(seen) == 6


def test_help_shows_the_dataclass_defaults(command_module):
    from fuzzygym.tuners.config import TuneConfig

    assert TuneConfig().trials == 150  # README: `make tune` runs 150 trials
    for name, parser, _, _, _ in commands(command_module):
        text = parser.format_help()
        for action in parser._actions:
            if action.help and "%(default)s" in action.help:
                assert f"(default: {action.default})" in " ".join(text.split()), (name, action.dest)
    assert "(default: 150)" in command_module("tune").build_parser().format_help()
