"""Neutral elision: a fault that has no effect in the whole run is taken out of the structure.

Two-pin connector elements and signal faults cannot be an exactly neutral element (an intact
contact is an ideal connection, which no element with its own flow is), so for a run in which
such a fault stays neutral the element is removed and its two nodes joined. One-pin and bridge
elements are removed too: they vanish exactly at zero anyway, but without them the structure is
the nominal one, so the compiler's structure cache serves nominal and neutral runs with one
compiled model and the solver takes the very same steps. A component whose faults are all
neutral gets its nominal type back (without the fault parameters), for the same reason.

Every edit goes through the rules' :class:`~sra_aug.rules.editor.GraphEditor`, so the elided
model's ``changes`` say what the run left out (rule ``neutral``).
"""

from __future__ import annotations

from sra_aug.errors import InputError
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.profiles import PROFILES
from sra_aug.netlist.expand import split_name
from sra_aug.netlist.model import Fault, Netlist
from sra_aug.netlist.resolved import ResolvedExperiment
from sra_aug.units import UnitError, parse_quantity


def is_neutral(fault: Fault, t_start: float, t_end: float) -> bool:
    """True when the fault has no effect at any time of the run [t_start, t_end].

    A profile time that is no quantity in seconds is an InputError naming the fault and field
    (not a "not neutral" that would only fail later, elsewhere)."""
    if fault.intensity is not None and fault.intensity == 0.0:
        return True
    if fault.active is not None and not fault.active:
        return True
    p = fault.profile
    kind = PROFILES[p.type]
    raw = getattr(p, kind.onset) if kind.onset else None
    if raw is None:
        return False
    try:
        at = parse_quantity(raw, "s")
    except UnitError as err:
        raise InputError(f"fault '{fault.name}': profile {kind.onset}: {err}") from None
    return kind.neutral_from(at, t_end)


def _joins_two_nodes(type_name: str) -> bool:
    """True for elements that sit in the place of a connection (two-pin connector, signal fault)."""
    kind = catalogue.by_element(type_name)
    return kind is not None and (kind.fault_class == "signal" or (kind.fault_class == "connector" and kind.pins == 2))


def _neutral_faults(netlist: Netlist, experiment: ResolvedExperiment) -> list[Fault]:
    neutral = []
    for i, fault in enumerate(netlist.faults):
        try:
            if is_neutral(fault, experiment.t_start, experiment.t_end):
                neutral.append(fault)
        except InputError as err:
            where = netlist.source.lookup(("faults", i, "profile")) if netlist.source is not None else None
            raise InputError(err.message, where) from None
    return neutral


def neutralize(netlist: Netlist, experiment: ResolvedExperiment, memo: dict | None = None) -> Netlist:
    """The netlist for one run over ``experiment``'s horizon: every fault neutral for the whole
    run elided.

    Elements of neutral faults are removed (a two-pin or signal element's two nodes joined into
    one), their records dropped, and components whose faults are all neutral revert to their
    nominal type. Non-neutral faults are kept as they are. ``memo`` (kept by the caller for the
    scenarios of one netlist, whose fault values alone differ) holds the elided structure per set
    of neutral faults, so that the scenarios of a sweep edit the graph once per set.
    """
    neutral = _neutral_faults(netlist, experiment)
    if not neutral:
        return netlist
    key = frozenset(f.name for f in neutral)
    if memo is not None and key in memo:
        out = memo[key].model_copy(update={"faults": [f for f in netlist.faults if f.name not in key]})
        out._source = netlist.source
        return out
    # the rules' graph (networkx) is loaded only where a fault is elided, not for every run
    from sra_aug.rules.editor import GraphEditor
    from sra_aug.rules.graph import COMPONENT, ModelGraph

    # one graph per run, its netlist read only and resolved next (which checks domains and outputs)
    graph = ModelGraph.from_netlist(netlist, share=True, check=False)
    editor = GraphEditor(graph, "neutral")
    names = {f.name for f in neutral}
    live = [f for f in netlist.faults if f.name not in names]
    removed = {f.element for f in neutral if f.fault_class != "component"} - {f.element for f in live}
    live_components = {f.element for f in live if f.fault_class == "component"}
    for element in sorted(removed):
        if not graph.has_component(element) or graph.kind(element) != COMPONENT:
            continue  # a record naming no component: dropped below, as every neutral record
        if _joins_two_nodes(graph.component(element).type):
            editor.join_through(element)
        else:
            editor.remove(element)
    for fault in neutral:
        if graph.has_fault(fault.name):  # the records of elements removed above went with them
            editor.drop_fault(fault.name)
    reg = graph.registry
    for name in graph.components():
        ctype = graph.ctype(name)
        nominal = ctype.name[len("faults."):]
        if ctype.name.startswith("faults.") and name not in live_components and nominal in reg \
                and ctype.extends == (nominal,):
            editor.restore_nominal(name, nominal)
    types = {c.name: c.type for c in netlist.components}
    outputs = [o for o in netlist.outputs if split_name(o, types)[0] not in removed]
    out = graph.to_netlist().model_copy(update={"outputs": outputs})
    out._source = netlist.source
    if memo is not None:
        memo[key] = out
    return out
