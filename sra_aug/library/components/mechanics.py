"""The 1-D mechanical laws that translational and rotational mechanics share, written once.

Translational (s, f, v) and rotational (phi, tau, w) flanges obey the same springs, dampers,
fixed points, effort sources and ideal sensors; only names, units and words differ. A
:class:`Naming` table holds those, and each function here defines (and, for concrete types,
registers) one law in the domain the table names. The domain modules call them in their own
order and keep the domain-only types (Mass, Inertia, Friction, Brake, gears ...) themselves.
Rejected: a metaclass or class hierarchy per domain (hides what is registered) and text
templates of whole modules (no longer readable Python).
"""

from __future__ import annotations

from dataclasses import dataclass

from sra_aug import expr as ex
from sra_aug.library.types import ComponentType, Parameter, Port, Variable, define, register


@dataclass(frozen=True)
class Naming:
    """Names, units and words of one 1-D mechanical domain."""

    domain: str  # port domain and type-name prefix
    pos: str  # across variable of a flange: s or phi
    flow: str  # through variable of a flange: f or tau
    speed: str  # speed name stem: v or w
    pos_unit: str
    flow_unit: str
    speed_unit: str
    stiffness_unit: str
    damping_unit: str
    pos_word: str  # "position" / "angle"
    unstretched_word: str  # what s_rel0 is: "length" / "angle"
    flow_word: str  # "force" / "torque"
    flow_doc: str  # doc of the compliant element's through variable
    speed_word: str  # "speed" / "angular speed"
    adjective: str  # "" / "torsional ", before spring and damper
    effort: str  # the amplitude parameter of a source: F / tau
    drive_verb: str  # "pushing" / "driving"
    drive_direction: str  # "toward +s" / "in +phi"

    @property
    def rel(self) -> str:
        return self.pos + "_rel"

    @property
    def speed_rel(self) -> str:
        return self.speed + "_rel"

    def name(self, local: str) -> str:
        return f"{self.domain}.{local}"


def two_flanges(n: Naming) -> ComponentType:
    """Partial with the two flanges flange_a and flange_b."""
    return define(
        n.name("PartialTwoFlanges"),
        "Two flanges flange_a and flange_b.",
        ports=(Port("flange_a", n.domain, "left flange"), Port("flange_b", n.domain, "right flange")),
        abstract=True,
    )


def one_flange(n: Naming) -> ComponentType:
    """Partial with one flange."""
    return define(n.name("PartialOneFlange"), "One flange.", ports=(Port("flange", n.domain, "flange"),), abstract=True)


def compliant(n: Naming, two: ComponentType) -> ComponentType:
    """Massless compliant partial: relative position and one through quantity acting on both flanges."""
    rel, f, p = n.rel, n.flow, n.pos
    return define(
        n.name("PartialCompliant"),
        f"Massless compliant element: {rel} = flange_b.{p} - flange_a.{p}, {f} acts on flange_b and -{f} on flange_a.",
        extends=(two,),
        variables=(
            Variable(rel, n.pos_unit, f"relative {n.pos_word} flange_b.{p} - flange_a.{p}"),
            Variable(f, n.flow_unit, n.flow_doc),
        ),
        equations=lambda s: [
            s[rel] - (s[f"flange_b.{p}"] - s[f"flange_a.{p}"]),
            s[f"flange_b.{f}"] - s[f],
            s[f"flange_a.{f}"] + s[f],
        ],
        abstract=True,
    )


def compliant_with_relative_states(n: Naming, base: ComponentType) -> ComponentType:
    """Compliant partial that also has the relative speed."""
    rel, vrel = n.rel, n.speed_rel
    return define(
        n.name("PartialCompliantWithRelativeStates"),
        f"Compliant element that also has the relative speed {vrel} = der({rel}).",
        extends=(base,),
        variables=(Variable(vrel, n.speed_unit, f"relative speed der({rel})"),),
        equations=lambda s: [s[vrel] - ex.der(s[rel])],
        abstract=True,
    )


def _stiffness(n: Naming) -> Parameter:
    return Parameter("c", n.stiffness_unit, 1.0, "spring constant", min=0.0)


def _damping(n: Naming) -> Parameter:
    return Parameter("d", n.damping_unit, 1.0, "damping constant", min=0.0)


def _unstretched(n: Naming) -> Parameter:
    return Parameter(n.rel + "0", n.pos_unit, 0.0, f"unstretched {n.unstretched_word}")


def spring(n: Naming, base: ComponentType) -> ComponentType:
    """Linear spring f = c*(rel - rel0)."""
    f, rel, rel0 = n.flow, n.rel, n.rel + "0"
    return register(define(
        n.name("Spring"),
        f"Linear {n.adjective}spring: {f} = c*({rel} - {rel0}).",
        extends=(base,),
        parameters=(_stiffness(n), _unstretched(n)),
        equations=lambda s: [s[f] - s.c * (s[rel] - s[rel0])],
    ))


def damper(n: Naming, base: ComponentType) -> ComponentType:
    """Linear damper f = d*v_rel."""
    f, vrel = n.flow, n.speed_rel
    return register(define(
        n.name("Damper"),
        f"Linear {n.adjective}damper: {f} = d*{vrel}.",
        extends=(base,),
        parameters=(_damping(n),),
        equations=lambda s: [s[f] - s.d * s[vrel]],
    ))


def spring_damper(n: Naming, base: ComponentType) -> ComponentType:
    """Spring and damper in parallel."""
    f, rel, rel0, vrel = n.flow, n.rel, n.rel + "0", n.speed_rel
    return register(define(
        n.name("SpringDamper"),
        f"{n.adjective}spring and damper in parallel: {f} = c*({rel} - {rel0}) + d*{vrel}.".capitalize(),
        extends=(base,),
        parameters=(_stiffness(n), _damping(n), _unstretched(n)),
        equations=lambda s: [s[f] - (s.c * (s[rel] - s[rel0]) + s.d * s[vrel])],
    ))


def fixed(n: Naming, one: ComponentType) -> ComponentType:
    """Flange held at a fixed position (angle)."""
    p, p0 = n.pos, n.pos + "0"
    return register(define(
        n.name("Fixed"),
        f"Flange fixed at {n.pos_word} {p0}.",
        extends=(one,),
        parameters=(Parameter(p0, n.pos_unit, 0.0, f"fixed {n.pos_word}"),),
        equations=lambda s: [s[f"flange.{p}"] - s[p0]],
    ))


def _title(word: str) -> str:
    return word[0].upper() + word[1:]


def effort_source(n: Naming, one: ComponentType) -> ComponentType:
    """Force (torque) source driven by the signal input u."""
    f, word = n.flow, n.flow_word
    return register(define(
        n.name(_title(word)),
        f"{_title(word)} source driven by the signal input u [{n.flow_unit}], {n.drive_verb} its flange "
        f"{n.drive_direction}: flange.{f} = -u.",
        extends=(one,),
        ports=(Port("u", "signal", f"driving {word} [{n.flow_unit}]", causality="input"),),
        equations=lambda s: [s[f"flange.{f}"] + s.u],
        tags=("source",),
    ))


def constant_effort(n: Naming, one: ComponentType) -> ComponentType:
    """Constant force (torque) source."""
    f, e, word = n.flow, n.effort, n.flow_word
    return register(define(
        n.name("Constant" + _title(word)),
        f"Constant {word} {e} {n.drive_verb} its flange {n.drive_direction}: flange.{f} = -{e}.",
        extends=(one,),
        parameters=(Parameter(e, n.flow_unit, 1.0, f"driving {word}"),),
        equations=lambda s: [s[f"flange.{f}"] + s[e]],
        tags=("source",),
    ))


def step_effort(n: Naming, one: ComponentType) -> ComponentType:
    """Force (torque) stepping from offset to offset + amplitude at t_start."""
    f, e, word = n.flow, n.effort, n.flow_word
    return register(define(
        n.name("Step" + _title(word)),
        f"{_title(word)} stepping from offset to offset + {e} at t_start, {n.drive_verb} {n.drive_direction}.",
        extends=(one,),
        parameters=(
            Parameter(e, n.flow_unit, 1.0, "height of the step"),
            Parameter("offset", n.flow_unit, 0.0, f"{word} before the step"),
            Parameter("t_start", "s", 0.0, "time of the step", faultable=False),
        ),
        equations=lambda s: [s[f"flange.{f}"] + s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s[e], 0.0)],
        tags=("source",),
    ))


def position_sensor(n: Naming, one: ComponentType) -> ComponentType:
    """Ideal position (angle) sensor."""
    p, f = n.pos, n.flow
    return register(define(
        n.name(_title(n.pos_word) + "Sensor"),
        f"Ideal {n.pos_word} sensor: y = flange.{p}, no {n.flow_word}.",
        extends=(one,),
        ports=(Port("y", "signal", f"{n.pos_word} [{n.pos_unit}]", causality="output"),),
        equations=lambda s: [s[f"flange.{f}"], s.y - s[f"flange.{p}"]],
        tags=("sensor",),
    ))


def speed_sensor(n: Naming, one: ComponentType) -> ComponentType:
    """Ideal speed sensor."""
    p, f = n.pos, n.flow
    return register(define(
        n.name("SpeedSensor"),
        f"Ideal speed sensor: y = der(flange.{p}), no {n.flow_word}.",
        extends=(one,),
        ports=(Port("y", "signal", f"{n.speed_word} [{n.speed_unit}]", causality="output"),),
        equations=lambda s: [s[f"flange.{f}"], s.y - ex.der(s[f"flange.{p}"])],
        tags=("sensor",),
    ))


def effort_sensor(n: Naming, two: ComponentType) -> ComponentType:
    """Ideal force (torque) sensor between two flanges, rigid and massless."""
    p, f, word = n.pos, n.flow, n.flow_word
    return register(define(
        n.name(_title(word) + "Sensor"),
        f"Ideal {word} sensor between two flanges: y = flange_a.{f}, rigid and massless.",
        extends=(two,),
        ports=(Port("y", "signal", f"{word} from flange_a to flange_b [{n.flow_unit}]", causality="output"),),
        equations=lambda s: [
            s[f"flange_a.{p}"] - s[f"flange_b.{p}"],
            s[f"flange_a.{f}"] + s[f"flange_b.{f}"],
            s.y - s[f"flange_a.{f}"],
        ],
        tags=("sensor",),
    ))
