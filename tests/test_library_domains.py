"""The domain record: its derived units agree with its port variables' units, and the partials
and fault elements of each domain take their names from it."""

from __future__ import annotations

import pytest

from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults import catalogue
from sra_aug.units import dimension_of

CONDUCTIVE = [d for d in DOMAINS.values() if d.resistance_unit]


def _ratio(num: str, den: str) -> tuple:
    return tuple(a - b for a, b in zip(dimension_of(num), dimension_of(den)))


@pytest.mark.parametrize("d", CONDUCTIVE, ids=lambda d: d.name)
def test_resistance_and_conductance_units_are_across_over_through_and_back(d):
    assert dimension_of(d.resistance_unit) == _ratio(d.across_unit, d.through_unit)
    assert dimension_of(d.conductance_unit) == _ratio(d.through_unit, d.across_unit)
    assert d.insulation > 0.0


@pytest.mark.parametrize("d", [d for d in DOMAINS.values() if not d.is_signal], ids=lambda d: d.name)
def test_the_fault_elements_use_the_domain_port_names(d):
    """Every two-pin fault element of a domain has the domain's two-port names, every one-pin
    element its one-port name (the rules insert them by these names)."""
    kinds = [k for k in catalogue.kinds(domain=d.name) if k.element is not None and k.pins]
    assert kinds
    for k in kinds:
        physical = tuple(p.name for p in registry()[k.element].ports if p.domain == d.name)
        assert physical == (d.ports if k.pins == 2 else (d.port,)), k.element


@pytest.mark.parametrize("domain", ["hydraulic", "thermal"])
def test_the_conductive_two_port_partial_is_derived_from_the_record(domain):
    """hydraulic.LaminarResistance and thermal.ThermalConductor extend the two-port partial of their
    domain: drop = a.across - b.across, a.through + b.through = 0, flow = a.through."""
    d = DOMAINS[domain]
    t = registry()[{"hydraulic": "hydraulic.LaminarResistance", "thermal": "thermal.ThermalConductor"}[domain]]
    assert {v.name: v.unit for v in t.variables if v.name in (d.drop, d.through)} == {
        d.drop: d.across_unit, d.through: d.through_unit}
    assert tuple(p.name for p in t.ports) == d.ports
