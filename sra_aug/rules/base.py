"""What every rule shares: the rule protocol and the rule registry.

A rule is a small frozen dataclass whose fields are its options (a Selection), with
``candidates(graph)`` (what it would change, in a deterministic order, leaving out what an earlier augmentation placed already) and ``rewrite(candidate, editor)`` (the edit,
made through the editor only). Rules register under a stable dotted name.
"""

from __future__ import annotations

from typing import Any, ClassVar, Protocol

from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph


class Rule(Protocol):
    name: ClassVar[str]

    def candidates(self, graph: ModelGraph) -> list[Any]: ...

    def rewrite(self, candidate: Any, editor: GraphEditor) -> None: ...


RULES: dict[str, type] = {}


def register_rule(cls: type) -> type:
    """Class decorator: register a rule class under its ``name``."""
    if cls.name in RULES:
        raise ValueError(f"rule {cls.name} registered twice")
    RULES[cls.name] = cls
    return cls
