"""SSP units (``ssc:Unit`` with ``BaseUnit`` exponents, factor and offset) <-> our unit texts.

An SSP unit is a name with a definition: SI value = factor * value + offset, dimension given as
exponents of kg m s A K mol cd rad. Our units are texts in the Modelica grammar of
:mod:`sra_aug.units`; the radian is dimensionless there, as in Modelica, so a ``rad`` exponent
carries no dimension. A parameter ``"1 kOhm"`` is written as value 1 with unit ``kOhm`` defined
as kg m2 s-3 A-2 with factor 1000, and read back as written when the name means the same in our
grammar; a name we do not know is converted to SI through its definition.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sra_aug.units import BASE, Dim, UnitError, format_dim, parse_unit

#: The BaseUnit attributes in schema order, and their index in our dimension vector.
BASE_ATTRS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
_INDEX = {name: BASE.index(name) for name in BASE}

_REL_TOL = 1e-12


@dataclass(frozen=True)
class UnitDef:
    """One SSP unit definition: dimension (ours, without rad), factor and offset to SI."""

    name: str
    dim: Dim
    factor: float
    offset: float = 0.0

    def to_si(self, value: float) -> float:
        return self.factor * value + self.offset


def definition(name: str) -> UnitDef:
    """The SSP definition of one of our unit texts (raises UnitError if it is none)."""
    unit = parse_unit(name)
    return UnitDef(name, unit.dim, float(unit.factor), float(unit.offset))


def base_unit_attrs(unit: UnitDef) -> dict[str, str]:
    """The non-default BaseUnit attributes of a definition, in schema order."""
    out = {attr: str(unit.dim[_INDEX[attr]]) for attr in BASE_ATTRS if attr in _INDEX and unit.dim[_INDEX[attr]]}
    if unit.factor != 1.0:
        out["factor"] = repr(unit.factor)
    if unit.offset != 0.0:
        out["offset"] = repr(unit.offset)
    return out


def from_base_unit(name: str, exponents: dict[str, int], factor: float, offset: float) -> UnitDef:
    """A definition read from a BaseUnit (the rad exponent is dropped: the radian is 1)."""
    dim = [0] * len(BASE)
    for attr, exp in exponents.items():
        if attr in _INDEX:
            dim[_INDEX[attr]] = exp
    return UnitDef(name, tuple(dim), factor, offset)


def means_the_same(unit: UnitDef) -> bool:
    """True if the unit's name, read in our grammar, is exactly its SSP definition."""
    try:
        ours = definition(unit.name)
    except UnitError:
        return False
    return (ours.dim == unit.dim and math.isclose(ours.factor, unit.factor, rel_tol=_REL_TOL)
            and math.isclose(ours.offset, unit.offset, rel_tol=_REL_TOL, abs_tol=1e-12))


def describe(unit: UnitDef) -> str:
    """The dimension of a definition in base units, for messages."""
    return format_dim(unit.dim)
