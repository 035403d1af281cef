"""ConnectorFaults: two-pin faults inserted at a port, one-pin faults attached to a node.

Two-pin elements carry the flow between the split-off port and its node. Intact, they are an
ideal connection, which no element can be exactly, so when a two-pin fault is neutral for the
whole run it is removed and its two nodes merged (:func:`sra_aug.scenario.neutral.neutralize`);
while a fault that switches on during the run is still inactive, the element is a small
regularising resistance (or a stiff spring-damper in mechanics) whose effect is bounded in
docs/faults.md. One-pin elements vanish exactly at zero: their through variable is ``a*(...)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults.base import OPEN_CONDUCTANCE, across, fault_element, through
from sra_aug.library.types import Parameter, Port, Variable

# (domain, port a, port b, one-pin port, regularising resistance unit and default,
#  resistance scale unit and default)
_CONDUCTIVE = {
    "electrical": ("p", "n", "p", "Ohm", 1e-6, "Ohm", 1.0),
    "hydraulic": ("port_a", "port_b", "port", "Pa.s/m3", 1e6, "Pa.s/m3", 1e10),
    "thermal": ("port_a", "port_b", "port", "K/W", 1e-6, "K/W", 1.0),
}

# Conductance left when a two-pin contact is fully open (insulation, seal bypass, radiation):
# (unit, default). It keeps the model regular when the opened branch holds a state of its own
# (an inductor's current, a pipe's flow), which an exactly zero flow would over-determine.

def _two_pin_conductive(domain: str, kind: str, type_name: str, prefix: str, discrete: bool, doc: str) -> None:
    a_name, b_name, _, r_unit, r_default, s_unit, s_default = _CONDUCTIVE[domain]
    g_unit, g_default = OPEN_CONDUCTANCE[domain]

    def law(s, a):
        drop = across(s, a_name, domain) - across(s, b_name, domain)
        resistance = s.R_closed + (0.0 if discrete else s.scale * a)
        # conductance (1 - a)/(R_closed + scale*a) + a*G_open: the closed contact at a = 0,
        # only the open-circuit conductance G_open at a = 1
        return [
            through(s, a_name, domain) + through(s, b_name, domain),
            through(s, a_name, domain) * resistance - ((1 - a) + a * s.G_open * resistance) * drop,
        ]

    fault_element(
        kind=kind, fault_class="connector", domain=domain, type_name=type_name, doc=doc, discrete=discrete,
        ports=(Port(a_name, domain, "side of the original node"), Port(b_name, domain, "side of the split-off port")),
        law=law, prefix=prefix, pins=2,
        scale=(s_unit, s_default, "unused (the contact is fully open when active)") if discrete else
        (s_unit, s_default, "resistance added at intensity 0.5: R = (R_closed + scale*a)/(1 - a), then G_open in parallel"),
        parameters=(Parameter("R_closed", r_unit, r_default,
                              "resistance of the intact contact (regularisation before a later onset)",
                              min=0.0, min_inclusive=False, faultable=False),
                    Parameter("G_open", g_unit, g_default,
                              "conductance left when fully open (keeps an opened inductive branch regular)",
                              min=0.0, min_inclusive=False, faultable=False)),
    )


_two_pin_conductive("electrical", "loose_contact", "LooseContact", "looseContact", False,
                    "Loose contact: a contact resistance growing with intensity, open at intensity 1.")
_two_pin_conductive("electrical", "open", "OpenContact", "open", True,
                    "Open contact: the connection is broken while active (no current).")
_two_pin_conductive("hydraulic", "obstruction", "Obstruction", "obstruction", False,
                    "Obstruction: a flow resistance growing with intensity, blocked at intensity 1.")
_two_pin_conductive("hydraulic", "clogging", "Clogging", "clogging", True,
                    "Clogging: the line is blocked while active (no flow).")
_two_pin_conductive("thermal", "contact_loss", "ContactLoss", "contactLoss", False,
                    "Thermal contact loss: a contact resistance growing with intensity, insulating at 1.")


def _one_pin_conductive(domain: str, kind: str, type_name: str, prefix: str, doc: str, scale_doc: str,
                        scale_unit: str, scale_default: float, reference: Parameter | None) -> None:
    port = _CONDUCTIVE[domain][2]

    def law(s, a):
        ref = s[reference.name] if reference is not None else 0.0
        return [through(s, port, domain) - a * s.scale * (across(s, port, domain) - ref)]

    fault_element(
        kind=kind, fault_class="connector", domain=domain, type_name=type_name, doc=doc, discrete=False,
        ports=(Port(port, domain, "the node the fault is attached to"),), law=law, prefix=prefix, pins=1,
        scale=(scale_unit, scale_default, scale_doc), parameters=(reference,) if reference is not None else (),
    )


_one_pin_conductive("electrical", "short_to_ground", "ShortToGround", "shortToGround",
                    "Short to ground: a conductance a*scale from the node to ground.",
                    "conductance to ground at intensity 1", "S", 1e3, None)
_one_pin_conductive("hydraulic", "leakage", "Leakage", "leakage",
                    "Leakage to tank: a laminar flow a*scale*(p - p_tank) out of the node.",
                    "leakage conductance at intensity 1", "m3/(s.Pa)", 1e-11,
                    Parameter("p_tank", "Pa", 0.0, "pressure of the tank the leak drains to", faultable=False))
_one_pin_conductive("thermal", "heat_loss", "HeatLoss", "heatLoss",
                    "Heat loss to ambient: a conductance a*scale from the node to T_ambient.",
                    "thermal conductance to ambient at intensity 1", "W/K", 10.0,
                    Parameter("T_ambient", "K", 293.15, "ambient temperature", min=0.0, faultable=False))


@dataclass(frozen=True)
class _Mech:
    """Names, units and defaults of one mechanical domain's fault elements."""

    pos_unit: str
    force_unit: str
    c_unit: str
    c_default: float
    d_unit: str
    d_default: float
    delta_default: float
    stick_default: float
    play_default: float


_MECH = {
    "translational": _Mech("m", "N", "N/m", 1e8, "N.s/m", 1e4, 1e-4, 1e4, 1e-3),
    "rotational": _Mech("rad", "N.m", "N.m/rad", 1e6, "N.m.s/rad", 1e2, 1e-3, 1e3, 1e-2),
}


def _compliant(domain: str):
    """Relative motion of flange_b against flange_a and the force f = flange_b.<through>."""
    acr, thr, m = DOMAINS[domain].across, DOMAINS[domain].through, _MECH[domain]
    ports = (Port("flange_a", domain, "side of the original node"), Port("flange_b", domain, "side of the split-off port"))
    # the connection starts undeflected: the nominal model's initial state stays where it was
    variables = (Variable("s_rel", m.pos_unit, "relative position flange_b - flange_a", given=True),
                 Variable("v_rel", f"{m.pos_unit}/s", "relative speed"),
                 Variable("f", m.force_unit, "force (torque) transmitted, = flange_b through variable"))

    def base(s):
        return [
            s.s_rel - (s[f"flange_b.{acr}"] - s[f"flange_a.{acr}"]),
            s.v_rel - ex.der(s.s_rel),
            s[f"flange_b.{thr}"] - s.f,
            s[f"flange_a.{thr}"] + s.f,
        ]

    return ports, variables, base


def _mechanical(domain: str) -> None:
    m = _MECH[domain]
    ports, variables, base = _compliant(domain)
    cap = domain.capitalize()
    reg = (Parameter("c_reg", m.c_unit, m.c_default, "stiffness of the intact connection (regularisation)",
                     min=0.0, min_inclusive=False, faultable=False),
           Parameter("d_reg", m.d_unit, m.d_default, "damping of the intact connection (regularisation)",
                     min=0.0, faultable=False))

    def intact(s):
        return s.c_reg * s.s_rel + s.d_reg * s.v_rel

    open_drag = Parameter("d_open", m.d_unit, 1e-6 * m.d_default,
                          "viscous drag left across the break (keeps a massless flange determined)",
                          min=0.0, min_inclusive=False, faultable=False)
    fault_element(
        kind="breakage", fault_class="connector", domain=domain, type_name="Breakage", discrete=True,
        doc=f"{cap} breakage: the connection transmits only a small drag d_open*v_rel while active.",
        ports=ports, variables=variables, parameters=(*reg, open_drag), prefix="broken", pins=2,
        # the drag left when broken keeps a flange without mass (a brake's, a spring end) determined,
        # as G_open does for an open electrical contact
        law=lambda s, a: [*base(s), s.f - ((1 - a) * intact(s) + a * s.d_open * s.v_rel)],
        scale=("", 1.0, "unused (the connection is broken when active)"),
    )
    fault_element(
        kind="loose_coupling", fault_class="connector", domain=domain, type_name="LooseCoupling", discrete=False,
        doc=f"{cap} loose coupling: stiffness and damping fall to the fraction scale at intensity 1.",
        ports=ports, variables=variables, parameters=reg, prefix="looseCoupling", pins=2,
        # a compliance growing linearly with a (1/scale times the intact one at a = 1): the
        # stiffness falls to 1/(1 + 0.1*(1/scale - 1)) at a = 0.1, recognisable for small scales
        law=lambda s, a: [*base(s), s.f - intact(s) / (1 + a * (1 / s.scale - 1))],
        scale=("", 0.01, "fraction of the stiffness and damping left at intensity 1"),
    )

    def backlash(s, a):
        half = 0.5 * s.scale * a
        in_gap = ex.logical_and(ex.rel(">", half, s.s_rel), ex.rel(">", s.s_rel, -half))
        deflection = s.s_rel - ex.smin(ex.smax(s.s_rel, -half), half)
        # a small drag inside the play keeps v_rel determined where one flange has no mass; the
        # contact at its ends is damped by d_contact, so an impact is mostly plastic
        return [*base(s), s.f - ex.ifelse(in_gap, s.d_gap * s.v_rel,
                                          s.c_reg * deflection + s.d_contact * s.v_rel)]

    contact_damping = Parameter("d_contact", m.d_unit, 100.0 * m.d_default,
                                "damping of the contact at the ends of the play (an impact is mostly plastic)",
                                min=0.0, faultable=False)
    gap_drag = Parameter("d_gap", m.d_unit, 1e-4 * m.d_default,
                         "viscous drag inside the play (keeps a massless flange determined)",
                         min=0.0, min_inclusive=False, faultable=False)
    fault_element(
        kind="backlash", fault_class="connector", domain=domain, type_name="Backlash", discrete=False,
        doc=f"{cap} backlash: a play of total width scale*intensity in the connection (elastic contact).",
        ports=ports, variables=variables, parameters=(*reg, gap_drag, contact_damping), prefix="backlash", pins=2,
        law=backlash,
        scale=(m.pos_unit, m.play_default, "total play at intensity 1"),
    )

    acr, thr = DOMAINS[domain].across, DOMAINS[domain].through

    def sticking(s, a):
        v = ex.der(s[f"flange.{acr}"])
        force = a * s.scale
        # Dahl bristle model: w -> sign(v) while sliding, |w| < 1 while stuck, so the friction
        # force*w holds any load below `force` with the flange at rest (no creep)
        return [
            s.w_dot - (v - ex.absolute(v) * s.w) / s.delta,
            s.w_dot - ex.der(s.w),
            s[f"flange.{thr}"] - force * (s.w + s.tau_w * s.w_dot),
        ]

    fault_element(
        kind="sticking", fault_class="connector", domain=domain, type_name="Sticking", discrete=False,
        doc=f"{cap} sticking: friction against the housing of magnitude scale*intensity (Dahl bristle model: "
            f"the flange stops when the friction exceeds the driving load).",
        ports=(Port("flange", domain, "the node the fault is attached to"),),
        variables=(Variable("w", "", "normalised bristle deflection (friction = force*w)"),
                   Variable("w_dot", "1/s", "rate of w")),
        parameters=(Parameter("delta", m.pos_unit, m.delta_default, "presliding displacement of the bristles",
                              min=0.0, min_inclusive=False, faultable=False),
                    Parameter("tau_w", "s", 1e-3, "bristle damping time", min=0.0, faultable=False)),
        law=sticking, prefix="sticking", pins=1,
        scale=(m.force_unit, m.stick_default, "friction force (torque) at intensity 1"),
    )


_mechanical("translational")
_mechanical("rotational")
