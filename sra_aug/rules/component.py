"""ComponentFaults: replace a nominal component by its fault-augmented counterpart.

``component.parametric`` adds one parametric fault per faultable parameter (named
``<component>.<parameter>``, e.g. ``R1.R``, starting with the multiplicative function (1));
``component.behavioural`` adds the behavioural faults of the type (named ``<component>.<kind>``,
e.g. ``R1.open``). Both keep the component's name, parameters, start values and connections
(paper, section 2.4: "one must ensure that the parameters are kept").
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass

from sra_aug.errors import InputError
from sra_aug.rules.base import register_rule
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph
from sra_aug.rules.kinds import PARAMETRIC, ComponentFault, component_faults, nominal_type
from sra_aug.rules.selection import Selection, is_glob


@dataclass(frozen=True)
class ComponentCandidate:
    component: str
    carrier: str
    fault: ComponentFault


def candidate_components(graph: ModelGraph, selection: Selection) -> list[str]:
    """Components chosen for component faults: the explicit list, or the bulk choice."""
    if selection.components is None:
        chosen = [c for c in graph.components() if selection.picks(graph, c)]
    else:
        patterns = [str(t.value) for t in selection.components]
        elements = graph.fault_elements()
        chosen = [
            c for c in graph.components()
            if c not in elements and any(fnmatch.fnmatchcase(c, p) if is_glob(p) else c == p for p in patterns)
        ]
    return [c for c in chosen if set(graph.ctype(c).domains) & set(selection.domains)]


def _candidates(graph: ModelGraph, selection: Selection, parametric: bool) -> list[ComponentCandidate]:
    out = []
    for comp in candidate_components(graph, selection):
        carrier, faults = component_faults(graph.registry, nominal_type(graph.ctype(comp)))
        for fault in faults:
            if (fault.kind == PARAMETRIC) != parametric:
                continue
            if selection.kinds and fault.kind not in selection.kinds:
                continue
            if not graph.has_fault(f"{comp}.{fault.suffix}"):
                out.append(ComponentCandidate(comp, carrier, fault))
    return out


def _rewrite(candidate: ComponentCandidate, editor: GraphEditor) -> None:
    if editor.graph.component(candidate.component).type != candidate.carrier:
        editor.replace_component(candidate.component, candidate.carrier)
    editor.add_fault(candidate.fault.record(candidate.component))


def _check_components(graph: ModelGraph, selection: Selection) -> list[str]:
    """The explicit components must exist; a glob matching none is a warning."""
    warnings = []
    names = set(graph.components())
    for t in selection.components or ():
        name = str(t.value)
        if is_glob(name):
            if not any(fnmatch.fnmatchcase(c, name) for c in names):
                warnings.append(f"components: {name!r} matches no component")
        elif name not in names:
            raise InputError(f"selection names component {name!r}, which the model does not have", t.pos)
    return warnings


@register_rule
@dataclass(frozen=True)
class Parametric:
    """Parametric faults on every faultable parameter, by the counterpart's fault functions (1)-(4)."""

    name = "component.parametric"
    fault_class = "component"
    check_targets = staticmethod(_check_components)
    selection: Selection

    def candidates(self, graph: ModelGraph) -> list[ComponentCandidate]:
        return _candidates(graph, self.selection, parametric=True)

    def rewrite(self, candidate: ComponentCandidate, editor: GraphEditor) -> None:
        _rewrite(candidate, editor)


@register_rule
@dataclass(frozen=True)
class Behavioural:
    """Behavioural faults where a parameter change is not enough (open, short, leakage, stuck...)."""

    name = "component.behavioural"
    fault_class = "component"
    check_targets = staticmethod(_check_components)
    selection: Selection

    def candidates(self, graph: ModelGraph) -> list[ComponentCandidate]:
        return _candidates(graph, self.selection, parametric=False)

    def rewrite(self, candidate: ComponentCandidate, editor: GraphEditor) -> None:
        _rewrite(candidate, editor)
