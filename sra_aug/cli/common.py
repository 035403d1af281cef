"""Shared pieces of the CLI: the app, the error guard, stderr printing, --set parsing."""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable
from typing import Any

import typer

from sra_aug import __version__
from sra_aug.errors import SraError

app = typer.Typer(
    name="sra",
    help="Systematic fault augmentation of multi-physical system models.\n\n"
    "Example: sra augment examples/models/drivetrain_brake.yaml --domains mech,hydr -o aug.yaml",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        print(f"sra {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    """Systematic fault augmentation of multi-physical system models."""


#: ``--model``: the class to read from a Modelica source (docs/modelica.md).
MODEL_CLASS = typer.Option(None, "--model", help="Model class to read from a Modelica source (.mo or package "
                           "folder): its full or trailing name; default: the only model in it.")


def eprint(*parts: Any) -> None:
    """Print a message to stderr (stdout is reserved for results and --json)."""
    print(*parts, file=sys.stderr)


def print_json(data: Any) -> None:
    """Print JSON (only) to stdout."""
    sys.stdout.write(json.dumps(data, indent=2, sort_keys=False, default=str) + "\n")


def guarded(fn: Callable) -> Callable:
    """Turn an SraError into `file:line:col: message` on stderr and its exit code."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except SraError as err:
            eprint(f"error: {err}" if err.pos is None else str(err))
            raise typer.Exit(err.exit_code) from None

    return wrapper
