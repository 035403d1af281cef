"""ConnectorFaults: two-pin faults inserted at a port, one-pin faults attached to a node.

Two-pin elements carry the flow between the split-off port and its node. Intact, they are an
ideal connection, which no element can be exactly, so when a two-pin fault is neutral for the
whole run it is removed and its two nodes merged (:func:`sra_aug.scenario.neutral.neutralize`);
while a fault that switches on during the run is still inactive, the element is a small
regularising resistance (or a stiff spring-damper in mechanics) whose effect is bounded in
docs/faults.md. One-pin elements vanish exactly at zero: their through variable is ``a*(...)``.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS, Domain
from sra_aug.library.faults.base import across, domain_partial, fault_element, through
from sra_aug.library.types import Parameter, Port, Variable


def _two_pin_conductive(domain: str, r_closed: float, scale: float,
                        *kinds: tuple[str, str, str, bool, str]) -> None:
    """The two-pin contact faults of one conductive domain: (kind, type, prefix, discrete, doc) each,
    with the intact contact's resistance ``r_closed`` and the resistance scale's default ``scale``;
    names and units from the domain record."""
    for kind, type_name, prefix, discrete, doc in kinds:
        _two_pin_contact(DOMAINS[domain], kind, type_name, prefix, discrete, doc, r_closed, scale)


def _two_pin_contact(d: Domain, kind: str, type_name: str, prefix: str, discrete: bool, doc: str, r_closed: float,
                     scale: float) -> None:
    """One two-pin contact between the domain's two ports: a resistance growing with the level,
    the open-circuit conductance G_open in parallel."""
    domain, (a_name, b_name) = d.name, d.ports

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
        law=law, prefix=prefix, pins=2, estimator="" if discrete else "contact",
        scale=(d.resistance_unit, scale, "unused (the contact is fully open when active)") if discrete else
        (d.resistance_unit, scale,
         "resistance added at intensity 0.5: R = (R_closed + scale*a)/(1 - a), then G_open in parallel"),
        parameters=(Parameter("R_closed", d.resistance_unit, r_closed,
                              "resistance of the intact contact (regularisation before a later onset)",
                              min=0.0, min_inclusive=False, faultable=False),
                    # the conductance of an opened path keeps the model regular when the opened
                    # branch holds a state of its own (an inductor's current, a pipe's flow)
                    Parameter("G_open", d.conductance_unit, d.insulation,
                              "conductance left when fully open (keeps an opened inductive branch regular)",
                              min=0.0, min_inclusive=False, faultable=False)),
    )


_two_pin_conductive(
    "electrical", 1e-6, 1.0,
    ("loose_contact", "LooseContact", "looseContact", False,
     "Loose contact: a contact resistance growing with intensity, open at intensity 1."),
    ("open", "OpenContact", "open", True, "Open contact: the connection is broken while active (no current)."))
_two_pin_conductive(
    "hydraulic", 1e6, 1e10,
    ("obstruction", "Obstruction", "obstruction", False,
     "Obstruction: a flow resistance growing with intensity, blocked at intensity 1."),
    ("clogging", "Clogging", "clogging", True, "Clogging: the line is blocked while active (no flow)."))
_two_pin_conductive(
    "thermal", 1e-6, 1.0,
    ("contact_loss", "ContactLoss", "contactLoss", False,
     "Thermal contact loss: a contact resistance growing with intensity, insulating at 1."))


def _one_pin_conductive(domain: str, kind: str, type_name: str, prefix: str, doc: str, scale_doc: str,
                        scale_default: float, reference: Parameter | None) -> None:
    port = DOMAINS[domain].port

    def law(s, a):
        ref = s[reference.name] if reference is not None else 0.0
        return [through(s, port, domain) - a * s.scale * (across(s, port, domain) - ref)]

    fault_element(
        kind=kind, fault_class="connector", domain=domain, type_name=type_name, doc=doc, discrete=False,
        ports=(Port(port, domain, "the node the fault is attached to"),), law=law, prefix=prefix, pins=1,
        estimator="grounding", reference=reference.name if reference is not None else "",
        scale=(DOMAINS[domain].conductance_unit, scale_default, scale_doc), parameters=(reference,) if reference is not None else (),
    )


_one_pin_conductive("electrical", "short_to_ground", "ShortToGround", "shortToGround",
                    "Short to ground: a conductance a*scale from the node to ground.",
                    "conductance to ground at intensity 1", 1e3, None)
_one_pin_conductive("hydraulic", "leakage", "Leakage", "leakage",
                    "Leakage to tank: a laminar flow a*scale*(p - p_tank) out of the node.",
                    "leakage conductance at intensity 1", 1e-11,
                    Parameter("p_tank", "Pa", 0.0, "pressure of the tank the leak drains to", faultable=False))
_one_pin_conductive("thermal", "heat_loss", "HeatLoss", "heatLoss",
                    "Heat loss to ambient: a conductance a*scale from the node to T_ambient.",
                    "thermal conductance to ambient at intensity 1", 10.0,
                    Parameter("T_ambient", "K", 293.15, "ambient temperature", min=0.0, faultable=False))


def _mechanical(domain: str, stiffness: float, damping: float, presliding: float, friction: float,
                play: float) -> None:
    """The connector faults of one mechanical domain, with the defaults of the intact connection's
    regularising ``stiffness`` and ``damping``, the sticking's ``presliding`` displacement and
    ``friction`` scale, and the backlash's ``play``; names and units from the domain record."""
    d = DOMAINS[domain]
    acr, thr, rel, vrel = d.across, d.through, d.rel, d.speed_rel
    cap = domain.capitalize()
    # the compliant partial (rel = flange_b - flange_a, the through variable acting on flange_b),
    # with the connection starting undeflected: the nominal model's initial state stays where it was
    compliant = (domain_partial(domain, "PartialCompliantWithRelativeStates"),)
    ports = (Port("flange_a", domain, "side of the original node"),
             Port("flange_b", domain, "side of the split-off port"))
    variables = (Variable(rel, d.across_unit, f"relative {d.mechanics.pos_word} flange_b.{acr} - flange_a.{acr}",
                          given=True),)
    reg = (Parameter("c_reg", d.stiffness_unit, stiffness, "stiffness of the intact connection (regularisation)",
                     min=0.0, min_inclusive=False, faultable=False),
           Parameter("d_reg", d.damping_unit, damping, "damping of the intact connection (regularisation)",
                     min=0.0, faultable=False))

    def intact(s):
        return s.c_reg * s[rel] + s.d_reg * s[vrel]

    open_drag = Parameter("d_open", d.damping_unit, 1e-6 * damping,
                          "viscous drag left across the break (keeps a massless flange determined)",
                          min=0.0, min_inclusive=False, faultable=False)
    fault_element(
        kind="breakage", fault_class="connector", domain=domain, type_name="Breakage", discrete=True,
        doc=f"{cap} breakage: the connection transmits only a small drag d_open*{vrel} while active.",
        ports=ports, variables=variables, parameters=(*reg, open_drag), prefix="broken", pins=2, extends=compliant,
        # the drag left when broken keeps a flange without mass (a brake's, a spring end) determined,
        # as G_open does for an open electrical contact
        law=lambda s, a: [s[thr] - ((1 - a) * intact(s) + a * s.d_open * s[vrel])],
        scale=("", 1.0, "unused (the connection is broken when active)"),
    )
    fault_element(
        kind="loose_coupling", fault_class="connector", domain=domain, type_name="LooseCoupling", discrete=False,
        doc=f"{cap} loose coupling: stiffness and damping fall to the fraction scale at intensity 1.",
        ports=ports, variables=variables, parameters=reg, prefix="looseCoupling", pins=2, extends=compliant,
        estimator="mechanical_two_pin",
        # a compliance growing linearly with a (1/scale times the intact one at a = 1): the
        # stiffness falls to 1/(1 + 0.1*(1/scale - 1)) at a = 0.1, recognisable for small scales
        law=lambda s, a: [s[thr] - intact(s) / (1 + a * (1 / s.scale - 1))],
        scale=("", 0.01, "fraction of the stiffness and damping left at intensity 1"),
    )

    def backlash(s, a):
        half = 0.5 * s.scale * a
        side = ex.sign(s[rel])  # the end of the play the contact is at
        penetration = ex.absolute(s[rel]) - half  # past that end (< 0 inside the play)
        # the contact's force, and how hard it pushes the flanges apart (side*contact, but
        # negative in the middle of the play, rel = 0): a damped contact can only push. The force
        # keeps sign(rel) out of the damping term, which the solver divides by
        contact = s.c_reg * (s[rel] - side * half) + s.d_contact * s[vrel]
        push = s.c_reg * penetration + s.d_contact * side * s[vrel]
        # the play as a latch: left where the contact would pull (and the play is open), entered
        # where the flanges reach an end moving outwards. A contact holding a load a spring
        # deflection far below the solver's tolerance on rel (a broken hub's drag on a backlash
        # in the vehicle: 6e-9 rad at rel = 2.5e-3 rad) stays closed as long as it pushes; a
        # geometric test |rel| < half was crossed by the integration error and the play switched
        # every 0.6 ms (docs/faults.md). At intensity 0 (kept in place, inactive) the play never
        # opens (half > 0 fails), so the element is the intact connection without any event.
        in_gap = ex.latch([[half, -push]], [[penetration, side * s[vrel]]])
        # a small drag inside the play keeps the relative speed determined where one flange has
        # no mass; the contact at its ends is damped by d_contact, so an impact is mostly plastic
        return [s[thr] - ex.ifelse(in_gap, s.d_gap * s[vrel], contact)]

    contact_damping = Parameter("d_contact", d.damping_unit, 100.0 * damping,
                                "damping of the contact at the ends of the play (an impact is mostly plastic)",
                                min=0.0, faultable=False)
    gap_drag = Parameter("d_gap", d.damping_unit, 1e-4 * damping,
                         "viscous drag inside the play (keeps a massless flange determined)",
                         min=0.0, min_inclusive=False, faultable=False)
    fault_element(
        kind="backlash", fault_class="connector", domain=domain, type_name="Backlash", discrete=False,
        doc=f"{cap} backlash: a play of total width scale*intensity in the connection (elastic contact).",
        ports=ports, variables=variables, parameters=(*reg, gap_drag, contact_damping), prefix="backlash", pins=2,
        extends=compliant, law=backlash, estimator="mechanical_two_pin",
        scale=(d.across_unit, play, "total play at intensity 1"),
    )

    def sticking(s, a):
        v = ex.der(s[f"{d.port}.{acr}"])
        force = a * s.scale
        # Dahl bristle model: w -> sign(v) while sliding, |w| < 1 while stuck, so the friction
        # force*w holds any load below `force` with the flange at rest (no creep)
        rate = (v - ex.absolute(v) * s.w) / s.delta
        # the friction is written with the rate itself, not w_dot: solved for w_dot it would divide
        # by force*tau_w, zero while the fault is inactive (intensity 0, kept in place)
        return [
            s.w_dot - rate,
            s.w_dot - ex.der(s.w),
            s[f"{d.port}.{thr}"] - force * (s.w + s.tau_w * rate),
        ]

    fault_element(
        kind="sticking", fault_class="connector", domain=domain, type_name="Sticking", discrete=False,
        doc=f"{cap} sticking: friction against the housing of magnitude scale*intensity (Dahl bristle model: "
            f"the flange stops when the friction exceeds the driving load).",
        ports=(Port(d.port, domain, "the node the fault is attached to"),),
        variables=(Variable("w", "", "normalised bristle deflection (friction = force*w)"),
                   Variable("w_dot", "1/s", "rate of w")),
        parameters=(Parameter("delta", d.across_unit, presliding, "presliding displacement of the bristles",
                              min=0.0, min_inclusive=False, faultable=False),
                    Parameter("tau_w", "s", 1e-3, "bristle damping time", min=0.0, faultable=False)),
        law=sticking, prefix="sticking", pins=1, estimator="sticking",
        scale=(d.through_unit, friction, "friction force (torque) at intensity 1"),
    )


_mechanical("translational", stiffness=1e8, damping=1e4, presliding=1e-4, friction=1e4, play=1e-3)
_mechanical("rotational", stiffness=1e6, damping=1e2, presliding=1e-3, friction=1e3, play=1e-2)
