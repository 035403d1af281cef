"""SourcePos: a position in a source file, kept free of heavy imports.

Every error carries one (:mod:`sra_aug.errors`), so the CLI imports it at start-up; a plain
frozen dataclass keeps that import from loading pydantic.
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
