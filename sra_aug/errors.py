"""Errors meant for people: each carries the source position it is about.

:class:`SourcePos` (a plain frozen dataclass, so that importing errors loads no pydantic) is
defined here, below every package that locates errors.

Every user-facing failure is an :class:`SraError` (or a subclass); the CLI prints
``file:line:col: message`` to stderr and exits with :attr:`SraError.exit_code` (2 for bad input),
never with a traceback.

Positions that are not in a model file follow two conventions (README, "Exit codes"): a problem
with a whole file (it cannot be read or written, it would overwrite an input) is located at
``PATH:1:1``; a problem with a command-line option's value is located at ``<option NAME>:1:COL``,
COL the 1-based character of the value where the problem starts (1 for the whole value).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class SourcePos:
    """A position in a source file (1-based line and column)."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


def option_pos(option: str, col: int = 1) -> SourcePos:
    """The pseudo-position of a command-line option's value, e.g. ``<option --set>:1:1``; an
    option name without a leading dash is a positional argument: ``<argument NAME>:1:1``."""
    kind = "option" if option.startswith("-") else "argument"
    return SourcePos(file=f"<{kind} {option}>", line=1, col=max(1, col))


def item_col(text: str, item: str) -> int:
    """The 1-based column of ``item`` in a comma-separated option value (1 when absent)."""
    return text.find(item) + 1 if item in text else 1


def file_pos(path) -> SourcePos:
    """The position of a whole file (its first character): for errors about the file itself."""
    return SourcePos(file=str(path), line=1, col=1)


class SraError(Exception):
    """A user-facing error, optionally located in a source file."""

    exit_code = 2

    def __init__(self, message: str, pos: SourcePos | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.pos = pos

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}" if self.pos is not None else self.message


class InputError(SraError):
    """Bad input: malformed files, unknown names, wrong units, invalid structure (exit 2)."""


class ModelStructureError(InputError):
    """The model cannot be compiled: singular, over- or under-determined (exit 2)."""


class SimulationError(SraError):
    """The solver failed; ``partial`` keeps the result up to the failure time (exit 3)."""

    exit_code = 3

    def __init__(self, message: str, partial=None, time: float | None = None) -> None:
        super().__init__(message)
        self.partial = partial
        self.time = time


def os_error_reason(err: OSError, path) -> str:
    """What an OS error says about ``path`` ("Permission denied"), naming the file it was
    really about when that is another one (a parent folder that is a file, say)."""
    why = err.strerror or type(err).__name__
    other = err.filename
    if other is not None and str(other) != str(path):
        why += f" ({other})"
    return why


def os_input_error(err: OSError, path, doing: str) -> InputError:
    """An OS error on a file as a located InputError: ``PATH:1:1: cannot read: No such file``."""
    return InputError(f"cannot {doing}: {os_error_reason(err, path)}", file_pos(path))


def read_text_bounded(path, max_bytes: int, what: str) -> str:
    """A UTF-8 text file of at most ``max_bytes`` bytes (``what`` names it in the errors), read
    without reading more than one byte past the limit; every failure is a located InputError."""
    name = str(path)
    try:
        with open(path, "rb") as fh:
            raw = fh.read(max_bytes + 1)
    except OSError as err:
        raise os_input_error(err, name, "read") from None
    if len(raw) > max_bytes:
        raise InputError(f"{what} larger than {max_bytes} bytes", file_pos(name))
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as err:
        line = raw[: err.start].count(b"\n") + 1
        raise InputError("file is not valid UTF-8", SourcePos(file=name, line=line, col=1)) from None
