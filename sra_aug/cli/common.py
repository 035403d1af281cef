"""Shared pieces of the CLI: the app, the error guard (exit codes, no output over an input,
crash logs), stderr and JSON printing."""

from __future__ import annotations

import functools
import json
from contextlib import contextmanager
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer

from sra_aug import __version__
from sra_aug.errors import InputError, SourcePos, SraError, file_pos, option_pos, os_error_reason, os_input_error

app = typer.Typer(
    name="sra",
    help="Systematic fault augmentation of multi-physical system models.\n\n"
    "Example: sra augment examples/models/drivetrain_brake.yaml --domains mech,hydr -o aug.yaml",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # click's plain help: rich's formatting costs 0.15 s of imports per call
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


@contextmanager
def located(pos: SourcePos):
    """Give an InputError raised without a position inside the block the position ``pos`` (the
    option or file the checks in the block are about)."""
    try:
        yield
    except InputError as err:
        if err.pos is None:
            err.pos = pos
        raise


def readable_file(path: Path) -> Path:
    """``path`` if it is a file that can be read, else an InputError located at it."""
    try:
        with open(path, "rb"):
            pass
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    return path


def model_output(path: Path, option: str = "--output") -> str:
    """The model format an output path asks for by its suffix; a bad suffix is the option's error."""
    from sra_aug.netlist.io import format_of

    try:
        return format_of(path)
    except InputError as err:
        raise InputError(f"{path}: {err.message}", option_pos(option)) from None


#: Parameters of a command that name files (or a folder) it writes; every other Path parameter
#: of a command is one of its inputs.
OUTPUT_PARAMS = ("out", "output", "out_dir", "plot")


def same_file(a: Path, b: Path) -> bool:
    """Whether two paths name one existing file: the same path, a symlink or a hard link to it."""
    try:
        sa, sb = os.stat(a), os.stat(b)
    except (OSError, ValueError):
        return False  # a path that does not exist holds nothing to destroy
    return (sa.st_dev, sa.st_ino) == (sb.st_dev, sb.st_ino)


def _long_names(fn: Callable) -> dict[str, str]:
    """Each option parameter of a command with its longest flag (``out`` -> ``--output``)."""
    import inspect

    names = {}
    for name, param in inspect.signature(fn).parameters.items():
        decls = [d for d in getattr(param.default, "param_decls", None) or () if d.startswith("-")]
        names[name] = max(decls, key=len) if decls else "--" + name.replace("_", "-")
    return names


def refuse_overwrite(output: Path | None, inputs: list[Path], option: str = "--output", hint: str = "") -> None:
    """Refuse (exit 2) to write ``output`` when it is one of ``inputs``, through any link."""
    if output is None:
        return
    for source in inputs:
        if source is not None and same_file(output, source):
            also = "" if Path(output) == Path(source) else f" (the same file as {source})"
            raise InputError(f"{output} is an input of this command{also}: writing it would destroy the input; "
                             f"write elsewhere{hint}", option_pos(option))


def in_place_target(model: Path, out: Path | None, in_place: bool, required: bool = True,
                    option: str = "--output") -> Path | None:
    """Where a command with ``--in-place`` writes: its output option (named ``option``), or MODEL
    itself with --in-place; ``required``: one of the two must be given."""
    if in_place:
        if out is not None and not same_file(out, model) and Path(out) != Path(model):
            raise InputError(f"give -o {out} or --in-place, not both", option_pos("--in-place"))
        return model
    if out is None and required:
        raise InputError(f"give -o FILE for the result, or --in-place to rewrite {model}", option_pos(option))
    return out


def _check_outputs(kwargs: dict[str, Any], options: dict[str, str]) -> None:
    """No output parameter may name a file that an input parameter names (--in-place aside)."""
    in_place = bool(kwargs.get("in_place"))
    for name in OUTPUT_PARAMS:
        output = kwargs.get(name)
        if not isinstance(output, Path):
            continue
        inputs = [v for k, v in kwargs.items() if isinstance(v, Path) and k not in OUTPUT_PARAMS
                  and not (in_place and k == "model")]
        hint = " or add --in-place" if "in_place" in kwargs else ""
        refuse_overwrite(output, inputs, options.get(name, "--output"), hint)


def crash_log(err: BaseException) -> Path | None:
    """Write the traceback of an internal error to a log file and return its path (None when
    even that fails). The folder is $SRA_LOG_DIR, else the system's temporary folder."""
    import tempfile
    import time
    import traceback

    folder = os.environ.get("SRA_LOG_DIR") or tempfile.gettempdir()
    try:
        fd, name = tempfile.mkstemp(prefix=f"sra-crash-{time.strftime('%Y%m%d-%H%M%S')}-", suffix=".log", dir=folder)
        with os.fdopen(fd, "w") as fh:
            fh.write(f"sra {__version__}\ncommand: {' '.join(sys.argv)}\n\n")
            traceback.print_exception(err, file=fh)
    except OSError:
        return None
    return Path(name)


def report_bug(err: BaseException) -> int:
    """Report an internal error briefly on stderr, the traceback in a log file; exit code 4."""
    log = crash_log(err)
    where = f"the traceback is in {log}" if log is not None else "no log file could be written"
    eprint(f"internal error: {type(err).__name__}: {err} ({where}; please report it)")
    return 4


def guarded(fn: Callable) -> Callable:
    """Run a command with the CLI's error contract: an output never overwrites an input; an
    SraError prints `file:line:col: message` and exits with its code; an OS error exits 2 naming
    its path; anything else is a bug: exit 4, the traceback in a log file."""

    options = _long_names(fn)

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            _check_outputs(kwargs, options)
            return fn(*args, **kwargs)
        except (typer.Exit, typer.Abort):  # the command's own exit codes (typer raises no other from a command)
            raise
        except SraError as err:
            eprint(f"error: {err}" if err.pos is None else str(err))
            raise typer.Exit(err.exit_code) from None
        except OSError as err:
            where = f"{file_pos(err.filename)}: " if err.filename is not None else "error: "
            eprint(f"{where}{os_error_reason(err, err.filename)}")
            raise typer.Exit(2) from None
        except Exception as err:  # a bug: reported briefly, the traceback kept for the report
            raise typer.Exit(report_bug(err)) from None

    return wrapper
