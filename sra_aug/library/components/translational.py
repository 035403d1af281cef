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
    f_c = -s.c * ex.power(ex.absolute(s.s_rel - s.s_rel0), s.n)
    # MSL: the damping force is limited by the spring force, |f_d| <= |f_c|, so the contact never
    # pulls and the force is continuous where contact begins. The clip is min/max, not further
    # relations (MSL writes it with noEvent): their surfaces would coincide with the contact's.
    f_d = ex.smax(f_c, ex.smin(-f_c, s.d * s.v_rel))
    return [s.f - ex.ifelse(contact, f_c + f_d, 0.0)]


ElastoGap = register(define(
    "translational.ElastoGap",
    "End stop (MSL ElastoGap): in contact (s_rel < s_rel0) f = f_c + f_d with the spring force "
    "f_c = -c*|s_rel - s_rel0|^n and the damping force d*v_rel limited to |f_d| <= |f_c|, else f = 0; the "
    "contact only pushes and its force is continuous.",
    extends=(PartialCompliantWithRelativeStates,),
    parameters=(
        Parameter("c", "N/m", 1e6, "contact stiffness (N/m^n for n != 1)", min=0.0),
        Parameter("d", "N.s/m", 1e3, "contact damping", min=0.0),
        Parameter("s_rel0", "m", 0.0, "gap: relative position at which contact begins"),
        Parameter("n", "", 1.0, "exponent of the spring force (n > 1: Hertzian contact)", min=1.0),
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

Position = mech.position_source(NAMING, PartialOneFlange)
Speed = mech.speed_source(NAMING, PartialOneFlange)
Accelerate = mech.accelerate_source(NAMING, PartialOneFlange)
QuadraticSpeedDependentForce = mech.quadratic_effort(NAMING, PartialOneFlange)
MultiSensor = mech.multi_sensor(NAMING, PartialTwoFlanges)
AccSensor = mech.acc_sensor(NAMING, PartialOneFlange)
RelSpeedSensor = mech.rel_sensor(NAMING, PartialTwoFlanges, speed=True)
RelPositionSensor = mech.rel_sensor(NAMING, PartialTwoFlanges, speed=False)

Rod = register(define(
    "translational.Rod",
    "Massless rigid rod of length L: flange_b.s = flange_a.s + L, flange_a.f + flange_b.f = 0.",
    extends=(PartialRigid,),
    equations=lambda s: [s["flange_a.f"] + s["flange_b.f"]],
))
