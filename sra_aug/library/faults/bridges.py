"""BridgeFaults, one per physical domain: an intensity-driven connection between two nodes.

The transmitted flow is ``a*scale`` times the across difference (in mechanics a viscous coupling
extending the domain's compliant partial, a damper between the flanges), so a neutral bridge
carries exactly nothing and a bridge at full intensity with a scale large against the
surrounding impedances equalises the two nodes.
"""

from __future__ import annotations

from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults.base import across, domain_partial, fault_element, through
from sra_aug.library.types import Port

_BRIDGES = (
    # domain, kind, type, scale (default, meaning), prefix, doc; ports and units from the domain record
    ("electrical", "short", "Short", (1e3, "conductance between the nets at intensity 1"),
     "short", "Short circuit between two nets: i = a*scale*(p.v - n.v)."),
    ("hydraulic", "crossflow", "Crossflow", (1e-9, "conductance between the circuits at intensity 1"),
     "crossflow", "Crossflow between two hydraulic circuits: q = a*scale*(port_a.p - port_b.p)."),
    ("thermal", "thermal_bridge", "ThermalBridge", (10.0, "thermal conductance between the nodes at intensity 1"),
     "thermalBridge", "Thermal bridge between two nodes: Q_flow = a*scale*(port_a.T - port_b.T)."),
    ("translational", "coupling", "Coupling", (1e4, "viscous coupling coefficient at intensity 1"),
     "coupling", "Mechanical coupling of two translational nodes: viscous force a*scale*(v_a - v_b)."),
    ("rotational", "coupling", "Coupling", (1e2, "viscous coupling coefficient at intensity 1"),
     "coupling", "Mechanical coupling of two rotational nodes: viscous torque a*scale*(w_a - w_b)."),
)


def _bridge(domain, kind, type_name, scale, prefix, doc) -> None:
    d = DOMAINS[domain]
    pa, pb = d.ports
    mech = d.mechanics is not None

    def law(s, a):
        if mech:
            # the compliant partial's through variable acts on flange_b: a damper a*scale*der(rel)
            return [s[d.through] - a * s.scale * s[d.speed_rel]]
        drop = across(s, pa, domain) - across(s, pb, domain)
        return [through(s, pa, domain) + through(s, pb, domain), through(s, pa, domain) - a * s.scale * drop]

    default, meaning = scale
    fault_element(
        kind=kind, fault_class="bridge", domain=domain, type_name=type_name, doc=doc, discrete=False,
        ports=(Port(pa, domain, "first node"), Port(pb, domain, "second node")), law=law,
        scale=(d.damping_unit if mech else d.conductance_unit, default, meaning), prefix=prefix, pins=2, estimator="bridge",
        extends=(domain_partial(domain, "PartialCompliantWithRelativeStates"),) if mech else (),
    )


for _spec in _BRIDGES:
    _bridge(*_spec)
