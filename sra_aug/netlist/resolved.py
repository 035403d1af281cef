"""The resolved model: a netlist checked against the registry, with SI values and flat names.

This is what the compiler consumes. Subsystems are already flattened (their components are
named ``<subsystem>.<component>``), every parameter has an SI value (a float, or for a table a tuple
of row tuples of floats), structural parameters are separate, and connections are nodes of (component, port).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from sra_aug.library.types import ComponentType
from sra_aug.netlist.model import SourcePos


def derivative_of(name: str) -> str | None:
    """``der(w_rel)`` -> ``w_rel``: an ``init`` key that gives the start value of a variable's
    derivative (Modelica's ``initial equation der(spring.w_rel) = 0``); None for a variable's
    own name."""
    if name.startswith("der(") and name.endswith(")") and "(" not in name[4:-1]:
        return name[4:-1]
    return None


@dataclass(frozen=True)
class ResolvedComponent:
    """One component instance with its type and SI parameter values."""

    name: str
    type: ComponentType
    params: dict[str, float | tuple]
    structural: dict[str, object]
    init: dict[str, float]
    init_fixed: frozenset[str] = frozenset()
    #: start values that are guesses only (Component.guess): the value a state left free by
    #: the initial values starts from, never an initial equation
    guess: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ResolvedExperiment:
    """Experiment settings in SI; ``interval`` None means solver-chosen output points."""

    t_start: float = 0.0
    t_end: float = 1.0
    solver: str = "auto"
    rtol: float = 1e-6
    atol: float = 1e-8
    max_step: float | None = None
    interval: float | None = None
    init: str = "given"


@dataclass(frozen=True)
class ResolvedModel:
    """Components (in netlist order), nodes of (component, port) pairs, outputs, experiment."""

    name: str
    components: dict[str, ResolvedComponent]
    nodes: list[list[tuple[str, str]]]
    outputs: list[str]
    experiment: ResolvedExperiment = field(default_factory=ResolvedExperiment)
    #: where each component is written: objects whose ``pos()`` gives its SourcePos (looked up
    #: only when an error names the component, since lookups cost)
    places: Mapping[str, Any] = field(default_factory=dict, compare=False, repr=False)
    #: other names of result signals (Netlist.aliases, flat names): alias -> the signal it names
    aliases: dict[str, str] = field(default_factory=dict)
    #: computed signals (Netlist.aliases whose value is an expression): name -> the expression's
    #: text in the equation language over flat signal names
    computed: dict[str, str] = field(default_factory=dict)

    def position(self, component: str) -> SourcePos | None:
        """The source position of a component's entry, or None where it is not known."""
        place = self.places.get(component)
        return place.pos() if place is not None else None
