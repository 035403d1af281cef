"""Property: any netlist of registered types survives netlist -> SSD -> netlist unchanged.

Values are drawn in every form a user may write them (SI numbers, integers, quantities with
the declared or a prefixed unit, bare-prefix shorthands, booleans, choices, tables), with
free text in names, docs and the sections that travel in our annotations.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sra_aug.library import registry
from sra_aug.netlist.io import dumps, loads, to_document
from sra_aug.netlist.model import Netlist
from sra_aug.netlist.scalars import format_number
from sra_aug.netlist.ssp import dumps_bytes
from sra_aug.units import UnitError, dimension_of

TYPES = ["electrical.Resistor", "electrical.Capacitor", "translational.Mass", "rotational.RegularisedBrake",
         "signal.Gain", "signal.TunableTimeTable", "electrical.Switch", "faults.rotational.Sticking"]

_text = st.text(st.characters(blacklist_categories=("Cs", "Cc", "Cn")), max_size=12)
_finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
_prefixes = ["", "k", "m", "u", "M"]


def _same_dimension(text: str, unit: str) -> bool:
    try:
        return dimension_of(text) == dimension_of(unit)
    except UnitError:
        return False


def _real(unit: str):
    number = st.one_of(st.floats(allow_nan=False, width=64), st.integers(-10**9, 10**9))
    units = [p + unit for p in _prefixes if _same_dimension(p + unit, unit)]
    quantity = st.builds(lambda x, u: f"{format_number(x)} {u}", _finite, st.sampled_from(units))
    shorthand = st.builds(lambda n, p: f"{n}{p}", st.integers(1, 999), st.sampled_from(["k", "m", "M"]))
    return st.one_of(number, quantity, shorthand) if unit else number


def _value(p):
    if p.kind == "bool":
        return st.booleans()
    if p.kind == "integer":
        return st.integers(1, 100)
    if p.kind == "choice":
        return st.sampled_from(p.choices)
    if p.kind == "table":
        return st.lists(st.tuples(_finite, _finite).map(list), min_size=1, max_size=3)
    return _real(p.unit)


@st.composite
def _component(draw, index: int):
    t = registry()[draw(st.sampled_from(TYPES))]
    chosen = draw(st.lists(st.sampled_from(t.parameters), unique_by=lambda p: p.name, max_size=3)) if t.parameters else []
    params = {p.name: draw(_value(p)) for p in chosen}
    init = {v.name: draw(_finite) for v in draw(st.lists(st.sampled_from(t.variables), unique_by=lambda v: v.name,
                                                         max_size=2))} if t.variables else {}
    comp = {"name": f"c{index}", "type": t.name}
    if params:
        comp["params"] = params
    if init:
        comp["init"] = init
    if draw(st.booleans()):
        comp["doc"] = draw(_text)
    return comp


@st.composite
def _netlist(draw):
    n = draw(st.integers(1, 4))
    comps = [draw(_component(i)) for i in range(n)]
    ports = [f"{c['name']}.{p.name}" for c in comps for p in registry()[c["type"]].ports if p.causality is None]
    ports = draw(st.permutations(ports))
    cut = draw(st.lists(st.integers(2, 3), max_size=3))
    connections, at = [], 0
    for size in cut:
        if at + size <= len(ports):
            connections.append(list(ports[at:at + size]))
            at += size
    doc = {"sra": 1, "model": draw(_text.filter(bool)), "components": comps, "connections": connections}
    if draw(st.booleans()):
        doc["description"] = draw(_text)
    if draw(st.booleans()):
        doc["outputs"] = draw(st.lists(_text, max_size=2))
        doc["experiment"] = {"t_end": draw(st.one_of(_finite, _text)), "solver": "RK45"}
        doc["requirements"] = [{"name": "r", "assert": draw(st.lists(_text, max_size=2))}]
        doc["faults"] = [{"name": "f", "class": "connector", "kind": draw(_text), "domain": "rotational",
                          "target": draw(_text), "element": "c0", "intensity": draw(_finite)}]
    return doc


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_netlist(), st.sampled_from(["1.0", "2.0"]))
def test_any_netlist_round_trips_through_ssd(doc, version):
    netlist = Netlist.model_validate(doc)
    back = loads(dumps_bytes(netlist, "ssd", version), "ssd", "p.ssd")
    assert to_document(back) == to_document(netlist)
    assert dumps(back) == dumps(netlist)
