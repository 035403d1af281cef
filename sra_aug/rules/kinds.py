"""The rules' view of the fault library: which kinds to place, on which elements, named how.

The fault library (:mod:`sra_aug.library.faults.catalogue`) is the source of truth for which
kinds exist, their element types, scales and naming prefixes; the rules only decide where the
elements go. This module asks the catalogue and turns a placed fault into its record.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

from sra_aug.errors import InputError
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.behavioural import behaviours_for
from sra_aug.library.faults.catalogue import FAULT_CLASSES, FaultKind
from sra_aug.library.faults.counterparts import PREFIX, counterpart_name, faultable_parameters
from sra_aug.library.faults.functions import FUNCTIONS
from sra_aug.library.types import ComponentType, Registry
from sra_aug.netlist.model import Fault

__all__ = ["FAULT_CLASSES", "FaultKind", "ComponentFault", "check_kinds", "component_faults", "element_ports",
           "fault_record", "kind_names", "nominal_type", "placeable"]

#: The kind of every parametric component fault, and the function a new one starts with.
PARAMETRIC = "parametric"
DEFAULT_FUNCTION = "multiplicative"


def placeable(fault_class: str, domain: str, pins: int | None, wanted: tuple[str, ...]) -> list[FaultKind]:
    """The kinds of a class and domain to place: all of them, or those named in ``wanted``."""
    return [k for k in catalogue.kinds(domain, fault_class, pins) if not wanted or k.kind in wanted]


def kind_names() -> list[str]:
    """Every kind the catalogue knows, parametric and behavioural component kinds included."""
    return sorted({k.kind for k in catalogue.kinds()} | {PARAMETRIC})


def check_kinds(wanted: tuple[str, ...]) -> None:
    """An InputError (with a 'did you mean') for a kind that the catalogue does not know."""
    known = kind_names()
    for name in wanted:
        if name not in known:
            hint = difflib.get_close_matches(name, known, n=1)
            did = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise InputError(f"unknown fault kind {name!r}{did}; known kinds: {', '.join(known)}")


def element_ports(kind: FaultKind, ctype: ComponentType) -> tuple[str, ...]:
    """The ports of a fault element that join the model, in placement order.

    The ports of the kind's domain, except the optional drive input of a signal-driven profile.
    Physical elements keep their declared order (the first joins the existing node, the second
    the split-off port); signal elements put the output first (it feeds the existing inputs),
    then the input (fed by the original output).
    """
    from sra_aug.library.faults.base import DRIVE_PORT

    ports = [p for p in ctype.ports if p.domain == kind.domain and p.name != DRIVE_PORT.name]
    if kind.domain == "signal":
        ports.sort(key=lambda p: p.causality != "output")
    return tuple(p.name for p in ports)


def fault_record(kind: FaultKind, name: str, target: str, element: str, parameter: str | None = None) -> Fault:
    """The neutral record of a placed fault: intensity 0 (or not active), the kind's default scale."""
    return Fault.model_validate(
        {
            "name": name,
            "class": kind.fault_class,
            "kind": kind.kind,
            "domain": kind.domain,
            "target": target,
            "element": element,
            "parameter": parameter,
            "scale": kind.scale_default,
            "intensity": None if kind.discrete else 0.0,
            "active": False if kind.discrete else None,
            "doc": kind.doc,
        }
    )


@dataclass(frozen=True)
class ComponentFault:
    """A fault that the counterpart of a nominal type can carry: parametric (on ``parameter``)
    or behavioural. ``suffix`` names it: the fault is ``<component>.<suffix>``."""

    suffix: str
    kind: str
    domain: str
    parameter: str | None
    discrete: bool
    scale: float
    doc: str
    function: str | None = None

    def record(self, component: str) -> Fault:
        coefficients = FUNCTIONS[self.function].defaults() if self.function else {}
        return Fault.model_validate(
            {
                "name": catalogue.component_fault_name(component, self.suffix),
                "class": "component",
                "kind": self.kind,
                "domain": self.domain,
                "target": component,
                "element": component,
                "parameter": self.parameter,
                "function": self.function,
                "coefficients": coefficients,
                "scale": self.scale,
                "intensity": None if self.discrete else 0.0,
                "active": False if self.discrete else None,
                "doc": self.doc,
            }
        )


def nominal_type(ctype: ComponentType) -> str:
    """The nominal type of a component type (itself, unless it is a fault-augmented counterpart)."""
    if ctype.name.startswith(PREFIX) and "fault.component" in ctype.tags:
        return ctype.name[len(PREFIX):]
    return ctype.name


def component_faults(registry: Registry, type_name: str) -> tuple[str | None, list[ComponentFault]]:
    """The counterpart of a nominal type and the faults it can carry (empty when it has none)."""
    carrier = counterpart_name(type_name)
    if carrier not in registry:
        return None, []
    nominal = registry[type_name]
    domain = (nominal.physical_domains or nominal.domains or ("signal",))[0]
    out = [
        ComponentFault(p.name, PARAMETRIC, domain, p.name, False, 1.0, f"{DEFAULT_FUNCTION} fault on {p.name}: {p.doc}",
                       DEFAULT_FUNCTION)
        for p in faultable_parameters(nominal)
    ]
    out += [
        ComponentFault(b.kind, b.kind, b.domain, None, b.discrete, b.scale[1], b.doc)
        for b in behaviours_for(nominal)
    ]
    return carrier, out
