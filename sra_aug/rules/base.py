"""What every rule shares: the rule protocol and the rule registry.

A rule is a small frozen dataclass whose fields are its options (a Selection), with
``candidates(graph)`` (what it would change, in a deterministic order, leaving out what an
earlier augmentation placed already) and ``rewrite(candidate, editor)`` (the edit, made through
the editor only). It names its ``fault_class`` and checks the explicit targets of its own
selection entries (``check_targets``: a located InputError for a target that does not exist,
warnings for globs matching nothing). Rules register under a stable dotted name; the rules of a
class run in the order they registered.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar, Protocol

from sra_aug.errors import InputError
from sra_aug.library.faults.catalogue import FAULT_CLASSES
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import COMPONENT, ModelGraph, split_ref

if TYPE_CHECKING:
    from sra_aug.rules.selection import Selection, Target


class Rule(Protocol):
    name: ClassVar[str]
    fault_class: ClassVar[str]

    @staticmethod
    def check_targets(graph: ModelGraph, selection: Selection) -> list[str]: ...

    def candidates(self, graph: ModelGraph) -> list[Any]: ...

    def rewrite(self, candidate: Any, editor: GraphEditor) -> None: ...


RULES: dict[str, type] = {}


def register_rule(cls: type) -> type:
    """Class decorator: register a rule class under its ``name``."""
    if cls.name in RULES:
        raise ValueError(f"rule {cls.name} registered twice")
    if cls.fault_class not in FAULT_CLASSES:
        raise ValueError(f"rule {cls.name}: unknown fault class {cls.fault_class!r}")
    RULES[cls.name] = cls
    return cls


def class_rules() -> dict[str, tuple[str, ...]]:
    """The rules of each fault class, in the order they run (their registration order)."""
    return {c: tuple(n for n, cls in RULES.items() if cls.fault_class == c) for c in FAULT_CLASSES}


def connected_port(graph: ModelGraph, ref: str, t: Target) -> int:
    """The net of the port ``ref`` an explicit target names; a located InputError where the
    component, the port or its connection does not exist."""
    try:
        comp, port = split_ref(ref)
    except InputError as err:
        raise InputError(err.message, t.pos) from None
    if not graph.has_component(comp) or graph.kind(comp) != COMPONENT:
        raise InputError(f"selection names component {comp!r}, which the model does not have", t.pos)
    if port not in {p.name for p in graph.ctype(comp).ports}:
        raise InputError(f"component {comp!r} has no port {port!r}", t.pos)
    net = graph.net_of(ref)
    if net is None:
        raise InputError(f"port {ref!r} is not connected to any node", t.pos)
    return net
