"""BridgeFaults, one per physical domain: an intensity-driven connection between two nodes.

The transmitted flow is ``a*scale`` times the across difference (a viscous coupling in
mechanics), so a neutral bridge carries exactly nothing and a bridge at full intensity with a
scale large against the surrounding impedances equalises the two nodes.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.faults.base import across, fault_element, through
from sra_aug.library.types import Port, Variable

_BRIDGES = (
    # domain, kind, type, ports, scale (unit, default, meaning), prefix, doc
    ("electrical", "short", "Short", ("p", "n"), ("S", 1e3, "conductance between the nets at intensity 1"),
     "short", "Short circuit between two nets: i = a*scale*(p.v - n.v)."),
    ("hydraulic", "crossflow", "Crossflow", ("port_a", "port_b"),
     ("m3/(s.Pa)", 1e-9, "conductance between the circuits at intensity 1"),
     "crossflow", "Crossflow between two hydraulic circuits: q = a*scale*(port_a.p - port_b.p)."),
    ("thermal", "thermal_bridge", "ThermalBridge", ("port_a", "port_b"),
     ("W/K", 10.0, "thermal conductance between the nodes at intensity 1"),
     "thermalBridge", "Thermal bridge between two nodes: Q_flow = a*scale*(port_a.T - port_b.T)."),
    ("translational", "coupling", "Coupling", ("flange_a", "flange_b"),
     ("N.s/m", 1e4, "viscous coupling coefficient at intensity 1"),
     "coupling", "Mechanical coupling of two translational nodes: viscous force a*scale*(v_a - v_b)."),
    ("rotational", "coupling", "Coupling", ("flange_a", "flange_b"),
     ("N.m.s/rad", 1e2, "viscous coupling coefficient at intensity 1"),
     "coupling", "Mechanical coupling of two rotational nodes: viscous torque a*scale*(w_a - w_b)."),
)


def _bridge(domain, kind, type_name, ports, scale, prefix, doc) -> None:
    pa, pb = ports
    mech = domain in ("translational", "rotational")

    def law(s, a):
        drop = across(s, pa, domain) - across(s, pb, domain)
        flow = a * s.scale * (s.v_rel if mech else drop)
        out = [through(s, pa, domain) + through(s, pb, domain), through(s, pa, domain) - flow]
        if mech:
            out += [s.s_rel - drop, s.v_rel - ex.der(s.s_rel)]
        return out

    fault_element(
        kind=kind, fault_class="bridge", domain=domain, type_name=type_name, doc=doc, discrete=False,
        ports=(Port(pa, domain, "first node"), Port(pb, domain, "second node")), law=law, scale=scale,
        prefix=prefix, pins=2,
        variables=(Variable("s_rel", "m" if domain == "translational" else "rad",
                            "position of the first node relative to the second"),
                   Variable("v_rel", "m/s" if domain == "translational" else "rad/s",
                            "speed of the first node relative to the second")) if mech else (),
    )


for _spec in _BRIDGES:
    _bridge(*_spec)
