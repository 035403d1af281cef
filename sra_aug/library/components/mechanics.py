"""The 1-D mechanical laws that translational and rotational mechanics share, written once.

Translational (s, f, v) and rotational (phi, tau, w) flanges obey the same springs, dampers,
fixed points, effort sources and ideal sensors; only names, units and words differ. The
domain record (:class:`sra_aug.library.domains.Domain`, with its ``mechanics`` names) holds
those, and each function here defines (and, for concrete types, registers) one law in that
domain. The domain modules call them in their own
order and keep the domain-only types (Mass, Inertia, Friction, Brake, gears ...) themselves.
Rejected: a metaclass or class hierarchy per domain (hides what is registered) and text
templates of whole modules (no longer readable Python).
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.domains import Domain
from sra_aug.library.types import ComponentType, Parameter, Port, Variable, define, register


def two_flanges(n: Domain) -> ComponentType:
    """Partial with the two flanges flange_a and flange_b."""
    return define(
        n.qualified("PartialTwoFlanges"),
        "Two flanges flange_a and flange_b.",
        ports=(Port("flange_a", n.name, "left flange"), Port("flange_b", n.name, "right flange")),
        abstract=True,
    )


def one_flange(n: Domain) -> ComponentType:
    """Partial with one flange."""
    return define(n.qualified("PartialOneFlange"), "One flange.", ports=(Port("flange", n.name, "flange"),), abstract=True)


def _support(n: Domain, base: ComponentType, flanges: tuple[str, ...], msl: str) -> ComponentType:
    """``base`` with MSL's conditional support (``useSupport``): the element's housing is at
    ``<pos>_support``, the support flange's position with useSupport = true (its through variable
    the reaction, minus the sum over the flanges, so the element is in balance), else fixed at 0."""
    p, f, ps = n.across, n.through, n.across + "_support"

    def eqs(s):
        if s.param("useSupport"):
            return [s[ps] - s[f"support.{p}"], s[f"support.{f}"] + ex.add(*[s[f"{fl}.{f}"] for fl in flanges])]
        return [s[ps], s[f"support.{p}"]]

    return define(
        n.qualified(msl),
        f"{base.doc} A support (housing) at {ps}: the flange support with useSupport = true, which takes the "
        f"reaction support.{f} = -({' + '.join(f'{fl}.{f}' for fl in flanges)}); fixed at 0 otherwise (MSL's "
        "useSupport = false, the support flange unused).",
        extends=(base,),
        ports=(Port("support", n.name, "support (housing) flange, used with useSupport = true", conditional=True),),
        parameters=(Parameter("useSupport", "", False, "true: the housing is the support flange (it may move); "
                              "false: the housing is fixed at 0", kind="bool", faultable=False),),
        variables=(Variable(ps, n.across_unit, f"{n.mechanics.pos_word} of the housing (support.{p}, or 0)"),),
        equations=eqs,
        abstract=True,
    )


def one_flange_and_support(n: Domain, one: ComponentType) -> ComponentType:
    """Partial with one flange and a conditional support (MSL PartialElementaryOneFlangeAndSupport2)."""
    return _support(n, one, ("flange",), "PartialOneFlangeAndSupport")


def two_flanges_and_support(n: Domain, two: ComponentType) -> ComponentType:
    """Partial with two flanges and a conditional support (MSL PartialElementaryTwoFlangesAndSupport2)."""
    return _support(n, two, ("flange_a", "flange_b"), "PartialTwoFlangesAndSupport")


def compliant(n: Domain, two: ComponentType) -> ComponentType:
    """Massless compliant partial: relative position and one through quantity acting on both flanges."""
    rel, f, p = n.rel, n.through, n.across
    return define(
        n.qualified("PartialCompliant"),
        f"Massless compliant element: {rel} = flange_b.{p} - flange_a.{p}, {f} acts on flange_b and -{f} on flange_a.",
        extends=(two,),
        variables=(
            Variable(rel, n.across_unit, f"relative {n.mechanics.pos_word} flange_b.{p} - flange_a.{p}"),
            Variable(f, n.through_unit, n.mechanics.flow_doc),
        ),
        equations=lambda s: [
            s[rel] - (s[f"flange_b.{p}"] - s[f"flange_a.{p}"]),
            s[f"flange_b.{f}"] - s[f],
            s[f"flange_a.{f}"] + s[f],
        ],
        abstract=True,
    )


def compliant_with_relative_states(n: Domain, base: ComponentType) -> ComponentType:
    """Compliant partial that also has the relative speed."""
    rel, vrel = n.rel, n.speed_rel
    return define(
        n.qualified("PartialCompliantWithRelativeStates"),
        f"Compliant element that also has the relative speed {vrel} = der({rel}).",
        extends=(base,),
        variables=(Variable(vrel, n.rate_unit, f"relative speed der({rel})"),),
        equations=lambda s: [s[vrel] - ex.der(s[rel])],
        abstract=True,
    )


def _stiffness(n: Domain) -> Parameter:
    return Parameter("c", n.stiffness_unit, 1.0, "spring constant", min=0.0)


def _damping(n: Domain) -> Parameter:
    return Parameter("d", n.damping_unit, 1.0, "damping constant", min=0.0)


def _unstretched(n: Domain) -> Parameter:
    return Parameter(n.rel + "0", n.across_unit, 0.0, f"unstretched {n.mechanics.unstretched_word}")


def spring(n: Domain, base: ComponentType) -> ComponentType:
    """Linear spring f = c*(rel - rel0)."""
    f, rel, rel0 = n.through, n.rel, n.rel + "0"
    return register(define(
        n.qualified("Spring"),
        f"Linear {n.mechanics.adjective}spring: {f} = c*({rel} - {rel0}).",
        extends=(base,),
        parameters=(_stiffness(n), _unstretched(n)),
        equations=lambda s: [s[f] - s.c * (s[rel] - s[rel0])],
    ))


def damper(n: Domain, base: ComponentType) -> ComponentType:
    """Linear damper f = d*v_rel."""
    f, vrel = n.through, n.speed_rel
    return register(define(
        n.qualified("Damper"),
        f"Linear {n.mechanics.adjective}damper: {f} = d*{vrel}.",
        extends=(base,),
        parameters=(_damping(n),),
        equations=lambda s: [s[f] - s.d * s[vrel]],
    ))


def spring_damper(n: Domain, base: ComponentType) -> ComponentType:
    """Spring and damper in parallel."""
    f, rel, rel0, vrel = n.through, n.rel, n.rel + "0", n.speed_rel
    return register(define(
        n.qualified("SpringDamper"),
        f"{n.mechanics.adjective}spring and damper in parallel: {f} = c*({rel} - {rel0}) + d*{vrel}.".capitalize(),
        extends=(base,),
        parameters=(_stiffness(n), _damping(n), _unstretched(n)),
        equations=lambda s: [s[f] - (s.c * (s[rel] - s[rel0]) + s.d * s[vrel])],
    ))


def fixed(n: Domain, one: ComponentType) -> ComponentType:
    """Flange held at a fixed position (angle)."""
    p, p0 = n.across, n.across + "0"
    return register(define(
        n.qualified("Fixed"),
        f"Flange fixed at {n.mechanics.pos_word} {p0}.",
        extends=(one,),
        parameters=(Parameter(p0, n.across_unit, 0.0, f"fixed {n.mechanics.pos_word}"),),
        equations=lambda s: [s[f"flange.{p}"] - s[p0]],
    ))


def _title(word: str) -> str:
    return word[0].upper() + word[1:]


def effort_source(n: Domain, one: ComponentType) -> ComponentType:
    """Force (torque) source driven by the signal input u."""
    f, word = n.through, n.mechanics.flow_word
    return register(define(
        n.qualified(_title(word)),
        f"{_title(word)} source driven by the signal input u [{n.through_unit}], {n.mechanics.drive_verb} its flange "
        f"{n.mechanics.drive_direction}: flange.{f} = -u.",
        extends=(one,),
        ports=(Port("u", "signal", f"driving {word} [{n.through_unit}]", causality="input"),),
        equations=lambda s: [s[f"flange.{f}"] + s.u],
        tags=("source",),
    ))


def constant_effort(n: Domain, one: ComponentType) -> ComponentType:
    """Constant force (torque) source."""
    f, e, word = n.through, n.mechanics.effort, n.mechanics.flow_word
    return register(define(
        n.qualified("Constant" + _title(word)),
        f"Constant {word} {e} {n.mechanics.drive_verb} its flange {n.mechanics.drive_direction}: flange.{f} = -{e}.",
        extends=(one,),
        parameters=(Parameter(e, n.through_unit, 1.0, f"driving {word}"),),
        equations=lambda s: [s[f"flange.{f}"] + s[e]],
        tags=("source",),
    ))


def step_effort(n: Domain, one: ComponentType) -> ComponentType:
    """Force (torque) stepping from offset to offset + amplitude at t_start."""
    f, e, word = n.through, n.mechanics.effort, n.mechanics.flow_word
    return register(define(
        n.qualified("Step" + _title(word)),
        f"{_title(word)} stepping from offset to offset + {e} at t_start, {n.mechanics.drive_verb} {n.mechanics.drive_direction}.",
        extends=(one,),
        parameters=(
            Parameter(e, n.through_unit, 1.0, "height of the step"),
            Parameter("offset", n.through_unit, 0.0, f"{word} before the step"),
            Parameter("t_start", "s", 0.0, "time of the step", faultable=False),
        ),
        equations=lambda s: [s[f"flange.{f}"] + s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s[e], 0.0)],
        tags=("source",),
    ))


def position_sensor(n: Domain, one: ComponentType) -> ComponentType:
    """Ideal position (angle) sensor."""
    p, f = n.across, n.through
    return register(define(
        n.qualified(_title(n.mechanics.pos_word) + "Sensor"),
        f"Ideal {n.mechanics.pos_word} sensor: y = flange.{p}, no {n.mechanics.flow_word}.",
        extends=(one,),
        ports=(Port("y", "signal", f"{n.mechanics.pos_word} [{n.across_unit}]", causality="output"),),
        equations=lambda s: [s[f"flange.{f}"], s.y - s[f"flange.{p}"]],
        tags=("sensor",),
    ))


def speed_sensor(n: Domain, one: ComponentType) -> ComponentType:
    """Ideal speed sensor."""
    p, f = n.across, n.through
    return register(define(
        n.qualified("SpeedSensor"),
        f"Ideal speed sensor: y = der(flange.{p}), no {n.mechanics.flow_word}.",
        extends=(one,),
        ports=(Port("y", "signal", f"{n.mechanics.speed_word} [{n.rate_unit}]", causality="output"),),
        equations=lambda s: [s[f"flange.{f}"], s.y - ex.der(s[f"flange.{p}"])],
        tags=("sensor",),
    ))


def effort_sensor(n: Domain, two: ComponentType) -> ComponentType:
    """Ideal force (torque) sensor between two flanges, rigid and massless."""
    p, f, word = n.across, n.through, n.mechanics.flow_word
    return register(define(
        n.qualified(_title(word) + "Sensor"),
        f"Ideal {word} sensor between two flanges: y = flange_a.{f}, rigid and massless.",
        extends=(two,),
        ports=(Port("y", "signal", f"{word} from flange_a to flange_b [{n.through_unit}]", causality="output"),),
        equations=lambda s: [
            s[f"flange_a.{p}"] - s[f"flange_b.{p}"],
            s[f"flange_a.{f}"] + s[f"flange_b.{f}"],
            s.y - s[f"flange_a.{f}"],
        ],
        tags=("sensor",),
    ))


# ----------------------------------------------------------------------------------------
# prescribed motion (MSL Sources.Position, Speed, Accelerate), useSupport = false

_BESSEL_AF, _BESSEL_BF = 1.3617, 0.6180  # MSL's s and s*s coefficients of the critical Bessel filter


def _motion_vars(n: Domain, dummy: str) -> tuple[Variable, ...]:
    return (Variable(n.across, n.across_unit, f"{n.mechanics.pos_word} of the flange"),
            Variable(n.mechanics.speed, n.rate_unit, f"{n.mechanics.speed_word} of the flange{dummy}"),
            Variable("a", n.across_unit + "/s2", f"acceleration of the flange{dummy}"))


def _filter_params() -> tuple[Parameter, ...]:
    return (Parameter("exact", "", False, "true: follow the reference exactly (it is differentiated); false: "
                      "through a critical filter of frequency f_crit", kind="bool", faultable=False),
            Parameter("f_crit", "Hz", 50.0, "critical frequency of the filter (exact = false)", min=0.0,
                      min_inclusive=False, faultable=False))


def position_source(n: Domain, one: ComponentType) -> ComponentType:
    """Flange moved to a reference position, exactly or through MSL's 2nd-order Bessel filter."""
    p, v, ref = n.across, n.mechanics.speed, n.across + "_ref"

    def eqs(s):
        out = [s[f"flange.{p}"] - s[p + "_support"] - s[p]]
        if s.param("exact"):
            return out + [s[p] - s[ref], s[v], s.a]
        w = 2.0 * math.pi * s.f_crit
        return out + [s[v] - ex.der(s[p]), s.a - ex.der(s[v]),
                      s.a - ((s[ref] - s[p]) * w - _BESSEL_AF * s[v]) * (w / _BESSEL_BF)]

    return register(define(
        n.qualified("Position"),
        f"Flange moved, relative to its support ({p} = flange.{p} - {p}_support), to the reference "
        f"{n.mechanics.pos_word} {ref} [{n.across_unit}]: exact ({p} = {ref}, {v} and a are "
        f"dummies 0) or filtered by MSL's critical Bessel filter a = (({ref} - {p})*w_crit - 1.3617*{v})*"
        f"w_crit/0.6180, w_crit = 2*pi*f_crit. The filter starts at the start values of {p} and {v} (MSL starts "
        f"it at {ref}(0)).",
        extends=(one,), ports=(Port(ref, "signal", f"reference {n.mechanics.pos_word} [{n.across_unit}]", causality="input"),),
        parameters=_filter_params(), variables=_motion_vars(n, " (exact: dummy 0)"), equations=eqs,
        tags=("source",),
    ))


def speed_source(n: Domain, one: ComponentType) -> ComponentType:
    """Flange moved at a reference speed, exactly or through a first-order filter."""
    p, v, ref = n.across, n.mechanics.speed, n.mechanics.speed + "_ref"

    def eqs(s):
        out = [s[f"flange.{p}"] - s[p + "_support"] - s[p], s[v] - ex.der(s[p])]
        if s.param("exact"):
            return out + [s[v] - s[ref], s.a]
        return out + [s.a - ex.der(s[v]), s.a - (s[ref] - s[v]) * (2.0 * math.pi * s.f_crit)]

    return register(define(
        n.qualified("Speed"),
        f"Flange moved, relative to its support ({p} = flange.{p} - {p}_support), at the reference "
        f"{n.mechanics.speed_word} {ref} [{n.rate_unit}]: exact ({v} = {ref}, a is a "
        f"dummy 0) or filtered, a = ({ref} - {v})*2*pi*f_crit. The filter starts at the start value of {v} "
        f"(MSL starts it at {ref}(0)).",
        extends=(one,), ports=(Port(ref, "signal", f"reference {n.mechanics.speed_word} [{n.rate_unit}]", causality="input"),),
        parameters=_filter_params(), variables=_motion_vars(n, ""), equations=eqs, tags=("source",),
    ))


def accelerate_source(n: Domain, one: ComponentType) -> ComponentType:
    """Flange moved with a reference acceleration."""
    p, v = n.across, n.mechanics.speed
    return register(define(
        n.qualified("Accelerate"),
        f"Flange moved, relative to its support ({p} = flange.{p} - {p}_support), with the reference "
        f"acceleration a_ref [{n.across_unit}/s2]: {v} = der({p}), a = der({v}) = "
        f"a_ref; {p} and {v} start at their start values.",
        extends=(one,), ports=(Port("a_ref", "signal", f"acceleration [{n.across_unit}/s2]", causality="input"),),
        variables=_motion_vars(n, ""),
        equations=lambda s: [s[f"flange.{p}"] - s[p + "_support"] - s[p], s[v] - ex.der(s[p]), s.a - ex.der(s[v]),
                             s.a - s.a_ref],
        tags=("source",),
    ))


def move_source(n: Domain, one: ComponentType) -> ComponentType:
    """Flange moved by a position, speed and acceleration signal (MSL Move, u[3] as u1, u2, u3)."""
    p, v = n.across, n.mechanics.speed
    return register(define(
        n.qualified("Move"),
        f"Flange moved, relative to its support ({p} = flange.{p} - {p}_support), to the "
        f"{n.mechanics.pos_word} u1 [{n.across_unit}] exactly; u2 and u3 are its {n.mechanics.speed_word} and "
        f"acceleration (MSL's u[2], u[3], which MSL uses as the derivatives of u[1]; here u1 is differentiated "
        f"where the model needs it, so the three must agree), reported as {v} and a.",
        extends=(one,),
        ports=(Port("u1", "signal", f"{n.mechanics.pos_word} [{n.across_unit}]", causality="input"),
               Port("u2", "signal", f"{n.mechanics.speed_word} [{n.rate_unit}]", causality="input"),
               Port("u3", "signal", f"acceleration [{n.across_unit}/s2]", causality="input")),
        variables=_motion_vars(n, " as given by the signals"),
        equations=lambda s: [s[f"flange.{p}"] - s[p + "_support"] - s[p], s[p] - s.u1, s[v] - s.u2, s.a - s.u3],
        tags=("source",),
    ))


def quadratic_effort(n: Domain, one: ComponentType) -> ComponentType:
    """Force (torque) growing with the square of the speed (MSL QuadraticSpeedDependentForce/Torque).

    On the flange both are flange.f = -f_nominal*shape; MSL's own variable differs in sign
    between the domains (translational f = flange.f, rotational tau = -flange.tau), kept here."""
    p, f, v, word = n.across, n.through, n.mechanics.speed, n.mechanics.flow_word
    nominal, vn = f"{f}_nominal", f"{v}_nominal"
    direction = _title(word) + "Direction"
    sign = 1.0 if n.name == "translational" else -1.0  # MSL: f = flange.f, tau = -flange.tau

    def eqs(s):
        x = s[v] / s[vn]
        shape = x * x if s.param(direction) else x * ex.absolute(x)
        return [s[f] - sign * s[f"flange.{f}"], s[v] - (ex.der(s[f"flange.{p}"]) - ex.der(s[p + "_support"])),
                s[f"flange.{f}"] + s[nominal] * shape]

    var_doc = f"flange.{f}" if sign > 0 else f"-flange.{f}, the {word} accelerating the flange"
    return register(define(
        n.qualified(f"QuadraticSpeedDependent{_title(word)}"),
        f"{_title(word)} quadratic in the {n.mechanics.speed_word}: flange.{f} = -{nominal}*({v}/{vn})^2 ({direction} = "
        f"true: the same direction for both directions of motion) or -{nominal}*({v}/{vn})*|{v}/{vn}| (false: "
        f"it turns with the motion); a negative {nominal} is a load for positive motion.",
        extends=(one,),
        parameters=(Parameter(nominal, n.through_unit, 1.0, f"nominal {word} (negative: a load for positive motion)"),
                    Parameter(direction, "", True, f"same direction of the {word} in both directions of motion",
                              kind="bool", faultable=False),
                    Parameter(vn, n.rate_unit, 1.0, f"nominal {n.mechanics.speed_word}", min=0.0, min_inclusive=False)),
        variables=(Variable(f, n.through_unit, f"{word} of the source as MSL defines it ({var_doc})"),
                   Variable(v, n.rate_unit, f"{n.mechanics.speed_word} of the flange")),
        equations=eqs, tags=("source",),
    ))


# ----------------------------------------------------------------------------------------
# sensors with MSL's output names

def multi_sensor(n: Domain, two: ComponentType) -> ComponentType:
    """Ideal sensor of power, through quantity and speed between two rigidly joined flanges."""
    p, f, v = n.across, n.through, n.mechanics.speed
    return register(define(
        n.qualified("MultiSensor"),
        f"Ideal sensor between two rigidly joined flanges: {f} = flange_a.{f}, {v} = der(flange_a.{p}), "
        f"power = {f}*{v}; massless.",
        extends=(two,),
        ports=(Port("power", "signal", "power into flange_a [W]", causality="output"),
               Port(f, "signal", f"{n.mechanics.flow_word} in flange_a [{n.through_unit}]", causality="output"),
               Port(v, "signal", f"{n.mechanics.speed_word} of the flanges [{n.rate_unit}]", causality="output")),
        equations=lambda s: [
            s[f"flange_a.{p}"] - s[f"flange_b.{p}"],
            s[f"flange_a.{f}"] + s[f"flange_b.{f}"],
            s[f] - s[f"flange_a.{f}"],
            s[v] - ex.der(s[f"flange_a.{p}"]),
            s.power - s[f] * s[v],
        ],
        tags=("sensor",),
    ))


def acc_sensor(n: Domain, one: ComponentType) -> ComponentType:
    """Ideal absolute acceleration sensor."""
    p, f, v = n.across, n.through, n.mechanics.speed
    return register(define(
        n.qualified("AccSensor"),
        f"Ideal acceleration sensor: y = der(der(flange.{p})) (MSL's output a), no {n.mechanics.flow_word}.",
        extends=(one,),
        ports=(Port("y", "signal", f"acceleration [{n.across_unit}/s2]", causality="output"),),
        variables=(Variable(v, n.rate_unit, f"{n.mechanics.speed_word} of the flange"),),
        equations=lambda s: [s[f"flange.{f}"], s[v] - ex.der(s[f"flange.{p}"]), s.y - ex.der(s[v])],
        tags=("sensor",),
    ))


def rel_sensor(n: Domain, two: ComponentType, speed: bool) -> ComponentType:
    """Ideal relative position (angle) or speed sensor between two flanges."""
    p, f, rel, vrel = n.across, n.through, n.rel, n.speed_rel
    word = n.mechanics.speed_word if speed else n.mechanics.pos_word
    name = "RelSpeedSensor" if speed else f"Rel{_title(n.mechanics.pos_word)}Sensor"

    def eqs(s):
        out = [s[f"flange_a.{f}"], s[f"flange_b.{f}"], s[rel] - (s[f"flange_b.{p}"] - s[f"flange_a.{p}"])]
        return out + [s.y - (ex.der(s[rel]) if speed else s[rel])]

    return register(define(
        n.qualified(name),
        f"Ideal relative {word} sensor: y = " + (f"der({rel})" if speed else rel) + f" (MSL's output "
        f"{vrel if speed else rel}), {rel} = flange_b.{p} - flange_a.{p}, no {n.mechanics.flow_word}.",
        extends=(two,),
        ports=(Port("y", "signal", f"relative {word} [{n.rate_unit if speed else n.across_unit}]",
                    causality="output"),),
        variables=(Variable(rel, n.across_unit, f"relative {n.mechanics.pos_word} flange_b.{p} - flange_a.{p}"),),
        equations=eqs, tags=("sensor",),
    ))
