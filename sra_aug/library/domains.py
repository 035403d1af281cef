"""The physical domains as one table.

A port of a physical domain carries two variables: an *across* variable that is equal at every
port of a node, and a *through* variable that sums to zero over a node (positive into the
component). A signal port carries one value; a signal node joins one output to its inputs.
Names and units follow the Modelica Standard Library.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Mechanics:
    """The names and words the 1-D mechanical laws need beyond the port variables
    (:mod:`sra_aug.library.components.mechanics` writes each law once over them)."""

    speed: str  # speed name stem: v / w
    pos_word: str  # "position" / "angle"
    unstretched_word: str  # what <across>_rel0 is: "length" / "angle"
    flow_word: str  # "force" / "torque"
    flow_doc: str  # doc of the compliant element's through variable
    speed_word: str  # "speed" / "angular speed"
    adjective: str  # "" / "torsional ", before spring and damper
    effort: str  # the amplitude parameter of a source: F / tau
    drive_verb: str  # "pushing" / "driving"
    drive_direction: str  # "toward +s" / "in +phi"


@dataclass(frozen=True)
class Domain:
    """One physical domain: its names, its pair of port variables and the units derived from them.

    ``ports`` and ``port`` name the ports of the domain's two-port and one-port elements (the
    partials the components and the fault elements extend); ``drop`` is the name of a two-port's
    across difference; ``resistance_unit`` (across/through) and ``conductance_unit``
    (through/across) are spelled with the SI names where the MSL uses them (Ohm, S).
    ``insulation`` is the conductance an opened path keeps (an insulation of 1 GOhm, a seal's
    bypass, radiation): with none, a branch whose flow is a state (an inductor's current, a
    pipe's inertance flow) cannot be opened, the open law forcing that state to zero.
    """

    name: str
    short: str
    across: str | None
    across_unit: str
    through: str | None
    through_unit: str
    doc: str
    ports: tuple[str, str] = ("", "")
    port: str = ""
    drop: str = ""
    resistance_unit: str = ""
    conductance_unit: str = ""
    insulation: float = 0.0
    mechanics: Mechanics | None = None

    @property
    def is_signal(self) -> bool:
        return self.through is None

    @property
    def rate_unit(self) -> str:
        """Unit of the across variable's time derivative (a speed in mechanics)."""
        return f"{self.across_unit}/s"

    @property
    def stiffness_unit(self) -> str:
        """Unit of through per across (a spring constant in mechanics)."""
        return f"{self.through_unit}/{self.across_unit}"

    @property
    def damping_unit(self) -> str:
        """Unit of through per across rate (a damping constant in mechanics)."""
        return f"{self.through_unit}.s/{self.across_unit}"

    @property
    def rel(self) -> str:
        """Name of the relative across quantity of a compliant element: s_rel, phi_rel."""
        return f"{self.across}_rel"

    @property
    def speed_rel(self) -> str:
        """Name of the relative speed of a compliant element: v_rel, w_rel."""
        return f"{self.mechanics.speed}_rel"

    def qualified(self, local: str) -> str:
        """A type name of this domain: ``rotational.Spring``."""
        return f"{self.name}.{local}"


_TRANSLATIONAL = Mechanics(
    speed="v", pos_word="position", unstretched_word="length", flow_word="force",
    flow_doc="force through the element (pulls the flanges together for f > 0)", speed_word="speed",
    adjective="", effort="F", drive_verb="pushing", drive_direction="toward +s",
)
_ROTATIONAL = Mechanics(
    speed="w", pos_word="angle", unstretched_word="angle", flow_word="torque",
    flow_doc="torque through the element", speed_word="angular speed",
    adjective="torsional ", effort="tau", drive_verb="driving", drive_direction="in +phi",
)

DOMAINS: dict[str, Domain] = {
    d.name: d
    for d in (
        Domain("electrical", "elec", "v", "V", "i", "A", "electric potential and current",
               ports=("p", "n"), port="p", drop="v", resistance_unit="Ohm", conductance_unit="S",
               insulation=1e-9),
        Domain("translational", "trans", "s", "m", "f", "N", "1-D translational position and force",
               ports=("flange_a", "flange_b"), port="flange", mechanics=_TRANSLATIONAL),
        Domain("rotational", "rot", "phi", "rad", "tau", "N.m", "1-D rotational angle and torque",
               ports=("flange_a", "flange_b"), port="flange", mechanics=_ROTATIONAL),
        Domain("hydraulic", "hydr", "p", "Pa", "q", "m3/s", "pressure and volume flow rate",
               ports=("port_a", "port_b"), port="port", drop="dp", resistance_unit="Pa.s/m3",
               conductance_unit="m3/(s.Pa)", insulation=1e-16),
        Domain("thermal", "therm", "T", "K", "Q_flow", "W", "temperature and heat flow rate",
               ports=("port_a", "port_b"), port="port", drop="dT", resistance_unit="K/W", conductance_unit="W/K",
               insulation=1e-9),
        Domain("signal", "signal", None, "", None, "", "causal real-valued signal"),
    )
}

#: CLI short names, including the group `mech` = translational + rotational.
SHORT_NAMES: dict[str, tuple[str, ...]] = {d.short: (d.name,) for d in DOMAINS.values()}
SHORT_NAMES["mech"] = ("translational", "rotational")


def resolve_domains(spec: str | list[str]) -> tuple[str, ...]:
    """Turn `elec,mech` (short or long names) into full domain names, in table order.

    Raises ValueError naming the unknown entry and the known ones.
    """
    items = spec.split(",") if isinstance(spec, str) else list(spec)
    chosen: set[str] = set()
    for raw in items:
        key = raw.strip()
        if not key:
            continue
        if key in DOMAINS:
            chosen.add(key)
        elif key in SHORT_NAMES:
            chosen.update(SHORT_NAMES[key])
        else:
            known = ", ".join(sorted(set(SHORT_NAMES) | set(DOMAINS)))
            raise ValueError(f"unknown domain {key!r} (known: {known})")
    return tuple(name for name in DOMAINS if name in chosen)
