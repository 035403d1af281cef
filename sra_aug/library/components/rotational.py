"""1-D rotational mechanics (Modelica.Mechanics.Rotational names): flanges carry phi [rad] and tau [N.m].

A flange torque is positive when it acts on the component in the +phi direction, so a source
driving its flange in +phi has flange.tau = -tau.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components import coulomb
from sra_aug.library.components import mechanics as mech
from sra_aug.library.components.friction import saturated
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import Parameter, Port, Variable, define, register

NAMING = DOMAINS["rotational"]  # names, units and words of the shared mechanical laws

PartialTwoFlanges = mech.two_flanges(NAMING)
PartialCompliant = mech.compliant(NAMING, PartialTwoFlanges)
PartialCompliantWithRelativeStates = mech.compliant_with_relative_states(NAMING, PartialCompliant)
PartialOneFlange = mech.one_flange(NAMING)
PartialOneFlangeAndSupport = mech.one_flange_and_support(NAMING, PartialOneFlange)
PartialTwoFlangesAndSupport = mech.two_flanges_and_support(NAMING, PartialTwoFlanges)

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

Spring = mech.spring(NAMING, PartialCompliant)
Damper = mech.damper(NAMING, PartialCompliantWithRelativeStates)
SpringDamper = mech.spring_damper(NAMING, PartialCompliantWithRelativeStates)
Fixed = mech.fixed(NAMING, PartialOneFlange)
Torque = mech.effort_source(NAMING, PartialOneFlangeAndSupport)
ConstantTorque = mech.constant_effort(NAMING, PartialOneFlangeAndSupport)
StepTorque = mech.step_effort(NAMING, PartialOneFlangeAndSupport)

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


RegularisedBrake = register(define(
    "rotational.RegularisedBrake",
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

AngleSensor = mech.position_sensor(NAMING, PartialOneFlange)
SpeedSensor = mech.speed_sensor(NAMING, PartialOneFlange)
TorqueSensor = mech.effort_sensor(NAMING, PartialTwoFlanges)

BearingFriction = coulomb.rigid_friction(
    NAMING, PartialTwoFlangesAndSupport, "BearingFriction",
    "Coulomb friction in the bearings of rigidly joined flanges against their housing, exact stuck mode "
    "(MSL BearingFriction): phi = flange.phi - phi_support, sliding torque tau_pos(w) forward and -tau_pos(-w) "
    "backward, break-away torque peak*tau_pos(0); while stuck a = 0 exactly.", "torque")
Brake = coulomb.rigid_friction(
    NAMING, PartialTwoFlangesAndSupport, "Brake",
    "Brake between rigidly joined flanges and their housing, exact stuck mode (MSL Brake): phi = flange.phi - "
    "phi_support, normal force fn = fn_max*f_normalized, sliding torque cgeo*fn*mu_pos(|w|) against w, "
    "break-away torque peak*cgeo*fn*mu_pos(0); free (tau = 0) while fn <= 0; while stuck a = 0 exactly.", "mu")
Clutch = coulomb.compliant_friction(
    NAMING, PartialCompliantWithRelativeStates, "Clutch",
    "Clutch between flange_a and flange_b, exact stuck mode (MSL Clutch): normal force fn = fn_max*f_normalized, "
    "sliding torque cgeo*fn*mu_pos(|w_rel|) against w_rel, break-away torque peak*cgeo*fn*mu_pos(0); free "
    "(tau = 0) while fn <= 0; while stuck a_rel = 0 exactly.")

Position = mech.position_source(NAMING, PartialOneFlangeAndSupport)
Speed = mech.speed_source(NAMING, PartialOneFlangeAndSupport)
Accelerate = mech.accelerate_source(NAMING, PartialOneFlangeAndSupport)
Move = mech.move_source(NAMING, PartialOneFlangeAndSupport)
QuadraticSpeedDependentTorque = mech.quadratic_effort(NAMING, PartialOneFlangeAndSupport)
MultiSensor = mech.multi_sensor(NAMING, PartialTwoFlanges)
OneWayClutch = coulomb.one_way_clutch(
    NAMING, PartialCompliantWithRelativeStates, "OneWayClutch",
    "Freewheel in parallel with a clutch (MSL OneWayClutch): w_rel >= 0 always, stuck (a_rel = 0) whatever "
    "backward torque acts; forward it slides against cgeo*fn*mu_pos(w_rel), fn = fn_max*f_normalized "
    "(0 while f_normalized <= 0), and breaks away at max(peak, 1.0001)*cgeo*fn*mu_pos(0).")
