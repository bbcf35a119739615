"""Command-line options from dataclass fields: each default and help text is written once, on
the field, and the scripts' argparse parsers are built from the fields (as CleanRL's ``Args``).

    @dataclass
    class Config:
        trials: int = option(150, "finished trials (default: %(default)s)", type=int, group="how to run")
        search: list[str] = option([], "comma-separated subset", flag="--params", cli_default=None,
                                   convert=lambda text: text.split(",") if text else [])

    add_options(parser, Config)
    config = Config(**values(Config, parser.parse_args()))

A field's metadata says how it appears on the command line: ``help``; ``flag`` (default
``--<name>`` with dashes); argparse's ``type``, ``choices``, ``metavar`` and ``action``; ``group``,
the title of the argument group it belongs to; ``cli_default`` and ``convert`` for an option whose
command-line form differs from the field's value (``convert(cli_default)`` is the field's
default; ``convert`` raises ``ValueError`` with a one-line message). A field without ``help``
metadata is not an option. A field without a default is a required option. The option's
``dest`` is the field's name.

This module lives in ``fuzzygym.envs``, the layer every other package imports, so the tuners,
baselines and leaderboard all build their command lines with it without an import cycle.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from collections.abc import Callable, Iterator
from typing import Any

_NO_CLI_DEFAULT = object()


def option(
    default: Any = dataclasses.MISSING,
    help: str = "",
    *,
    flag: str | None = None,
    type: Callable[[str], Any] | None = None,
    choices: tuple[Any, ...] | None = None,
    metavar: str | None = None,
    action: str | None = None,
    group: str | None = None,
    cli_default: Any = _NO_CLI_DEFAULT,
    convert: Callable[[Any], Any] | None = None,
) -> Any:
    """A dataclass field that is also a command-line option. A mutable default (list, dict) is
    copied for each instance (the field gets a ``default_factory``)."""
    metadata: dict[str, Any] = {"help": help}
    for key, value in (
        ("flag", flag),
        ("type", type),
        ("choices", choices),
        ("metavar", metavar),
        ("action", action),
        ("group", group),
        ("convert", convert),
    ):
        if value is not None:
            metadata[key] = value
    if cli_default is not _NO_CLI_DEFAULT:
        metadata["cli_default"] = cli_default
    if isinstance(default, (list, dict, set)):
        return dataclasses.field(default_factory=lambda: default.copy(), metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def options(cls: type) -> Iterator[dataclasses.Field]:
    """The fields of dataclass ``cls`` that are command-line options, in order."""
    return (f for f in dataclasses.fields(cls) if "help" in f.metadata)


def default_of(f: dataclasses.Field) -> Any:
    """The field's default value (``dataclasses.MISSING`` when it has none)."""
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return f.default


def flag_of(f: dataclasses.Field) -> str:
    return f.metadata.get("flag") or "--" + f.name.replace("_", "-")


def add_options(parser: argparse.ArgumentParser, *classes: type) -> None:
    """Add an option to ``parser`` for every option field of ``classes``, in order, inside the
    argument group its metadata names (groups are created in the order they first appear)."""
    groups: dict[str, Any] = {}
    for cls in classes:
        for f in options(cls):
            meta = f.metadata
            title = meta.get("group")
            target: Any = parser
            if title is not None:
                if title not in groups:
                    groups[title] = parser.add_argument_group(title)
                target = groups[title]
            kwargs: dict[str, Any] = {"dest": f.name, "help": meta["help"] or None}
            for key in ("type", "choices", "metavar", "action"):
                if key in meta:
                    kwargs[key] = meta[key]
            if meta.get("action") in (None, "append") and "metavar" not in meta and "choices" not in meta:
                kwargs["metavar"] = flag_of(f).lstrip("-").replace("-", "_").upper()  # --params PARAMS
            default = default_of(f)
            if default is dataclasses.MISSING:
                kwargs["required"] = True
            else:
                kwargs["default"] = meta.get("cli_default", default)
            target.add_argument(flag_of(f), **kwargs)


def values(cls: type, args: argparse.Namespace) -> dict[str, Any]:
    """The option fields of ``cls`` from parsed ``args``, each through its ``convert`` (which may
    raise ``ValueError``), in field order: keyword arguments for ``cls``."""
    result = {}
    for f in options(cls):
        value = getattr(args, f.name)
        convert = f.metadata.get("convert")
        result[f.name] = convert(value) if convert is not None else value
    return result


# --- argparse types whose messages name the option and the value ------------------------------


def integer(name: str, low: int, high: int | None = None) -> Callable[[str], int]:
    """An argparse type: an integer in [low, high); the message names the option and value."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r} is not an integer") from None
        if value < low or (high is not None and value >= high):
            top = high if high is None or high < 2**31 else "2**32"
            bounds = f">= {low}" if high is None else f"in [{low}, {top})"
            raise argparse.ArgumentTypeError(f"{name} = {text} must be an integer {bounds}")
        return value

    return parse


def seconds(text: str) -> float:
    """An argparse type: a finite number of seconds > 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text} must be a finite number of seconds > 0")
    return value


def comma_list(flag: str) -> Callable[[str | None], list[str]]:
    """A ``convert``: a comma-separated option as a list (``[]`` when not given); given but with
    an empty entry (``''``, ``a,,b``) is a ``ValueError`` naming ``flag``."""

    def convert(text: str | None) -> list[str]:
        if text is None:
            return []
        items = [item.strip() for item in text.split(",")]
        if not all(items):
            raise ValueError(f"{flag} {text!r} has an empty entry")
        return items

    return convert


class OneLineParser(argparse.ArgumentParser):
    """argparse's errors without the usage block: ``<prog>: error: ...`` and exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")
