"""1-D rotational mechanics (Modelica.Mechanics.Rotational names): flanges carry phi [rad] and tau [N.m].

A flange torque is positive when it acts on the component in the +phi direction, so a source
driving its flange in +phi has flange.tau = -tau.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components.friction import saturated
from sra_aug.library.types import Parameter, Port, Variable, define, register

Flange = "rotational"

PartialTwoFlanges = define(
    "rotational.PartialTwoFlanges",
    "Two flanges flange_a and flange_b.",
    ports=(Port("flange_a", Flange, "left flange"), Port("flange_b", Flange, "right flange")),
    abstract=True,
)

PartialCompliant = define(
    "rotational.PartialCompliant",
    "Massless compliant element: phi_rel = flange_b.phi - flange_a.phi, tau acts on flange_b and -tau on flange_a.",
    extends=(PartialTwoFlanges,),
    variables=(
        Variable("phi_rel", "rad", "relative angle flange_b.phi - flange_a.phi"),
        Variable("tau", "N.m", "torque through the element"),
    ),
    equations=lambda s: [
        s.phi_rel - (s["flange_b.phi"] - s["flange_a.phi"]),
        s["flange_b.tau"] - s.tau,
        s["flange_a.tau"] + s.tau,
    ],
    abstract=True,
)

PartialCompliantWithRelativeStates = define(
    "rotational.PartialCompliantWithRelativeStates",
    "Compliant element that also has the relative speed w_rel = der(phi_rel).",
    extends=(PartialCompliant,),
    variables=(Variable("w_rel", "rad/s", "relative speed der(phi_rel)"),),
    equations=lambda s: [s.w_rel - ex.der(s.phi_rel)],
    abstract=True,
)

PartialOneFlange = define(
    "rotational.PartialOneFlange",
    "One flange.",
    ports=(Port("flange", Flange, "flange"),),
    abstract=True,
)

Inertia = register(define(
    "rotational.Inertia",
    "Rotating rigid body: phi = flange_a.phi = flange_b.phi, w = der(phi), a = der(w), J*a = flange_a.tau + flange_b.tau.",
    extends=(PartialTwoFlanges,),
    parameters=(Parameter("J", "kg.m2", 1.0, "moment of inertia", min=0.0, min_inclusive=False),),
    variables=(
        Variable("phi", "rad", "angle"),
        Variable("w", "rad/s", "angular speed"),
        Variable("a", "rad/s2", "angular acceleration"),
    ),
    equations=lambda s: [
        s["flange_a.phi"] - s.phi,
        s["flange_b.phi"] - s.phi,
        s.w - ex.der(s.phi),
        s.a - ex.der(s.w),
        s.J * s.a - (s["flange_a.tau"] + s["flange_b.tau"]),
    ],
))

Spring = register(define(
    "rotational.Spring",
    "Linear torsional spring: tau = c*(phi_rel - phi_rel0).",
    extends=(PartialCompliant,),
    parameters=(
        Parameter("c", "N.m/rad", 1.0, "spring constant", min=0.0),
        Parameter("phi_rel0", "rad", 0.0, "unstretched angle"),
    ),
    equations=lambda s: [s.tau - s.c * (s.phi_rel - s.phi_rel0)],
))

Damper = register(define(
    "rotational.Damper",
    "Linear torsional damper: tau = d*w_rel.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(Parameter("d", "N.m.s/rad", 1.0, "damping constant", min=0.0),),
    equations=lambda s: [s.tau - s.d * s.w_rel],
))

SpringDamper = register(define(
    "rotational.SpringDamper",
    "Torsional spring and damper in parallel: tau = c*(phi_rel - phi_rel0) + d*w_rel.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(
        Parameter("c", "N.m/rad", 1.0, "spring constant", min=0.0),
        Parameter("d", "N.m.s/rad", 1.0, "damping constant", min=0.0),
        Parameter("phi_rel0", "rad", 0.0, "unstretched angle"),
    ),
    equations=lambda s: [s.tau - (s.c * (s.phi_rel - s.phi_rel0) + s.d * s.w_rel)],
))

Fixed = register(define(
    "rotational.Fixed",
    "Flange fixed at angle phi0.",
    extends=(PartialOneFlange,),
    parameters=(Parameter("phi0", "rad", 0.0, "fixed angle"),),
    equations=lambda s: [s["flange.phi"] - s.phi0],
))

Torque = register(define(
    "rotational.Torque",
    "Torque source driven by the signal input u [N.m], driving its flange in +phi: flange.tau = -u.",
    extends=(PartialOneFlange,),
    ports=(Port("u", "signal", "driving torque [N.m]", causality="input"),),
    equations=lambda s: [s["flange.tau"] + s.u],
    tags=("source",),
))

ConstantTorque = register(define(
    "rotational.ConstantTorque",
    "Constant torque tau driving its flange in +phi: flange.tau = -tau.",
    extends=(PartialOneFlange,),
    parameters=(Parameter("tau", "N.m", 1.0, "driving torque"),),
    equations=lambda s: [s["flange.tau"] + s.tau],
    tags=("source",),
))

StepTorque = register(define(
    "rotational.StepTorque",
    "Torque stepping from offset to offset + tau at t_start, driving in +phi.",
    extends=(PartialOneFlange,),
    parameters=(
        Parameter("tau", "N.m", 1.0, "height of the step"),
        Parameter("offset", "N.m", 0.0, "torque before the step"),
        Parameter("t_start", "s", 0.0, "time of the step", faultable=False),
    ),
    equations=lambda s: [s["flange.tau"] + s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s.tau, 0.0)],
    tags=("source",),
))

IdealGear = register(define(
    "rotational.IdealGear",
    "Ideal gear without inertia or losses: phi_a = ratio*phi_b, ratio*flange_a.tau + flange_b.tau = 0.",
    extends=(PartialTwoFlanges,),
    parameters=(Parameter("ratio", "", 1.0, "transmission ratio flange_a.phi/flange_b.phi"),),
    variables=(Variable("phi_a", "rad", "angle of flange_a"), Variable("phi_b", "rad", "angle of flange_b")),
    equations=lambda s: [
        s.phi_a - s["flange_a.phi"],
        s.phi_b - s["flange_b.phi"],
        s.phi_a - s.ratio * s.phi_b,
        s.ratio * s["flange_a.tau"] + s["flange_b.tau"],
    ],
))


def _brake(s) -> list:
    f_normal = ex.ifelse(ex.rel(">", s.u, 0.0), s.u, 0.0)
    return [s.tau - s.mu * s.r_eff * s.param("nSurfaces") * f_normal * saturated(s.w_rel, s.w_eps)]


Brake = register(define(
    "rotational.Brake",
    "Disc brake between flange_a and flange_b: tau = mu*r_eff*nSurfaces*max(u, 0)*sat(w_rel/w_eps) with the "
    "normal force u [N]; sticking is regularised (creep speed below w_eps while the torque is below the limit).",
    extends=(PartialCompliantWithRelativeStates,),
    ports=(Port("u", "signal", "normal force pressing the pads [N]", causality="input"),),
    parameters=(
        Parameter("mu", "", 0.4, "friction coefficient of the pads", min=0.0),
        Parameter("r_eff", "m", 0.1, "effective friction radius", min=0.0),
        Parameter("nSurfaces", "", 2, "number of friction surfaces", min=1, faultable=False, kind="integer"),
        Parameter("w_eps", "rad/s", 1e-3, "regularisation speed: bound of the creep speed while sticking",
                  min=0.0, min_inclusive=False, faultable=False),
    ),
    equations=_brake,
))

IdealRollingWheel = register(define(
    "rotational.IdealRollingWheel",
    "Wheel rolling without slip: flange_b.s = radius*flange_a.phi, radius*flange_b.f + flange_a.tau = 0 "
    "(rotational flange_a, translational flange_b).",
    ports=(
        Port("flange_a", "rotational", "wheel axle"),
        Port("flange_b", "translational", "contact point on the road"),
    ),
    parameters=(Parameter("radius", "m", 0.3, "wheel radius", min=0.0, min_inclusive=False),),
    equations=lambda s: [
        s["flange_b.s"] - s.radius * s["flange_a.phi"],
        s.radius * s["flange_b.f"] + s["flange_a.tau"],
    ],
))

AngleSensor = register(define(
    "rotational.AngleSensor",
    "Ideal angle sensor: y = flange.phi, no torque.",
    extends=(PartialOneFlange,),
    ports=(Port("y", "signal", "angle [rad]", causality="output"),),
    equations=lambda s: [s["flange.tau"], s.y - s["flange.phi"]],
    tags=("sensor",),
))

SpeedSensor = register(define(
    "rotational.SpeedSensor",
    "Ideal speed sensor: y = der(flange.phi), no torque.",
    extends=(PartialOneFlange,),
    ports=(Port("y", "signal", "angular speed [rad/s]", causality="output"),),
    equations=lambda s: [s["flange.tau"], s.y - ex.der(s["flange.phi"])],
    tags=("sensor",),
))

TorqueSensor = register(define(
    "rotational.TorqueSensor",
    "Ideal torque sensor between two flanges: y = flange_a.tau, rigid and massless.",
    extends=(PartialTwoFlanges,),
    ports=(Port("y", "signal", "torque from flange_a to flange_b [N.m]", causality="output"),),
    equations=lambda s: [
        s["flange_a.phi"] - s["flange_b.phi"],
        s["flange_a.tau"] + s["flange_b.tau"],
        s.y - s["flange_a.tau"],
    ],
    tags=("sensor",),
))
