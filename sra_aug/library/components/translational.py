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
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import Parameter, Variable, define, register

NAMING = DOMAINS["translational"]  # names, units and words of the shared mechanical laws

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
PartialOneFlangeAndSupport = mech.one_flange_and_support(NAMING, PartialOneFlange)
PartialTwoFlangesAndSupport = mech.two_flanges_and_support(NAMING, PartialTwoFlanges)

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
Force = mech.effort_source(NAMING, PartialOneFlangeAndSupport)
ConstantForce = mech.constant_effort(NAMING, PartialOneFlangeAndSupport)
StepForce = mech.step_effort(NAMING, PartialOneFlangeAndSupport)
PositionSensor = mech.position_sensor(NAMING, PartialOneFlange)
SpeedSensor = mech.speed_sensor(NAMING, PartialOneFlange)
ForceSensor = mech.effort_sensor(NAMING, PartialTwoFlanges)

SupportFriction = coulomb.rigid_friction(
    NAMING, PartialTwoFlangesAndSupport, "SupportFriction",
    "Coulomb friction between rigidly joined flanges and their housing, exact stuck mode (MSL "
    "SupportFriction): s = flange.s - s_support, sliding force f_pos(v) forward and -f_pos(-v) backward, "
    "break-away force peak*f_pos(0); while stuck a = 0 exactly.", "force")
Brake = coulomb.rigid_friction(
    NAMING, PartialTwoFlangesAndSupport, "Brake",
    "Brake between rigidly joined flanges and their housing, exact stuck mode (MSL Brake): s = flange.s - "
    "s_support, normal force fn = fn_max*f_normalized, sliding force cgeo*fn*mu_pos(|v|) against v, break-away "
    "force peak*cgeo*fn*mu_pos(0); free (f = 0) while fn <= 0; while stuck a = 0 exactly.", "mu")

Position = mech.position_source(NAMING, PartialOneFlangeAndSupport)
Speed = mech.speed_source(NAMING, PartialOneFlangeAndSupport)
Accelerate = mech.accelerate_source(NAMING, PartialOneFlangeAndSupport)
Move = mech.move_source(NAMING, PartialOneFlangeAndSupport)
QuadraticSpeedDependentForce = mech.quadratic_effort(NAMING, PartialOneFlangeAndSupport)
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


def _mass_with_stop(s) -> list:
    upper, lower = s.smax - s.L / 2.0, s.smin + s.L / 2.0
    at_max, at_min = ex.rel(">=", s.s, upper), ex.rel(">=", lower, s.s)
    stribeck = s.F_Stribeck * ex.exp(-s.fexp * ex.absolute(s.v))
    return [
        s.v - ex.der(s.s),
        s.a - ex.der(s.v),
        s["flange_a.f"] + s["flange_b.f"] - s.f - s.m * s.a,
        s.stopped - ex.ifelse(at_min, -1.0, ex.ifelse(at_max, 1.0, 0.0)),
        ex.reinit(at_max, s.s, upper), ex.reinit(at_max, s.v, 0.0),
        ex.reinit(at_min, s.s, lower), ex.reinit(at_min, s.v, 0.0),
    ] + coulomb.equations(s, v=s.v, a=s.a, f=s.f, f0_max=1.001 * (s.F_Coulomb + s.F_Stribeck), v_small=s.v_small,
                          sliding=lambda x: s.F_prop * x + s.F_Coulomb + stribeck, stops=(at_max, at_min))


MassWithStopAndFriction = register(define(
    "translational.MassWithStopAndFriction",
    "Sliding mass with hard stops and Stribeck friction against the fixed housing (MSL): m*a = flange_a.f + "
    "flange_b.f - f, sliding friction f = F_prop*v + F_Coulomb + F_Stribeck*exp(-fexp*|v|) against v, "
    "break-away 1.001*(F_Coulomb + F_Stribeck), exact stuck mode; where the body reaches smax - L/2 or "
    "smin + L/2 it is set there at rest (a fully plastic impact) and does not slide into the stop.",
    extends=(PartialRigid,),
    parameters=(
        Parameter("m", "kg", 1.0, "mass", min=0.0, min_inclusive=False),
        Parameter("smax", "m", 25.0, "right stop for the right end of the body"),
        Parameter("smin", "m", -25.0, "left stop for the left end of the body"),
        Parameter("F_prop", "N.s/m", 1.0, "velocity dependent friction", min=0.0),
        Parameter("F_Coulomb", "N", 5.0, "Coulomb friction force", min=0.0),
        Parameter("F_Stribeck", "N", 10.0, "Stribeck effect: extra friction at rest", min=0.0),
        Parameter("fexp", "s/m", 2.0, "exponential decay of the Stribeck effect", min=0.0),
        coulomb.small_speed("v_small", "m/s"),
    ),
    variables=(
        Variable("v", "m/s", "speed"),
        Variable("a", "m/s2", "acceleration"),
        Variable("f", "N", "friction force, against v"),
        Variable("stopped", "", "-1 at the left stop, 1 at the right stop, else 0"),
    ) + coulomb.variables("force", "N"),
    equations=_mass_with_stop,
))
