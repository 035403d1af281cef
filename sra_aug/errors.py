"""Errors meant for people: each carries the source position it is about.

Every user-facing failure is an :class:`SraError` (or a subclass); the CLI prints
``file:line:col: message`` to stderr and exits with :attr:`SraError.exit_code` (2 for bad input),
never with a traceback.
"""

from __future__ import annotations

from sra_aug.netlist.position import SourcePos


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
