"""The catalogue of fault kinds: class, domain, carrying element, scale and naming rule.

Every fault element module adds its kinds here when it defines them (one call per kind), and the
counterparts module adds the component kinds, so the catalogue, the registry and ``sra rules``
cannot drift apart. The rule passes read it to decide what to insert where.

Naming rules (stable and readable, the paper's ``sticking1``): a connector, bridge or signal fault
is named ``<prefix><n>`` with the smallest n >= 1 not yet used in the model (its element gets the
same name); a component fault is ``<component>.<parameter>`` for a parametric fault and
``<component>.<kind>`` for a behavioural one (``R1.R``, ``R1.open``).
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable
from dataclasses import dataclass

FAULT_CLASSES = ("component", "connector", "bridge", "signal")


@dataclass(frozen=True)
class FaultKind:
    """One kind of fault and what its scale means.

    ``pins`` is 1 or 2 for connector faults (one-pin attached to a node, two-pin inserted at a
    port), 2 for bridges, 0 otherwise. ``element`` is the registered type that carries it (None for
    component faults, which live in the derived counterpart of the faulty component).
    ``estimator`` names the family of scale estimators whose rule gives its scale and claim
    (:data:`sra_aug.scale.estimate.ESTIMATORS`; "" keeps the scale: unused or dimensionless by
    nature); ``reference`` is the element's parameter holding the across value a one-pin fault
    conducts to ("" for 0).
    """

    kind: str
    fault_class: str
    domain: str
    discrete: bool
    doc: str
    scale_doc: str
    scale_unit: str
    scale_default: float
    element: str | None = None
    pins: int = 0
    prefix: str = ""
    applies_to: tuple[str, ...] = ()
    estimator: str = ""
    reference: str = ""

    @property
    def value_field(self) -> str:
        return "active" if self.discrete else "intensity"


#: The kinds by (class, domain, kind): the same name may exist in two classes (a connector
#: ``open`` contact and a resistor's ``open`` behaviour).
KINDS: dict[tuple[str, str, str], FaultKind] = {}


def key_of(kind: FaultKind) -> tuple[str, str, str]:
    return (kind.fault_class, kind.domain, kind.kind)


def add(kind: FaultKind) -> FaultKind:
    """Add a kind; (class, domain, kind) must be new."""
    key = key_of(kind)
    if key in KINDS:
        raise ValueError(f"fault kind {kind.kind!r} of class {kind.fault_class!r}, domain {kind.domain!r} added twice")
    if kind.fault_class not in FAULT_CLASSES:
        raise ValueError(f"fault kind {kind.kind!r}: unknown class {kind.fault_class!r}")
    KINDS[key] = kind
    return kind


def remove(kind: FaultKind) -> None:
    """Remove a kind added by :func:`add` (a kind registered for a while)."""
    del KINDS[key_of(kind)]


def kinds(domain: str | None = None, fault_class: str | None = None, pins: int | None = None) -> list[FaultKind]:
    """The kinds filtered by domain, class and number of pins, in a stable order."""
    _load()
    return [k for key, k in sorted(KINDS.items())
            if (domain is None or k.domain == domain) and (fault_class is None or k.fault_class == fault_class)
            and (pins is None or k.pins == pins)]


def kind(domain: str, name: str, fault_class: str | None = None) -> FaultKind:
    """Look up a kind (of any class unless given); a KeyError names the close matches."""
    _load()
    found = next((k for (c, d, n), k in sorted(KINDS.items())
                  if d == domain and n == name and fault_class in (None, c)), None)
    if found is None:
        known = sorted({n for c, d, n in KINDS if d == domain and fault_class in (None, c)})
        hint = difflib.get_close_matches(name, known, n=1)
        extra = f" (did you mean {hint[0]!r}?)" if hint else f" (known: {', '.join(known)})"
        raise KeyError(f"no fault kind {name!r} in domain {domain!r}{extra}")
    return found


def of_fault(fault_class: str, domain: str, name: str) -> FaultKind | None:
    """The kind of a placed fault: its (class, domain, kind), else the kind of any domain
    (``parametric``); None for a kind not in the catalogue."""
    _load()
    return KINDS.get((fault_class, domain, name)) or KINDS.get((fault_class, "any", name))


def by_element(type_name: str) -> FaultKind | None:
    """The kind carried by a fault element type, or None."""
    _load()
    for k in KINDS.values():
        if k.element == type_name:
            return k
    return None


def next_name(prefix: str, taken: Iterable[str]) -> str:
    """``<prefix><n>`` with the smallest n >= 1 not in ``taken`` (names of faults and components)."""
    used = set(taken)
    pattern = re.compile(re.escape(prefix) + r"(\d+)$")
    numbers = {int(m.group(1)) for name in used if (m := pattern.match(name))}
    n = 1
    while n in numbers or f"{prefix}{n}" in used:
        n += 1
    return f"{prefix}{n}"


def component_fault_name(component: str, what: str) -> str:
    """Name of a component fault: ``<component>.<parameter or behavioural kind>``."""
    return f"{component}.{what}"


def _load() -> None:
    """The whole library registered: its modules add their kinds here as they load."""
    import sra_aug.library as lib

    lib.registry().complete()
