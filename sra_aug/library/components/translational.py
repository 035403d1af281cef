"""1-D translational mechanics (Modelica.Mechanics.Translational names): flanges carry s [m] and f [N].

A flange force f is positive when it acts on the component in the +s direction (through
variables are positive into the component), so a source pushing its flange toward +s has
flange.f = -F.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components.friction import saturated
from sra_aug.library.types import Parameter, Port, Variable, define, register

Flange = "translational"

PartialTwoFlanges = define(
    "translational.PartialTwoFlanges",
    "Two flanges flange_a and flange_b.",
    ports=(Port("flange_a", Flange, "left flange"), Port("flange_b", Flange, "right flange")),
    abstract=True,
)

PartialRigid = define(
    "translational.PartialRigid",
    "Rigid body of length L with centre position s: flange_a.s = s - L/2, flange_b.s = s + L/2.",
    extends=(PartialTwoFlanges,),
    parameters=(Parameter("L", "m", 0.0, "length of the body", min=0.0, faultable=False),),
    variables=(Variable("s", "m", "position of the centre"),),
    equations=lambda s: [s["flange_a.s"] - (s.s - s.L / 2.0), s["flange_b.s"] - (s.s + s.L / 2.0)],
    abstract=True,
)

PartialCompliant = define(
    "translational.PartialCompliant",
    "Massless compliant element: s_rel = flange_b.s - flange_a.s, f acts on flange_b and -f on flange_a.",
    extends=(PartialTwoFlanges,),
    variables=(
        Variable("s_rel", "m", "relative position flange_b.s - flange_a.s"),
        Variable("f", "N", "force through the element (pulls the flanges together for f > 0)"),
    ),
    equations=lambda s: [
        s.s_rel - (s["flange_b.s"] - s["flange_a.s"]),
        s["flange_b.f"] - s.f,
        s["flange_a.f"] + s.f,
    ],
    abstract=True,
)

PartialCompliantWithRelativeStates = define(
    "translational.PartialCompliantWithRelativeStates",
    "Compliant element that also has the relative speed v_rel = der(s_rel).",
    extends=(PartialCompliant,),
    variables=(Variable("v_rel", "m/s", "relative speed der(s_rel)"),),
    equations=lambda s: [s.v_rel - ex.der(s.s_rel)],
    abstract=True,
)

PartialOneFlange = define(
    "translational.PartialOneFlange",
    "One flange.",
    ports=(Port("flange", Flange, "flange"),),
    abstract=True,
)

Mass = register(define(
    "translational.Mass",
    "Sliding mass: v = der(s), a = der(v), m*a = flange_a.f + flange_b.f.",
    extends=(PartialRigid,),
    parameters=(Parameter("m", "kg", 1.0, "mass", min=0.0, min_inclusive=False),),
    variables=(Variable("v", "m/s", "speed"), Variable("a", "m/s2", "acceleration")),
    equations=lambda s: [
        s.v - ex.der(s.s),
        s.a - ex.der(s.v),
        s.m * s.a - (s["flange_a.f"] + s["flange_b.f"]),
    ],
))

Spring = register(define(
    "translational.Spring",
    "Linear spring: f = c*(s_rel - s_rel0).",
    extends=(PartialCompliant,),
    parameters=(
        Parameter("c", "N/m", 1.0, "spring constant", min=0.0),
        Parameter("s_rel0", "m", 0.0, "unstretched length"),
    ),
    equations=lambda s: [s.f - s.c * (s.s_rel - s.s_rel0)],
))

Damper = register(define(
    "translational.Damper",
    "Linear damper: f = d*v_rel.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(Parameter("d", "N.s/m", 1.0, "damping constant", min=0.0),),
    equations=lambda s: [s.f - s.d * s.v_rel],
))

SpringDamper = register(define(
    "translational.SpringDamper",
    "Spring and damper in parallel: f = c*(s_rel - s_rel0) + d*v_rel.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(
        Parameter("c", "N/m", 1.0, "spring constant", min=0.0),
        Parameter("d", "N.s/m", 1.0, "damping constant", min=0.0),
        Parameter("s_rel0", "m", 0.0, "unstretched length"),
    ),
    equations=lambda s: [s.f - (s.c * (s.s_rel - s.s_rel0) + s.d * s.v_rel)],
))


def _elasto_gap(s) -> list:
    contact = ex.rel(">", s.s_rel0, s.s_rel)
    push = s.c * (s.s_rel - s.s_rel0) + s.d * s.v_rel
    # The damper may slow the separation but never pull the flanges together. The clip is a min,
    # not a second relation: without damping both would vanish on the same surface
    # s_rel = s_rel0, and their events would chatter.
    return [s.f - ex.ifelse(contact, ex.smin(push, 0.0), 0.0)]


ElastoGap = register(define(
    "translational.ElastoGap",
    "End stop: spring and damper act only in contact (s_rel < s_rel0): f = min(c*(s_rel - s_rel0) + d*v_rel, 0), "
    "else f = 0; the contact only pushes.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(
        Parameter("c", "N/m", 1e6, "contact stiffness", min=0.0),
        Parameter("d", "N.s/m", 1e3, "contact damping", min=0.0),
        Parameter("s_rel0", "m", 0.0, "gap: relative position at which contact begins"),
    ),
    equations=_elasto_gap,
))


def _friction(s) -> list:
    return [s.f - (s.F_prop * s.v_rel + s.F_Coulomb * saturated(s.v_rel, s.v_eps))]


Friction = register(define(
    "translational.Friction",
    "Coulomb and viscous friction between two flanges: f = F_prop*v_rel + F_Coulomb*sat(v_rel/v_eps). "
    "Sticking is regularised: below F_Coulomb the flanges creep with |v_rel| < v_eps.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(
        Parameter("F_prop", "N.s/m", 0.0, "viscous friction coefficient", min=0.0),
        Parameter("F_Coulomb", "N", 1.0, "Coulomb (sliding and sticking) friction force", min=0.0),
        Parameter("v_eps", "m/s", 1e-4, "regularisation speed: bound of the creep speed while sticking",
                  min=0.0, min_inclusive=False, faultable=False),
    ),
    equations=_friction,
))

Fixed = register(define(
    "translational.Fixed",
    "Flange fixed at position s0.",
    extends=(PartialOneFlange,),
    parameters=(Parameter("s0", "m", 0.0, "fixed position"),),
    equations=lambda s: [s["flange.s"] - s.s0],
))

Force = register(define(
    "translational.Force",
    "Force source driven by the signal input u [N], pushing its flange toward +s: flange.f = -u.",
    extends=(PartialOneFlange,),
    ports=(Port("u", "signal", "driving force [N]", causality="input"),),
    equations=lambda s: [s["flange.f"] + s.u],
    tags=("source",),
))

ConstantForce = register(define(
    "translational.ConstantForce",
    "Constant force F pushing its flange toward +s: flange.f = -F.",
    extends=(PartialOneFlange,),
    parameters=(Parameter("F", "N", 1.0, "driving force"),),
    equations=lambda s: [s["flange.f"] + s.F],
    tags=("source",),
))

StepForce = register(define(
    "translational.StepForce",
    "Force stepping from offset to offset + F at t_start, pushing toward +s.",
    extends=(PartialOneFlange,),
    parameters=(
        Parameter("F", "N", 1.0, "height of the step"),
        Parameter("offset", "N", 0.0, "force before the step"),
        Parameter("t_start", "s", 0.0, "time of the step", faultable=False),
    ),
    equations=lambda s: [s["flange.f"] + s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s.F, 0.0)],
    tags=("source",),
))

PositionSensor = register(define(
    "translational.PositionSensor",
    "Ideal position sensor: y = flange.s, no force.",
    extends=(PartialOneFlange,),
    ports=(Port("y", "signal", "position [m]", causality="output"),),
    equations=lambda s: [s["flange.f"], s.y - s["flange.s"]],
    tags=("sensor",),
))

SpeedSensor = register(define(
    "translational.SpeedSensor",
    "Ideal speed sensor: y = der(flange.s), no force.",
    extends=(PartialOneFlange,),
    ports=(Port("y", "signal", "speed [m/s]", causality="output"),),
    equations=lambda s: [s["flange.f"], s.y - ex.der(s["flange.s"])],
    tags=("sensor",),
))

ForceSensor = register(define(
    "translational.ForceSensor",
    "Ideal force sensor between two flanges: y = flange_a.f, rigid and massless.",
    extends=(PartialTwoFlanges,),
    ports=(Port("y", "signal", "force from flange_a to flange_b [N]", causality="output"),),
    equations=lambda s: [
        s["flange_a.s"] - s["flange_b.s"],
        s["flange_a.f"] + s["flange_b.f"],
        s.y - s["flange_a.f"],
    ],
    tags=("sensor",),
))
