"""The physical domains as one table.

A port of a physical domain carries two variables: an *across* variable that is equal at every
port of a node, and a *through* variable that sums to zero over a node (positive into the
component). A signal port carries one value; a signal node joins one output to its inputs.
Names and units follow the Modelica Standard Library.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Domain:
    """One physical domain: its names and its pair of port variables."""

    name: str
    short: str
    across: str | None
    across_unit: str
    through: str | None
    through_unit: str
    doc: str

    @property
    def is_signal(self) -> bool:
        return self.through is None


DOMAINS: dict[str, Domain] = {
    d.name: d
    for d in (
        Domain("electrical", "elec", "v", "V", "i", "A", "electric potential and current"),
        Domain("translational", "trans", "s", "m", "f", "N", "1-D translational position and force"),
        Domain("rotational", "rot", "phi", "rad", "tau", "N.m", "1-D rotational angle and torque"),
        Domain("hydraulic", "hydr", "p", "Pa", "q", "m3/s", "pressure and volume flow rate"),
        Domain("thermal", "therm", "T", "K", "Q_flow", "W", "temperature and heat flow rate"),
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
