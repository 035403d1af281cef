"""1-D translational mechanics (Modelica.Mechanics.Translational names): flanges carry s [m] and f [N].

A flange force f is positive when it acts on the component in the +s direction (through
variables are positive into the component), so a source pushing its flange toward +s has
flange.f = -F.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components import coulomb
from sra_aug.library.components import mechanics as mech
from sra_aug.library.components.friction import saturated
from sra_aug.library.types import Parameter, Variable, define, register

NAMING = mech.Naming(
    domain="translational", pos="s", flow="f", speed="v",
    pos_unit="m", flow_unit="N", speed_unit="m/s", stiffness_unit="N/m", damping_unit="N.s/m",
    pos_word="position", unstretched_word="length", flow_word="force",
    flow_doc="force through the element (pulls the flanges together for f > 0)", speed_word="speed",
    adjective="", effort="F", drive_verb="pushing", drive_direction="toward +s",
)

PartialTwoFlanges = mech.two_flanges(NAMING)

PartialRigid = define(
    "translational.PartialRigid",
    "Rigid body of length L with centre position s: flange_a.s = s - L/2, flange_b.s = s + L/2.",
    extends=(PartialTwoFlanges,),
    parameters=(Parameter("L", "m", 0.0, "length of the body", min=0.0, faultable=False),),
    variables=(Variable("s", "m", "position of the centre"),),
    equations=lambda s: [s["flange_a.s"] - (s.s - s.L / 2.0), s["flange_b.s"] - (s.s + s.L / 2.0)],
    abstract=True,
)

PartialCompliant = mech.compliant(NAMING, PartialTwoFlanges)
PartialCompliantWithRelativeStates = mech.compliant_with_relative_states(NAMING, PartialCompliant)
PartialOneFlange = mech.one_flange(NAMING)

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

Spring = mech.spring(NAMING, PartialCompliant)
Damper = mech.damper(NAMING, PartialCompliantWithRelativeStates)
SpringDamper = mech.spring_damper(NAMING, PartialCompliantWithRelativeStates)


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

Fixed = mech.fixed(NAMING, PartialOneFlange)
Force = mech.effort_source(NAMING, PartialOneFlange)
ConstantForce = mech.constant_effort(NAMING, PartialOneFlange)
StepForce = mech.step_effort(NAMING, PartialOneFlange)
PositionSensor = mech.position_sensor(NAMING, PartialOneFlange)
SpeedSensor = mech.speed_sensor(NAMING, PartialOneFlange)
ForceSensor = mech.effort_sensor(NAMING, PartialTwoFlanges)

SupportFriction = coulomb.rigid_friction(
    NAMING, PartialTwoFlanges, "SupportFriction",
    "Coulomb friction between rigidly joined flanges and the fixed housing, exact stuck mode (MSL "
    "SupportFriction, useSupport = false): sliding force f_pos(v) forward and -f_pos(-v) backward, break-away "
    "force peak*f_pos(0); while stuck a = 0 exactly.", "force")
Brake = coulomb.rigid_friction(
    NAMING, PartialTwoFlanges, "Brake",
    "Brake between rigidly joined flanges and the fixed housing, exact stuck mode (MSL Brake, useSupport = "
    "false): normal force fn = fn_max*f_normalized, sliding force cgeo*fn*mu_pos(|v|) against v, break-away "
    "force peak*cgeo*fn*mu_pos(0); free (f = 0) while fn <= 0; while stuck a = 0 exactly.", "mu")
