"""Neutral elision: a fault that has no effect in the whole run is taken out of the structure.

Two-pin connector elements and signal faults cannot be an exactly neutral element (an intact
contact is an ideal connection, which no element with its own flow is), so for a run in which
such a fault stays neutral the element is removed and its two nodes merged. One-pin and bridge
elements are removed too: they vanish exactly at zero anyway, but without them the structure is
the nominal one, so the compiler's structure cache serves nominal and neutral runs with one
compiled model and the solver takes the very same steps. A component whose faults are all
neutral gets its nominal type back (without the fault parameters), for the same reason.
"""

from __future__ import annotations

from typing import Any

from sra_aug.library.faults import catalogue
from sra_aug.library.faults.values import edit_faults, horizon, is_neutral
from sra_aug.netlist.expand import split_name
from sra_aug.netlist.model import Component, Netlist


def _port_of(ref: str) -> tuple[str, str]:
    comp, _, port = ref.rpartition(".")  # port names have no dots; component names may (f1.R1)
    return comp, port


def _nominal_params(component: Component, nominal_type) -> dict[str, Any]:
    keep = {p.name for p in nominal_type.parameters}
    return {k: v for k, v in component.params.items() if k in keep}


def _joins_two_nodes(type_name: str) -> bool:
    """True for elements that sit in the place of a connection (two-pin connector, signal fault)."""
    kind = catalogue.by_element(type_name)
    return kind is not None and (kind.fault_class == "signal" or (kind.fault_class == "connector" and kind.pins == 2))


def neutralize(netlist: Netlist, values: dict[str, Any] | None = None) -> Netlist:
    """The netlist for one run with fault ``values``: every fault neutral for the whole run elided.

    Elements of neutral faults are removed (a two-pin or signal element's two nodes merged into
    one), their records dropped, and components whose faults are all neutral revert to their
    nominal type. Non-neutral faults are kept as they are.
    """
    from sra_aug.library import registry

    reg = registry()
    model = edit_faults(netlist, values) if values else netlist
    t_start, t_end = horizon(model)
    neutral = [f for f in model.faults if is_neutral(f, t_start, t_end)]
    if not neutral:
        return model
    names = {f.name for f in neutral}
    live = [f for f in model.faults if f.name not in names]
    removed = {f.element for f in neutral if f.fault_class != "component"}
    removed -= {f.element for f in live}
    live_components = {f.element for f in live if f.fault_class == "component"}

    types = {c.name: c.type for c in model.components}
    connections = [list(c) for c in model.connections]
    for element in sorted(removed):
        touching = [i for i, c in enumerate(connections) if any(_port_of(r)[0] == element for r in c)]
        if not touching:
            continue
        if not _joins_two_nodes(types.get(element, "")):
            connections = [[r for r in c if _port_of(r)[0] != element] for c in connections]
            continue
        merged = [r for i in touching for r in connections[i] if _port_of(r)[0] != element]
        # the merged node takes the place of the first one, so the nominal order comes back
        connections[touching[0]] = merged
        connections = [c for i, c in enumerate(connections) if i not in touching[1:]]
    connections = [c for c in connections if len(c) >= 2]

    components = []
    for c in model.components:
        if c.name in removed:
            continue
        if c.type.startswith("faults.") and c.name not in live_components:
            nominal_name = c.type[len("faults."):]
            if nominal_name in reg and reg[c.type].extends == (nominal_name,):
                c = c.model_copy(update={"type": nominal_name, "params": _nominal_params(c, reg[nominal_name])})
        components.append(c)
    outputs = [o for o in model.outputs if split_name(o, types)[0] not in removed]
    out = model.model_copy(update={"components": components, "connections": connections, "faults": live,
                                   "outputs": outputs})
    out._source = model.source
    return out
