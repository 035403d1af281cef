"""An exact SI quantity parser: ``"1 kOhm"``, ``"100 km/h"``, ``"2 kg.m2"``, ``"30 degC"``.

Units follow the Modelica unit grammar that SSP and FMI tools use: factors joined by ``.``
(``N.m``), integer exponents written after the symbol (``m3``, ``s-2``), one ``/`` whose
denominator is a factor or a parenthesised expression (``kg.m/s2``, ``W/(m2.K)``), and ``1`` for
a dimensionless numerator (``1/s``). A symbol may carry one SI prefix (``kOhm``, ``mbar``).

A dimension is a vector of exponents of the SI base units (m, kg, s, A, K, mol, cd); the radian
is dimensionless, as in Modelica, so ``rpm`` converts to ``rad/s`` and ``1/s`` alike. Nothing
is ever evaluated; inputs are length- and exponent-bounded, so hostile text fails at once.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

BASE = ("m", "kg", "s", "A", "K", "mol", "cd")
Dim = tuple[int, int, int, int, int, int, int]

_MAX_TEXT = 200
_MAX_EXPONENT = 12


class UnitError(ValueError):
    """A unit or quantity that cannot be parsed, or has the wrong dimension."""


@dataclass(frozen=True)
class Unit:
    """A parsed unit: SI value = ``factor * number + offset``; ``offset`` only for degC.

    Factors are exact fractions where the definition is exact (prefixes, bar, hours), so
    '100 uF' is exactly the double nearest to 1e-4; pi-based ones (deg, rpm) are floats.
    """

    factor: Fraction | float
    dim: Dim
    offset: Fraction = Fraction(0)


def _d(m=0, kg=0, s=0, A=0, K=0, mol=0, cd=0) -> Dim:
    return (m, kg, s, A, K, mol, cd)


_ONE = _d()

#: Named units: symbol -> (factor to SI, dimension, accepts an SI prefix).
_F = Fraction
_SYMBOLS: dict[str, tuple[Fraction | float, Dim, bool]] = {
    "m": (_F(1), _d(m=1), True),
    "g": (_F(1, 1000), _d(kg=1), True),
    "s": (_F(1), _d(s=1), True),
    "A": (_F(1), _d(A=1), True),
    "K": (_F(1), _d(K=1), True),
    "mol": (_F(1), _d(mol=1), True),
    "cd": (_F(1), _d(cd=1), True),
    "rad": (_F(1), _ONE, True),
    "sr": (_F(1), _ONE, False),
    "deg": (math.pi / 180.0, _ONE, False),
    "rev": (2.0 * math.pi, _ONE, False),
    "rpm": (2.0 * math.pi / 60.0, _d(s=-1), False),
    "Hz": (_F(1), _d(s=-1), True),
    "N": (_F(1), _d(m=1, kg=1, s=-2), True),
    "Pa": (_F(1), _d(m=-1, kg=1, s=-2), True),
    "bar": (_F(100000), _d(m=-1, kg=1, s=-2), True),
    "J": (_F(1), _d(m=2, kg=1, s=-2), True),
    "W": (_F(1), _d(m=2, kg=1, s=-3), True),
    "Wh": (_F(3600), _d(m=2, kg=1, s=-2), True),
    "C": (_F(1), _d(s=1, A=1), True),
    "V": (_F(1), _d(m=2, kg=1, s=-3, A=-1), True),
    "Ohm": (_F(1), _d(m=2, kg=1, s=-3, A=-2), True),
    "\u03a9": (_F(1), _d(m=2, kg=1, s=-3, A=-2), True),
    "S": (_F(1), _d(m=-2, kg=-1, s=3, A=2), True),
    "F": (_F(1), _d(m=-2, kg=-1, s=4, A=2), True),
    "H": (_F(1), _d(m=2, kg=1, s=-2, A=-2), True),
    "Wb": (_F(1), _d(m=2, kg=1, s=-2, A=-1), True),
    "T": (_F(1), _d(kg=1, s=-2, A=-1), True),
    "L": (_F(1, 1000), _d(m=3), True),
    "l": (_F(1, 1000), _d(m=3), True),
    "min": (_F(60), _d(s=1), False),
    "h": (_F(3600), _d(s=1), False),
    "d": (_F(86400), _d(s=1), False),
    "t": (_F(1000), _d(kg=1), False),
    "%": (_F(1, 100), _ONE, False),
}

_PREFIXES: dict[str, Fraction] = {
    p: Fraction(10) ** e
    for p, e in (("G", 9), ("M", 6), ("k", 3), ("h", 2), ("da", 1), ("d", -1), ("c", -2), ("m", -3),
                 ("u", -6), ("\u00b5", -6), ("\u03bc", -6), ("n", -9), ("p", -12))
}

#: Absolute temperature scales: only valid as the whole unit of a temperature.
_OFFSET_UNITS = {u: Unit(_F(1), _d(K=1), _F("273.15")) for u in ("degC", "\u00b0C")}

_NUMBER = re.compile(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d{1,3})?)(\s*)(.*?)\s*$", re.S)
_FACTOR = re.compile(r"([^\W\d_]+|%)(?:\^?([-+]?\d+))?")


def _combine(a: Unit, b: Unit, sign: int) -> Unit:
    return Unit(a.factor * b.factor**sign, tuple(x + sign * y for x, y in zip(a.dim, b.dim)))


def _symbol(name: str) -> Unit:
    found = _SYMBOLS.get(name)
    if found is not None:
        return Unit(found[0], found[1])
    for size in (2, 1):
        head, rest = name[:size], name[size:]
        base = _SYMBOLS.get(rest)
        if head in _PREFIXES and base is not None and base[2]:
            return Unit(_PREFIXES[head] * base[0], base[1])
    if name in _OFFSET_UNITS:
        raise UnitError(f"{name!r} is an absolute temperature scale: use it alone ('30 {name}'); "
                        "in a compound unit write K (e.g. 'K/s')")
    hint = " (write products with '.', e.g. 'N.m')" if len(name) > 1 else ""
    raise UnitError(f"unknown unit {name!r}{hint}")


class _Parser:
    """Recursive descent over the Modelica unit grammar (one '/', parentheses, exponents)."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.i = 0

    def fail(self, what: str) -> UnitError:
        return UnitError(f"bad unit {self.text!r}: {what} at character {self.i + 1}")

    def expression(self, depth: int) -> Unit:
        if depth > 4:
            raise self.fail("too deeply nested")
        if self.text.startswith("1", self.i) and not self.text[self.i + 1:self.i + 2].isdigit():
            self.i += 1
            num = Unit(_F(1), _ONE)
        else:
            num = self.product(depth)
        if self.text.startswith("/", self.i):
            self.i += 1
            den = self.group(depth) if self.text.startswith("(", self.i) else self.factor()
            num = _combine(num, den, -1)
        return num

    def group(self, depth: int) -> Unit:
        self.i += 1
        inner = self.expression(depth + 1)
        if not self.text.startswith(")", self.i):
            raise self.fail("missing ')'")
        self.i += 1
        return inner

    def product(self, depth: int) -> Unit:
        out = self.group(depth) if self.text.startswith("(", self.i) else self.factor()
        while self.i < len(self.text) and self.text[self.i] in ".*\u00b7":
            self.i += 1
            out = _combine(out, self.factor(), 1)
        return out

    def factor(self) -> Unit:
        m = _FACTOR.match(self.text, self.i)
        if m is None:
            raise self.fail("expected a unit symbol")
        self.i = m.end()
        base = _symbol(m.group(1))
        exponent = int(m.group(2)) if m.group(2) else 1
        if abs(exponent) > _MAX_EXPONENT or len(m.group(2) or "") > 4:
            raise self.fail(f"exponent {m.group(2)} out of range")
        return Unit(base.factor**exponent, tuple(e * exponent for e in base.dim))


@lru_cache(maxsize=4096)
def parse_unit(text: str) -> Unit:
    """Parse a unit string ('' or '1' is dimensionless). Raises UnitError."""
    text = text.strip()
    if len(text) > _MAX_TEXT:
        raise UnitError("unit text too long")
    if text in ("", "1"):
        return Unit(_F(1), _ONE)
    if text in _OFFSET_UNITS:
        return _OFFSET_UNITS[text]
    parser = _Parser(text)
    unit = parser.expression(0)
    if parser.i != len(text):
        raise parser.fail("unexpected text")
    return unit


def dimension_of(unit: str) -> Dim:
    """The dimension vector of a unit string, exponents of (m, kg, s, A, K, mol, cd)."""
    return parse_unit(unit).dim


def format_dim(dim: Dim) -> str:
    """A dimension written in base units, e.g. 'kg.m2/s2'; '1' if dimensionless."""
    num = [f"{b}{e if e != 1 else ''}" for b, e in zip(BASE, dim) if e > 0]
    den = [f"{b}{-e if e != -1 else ''}" for b, e in zip(BASE, dim) if e < 0]
    s = ".".join(num) or "1"
    if den:
        s += "/" + (den[0] if len(den) == 1 else "(" + ".".join(den) + ")")
    return s


def parse_unit_or_none(text: str) -> "Unit | None":
    """The parsed unit, or None if ``text`` is not a unit."""
    try:
        return parse_unit(text)
    except UnitError:
        return None


def _split(text: str) -> tuple[Fraction, str]:
    if len(text) > _MAX_TEXT:
        raise UnitError("quantity text too long")
    m = _NUMBER.match(text)
    if m is None:
        raise UnitError(f"not a quantity: {text!r} (expected a number and a unit, e.g. '1 kOhm')")
    # A bare prefix counts when written against the number ('2k', '5m') or when it is no unit
    # itself ('2 k'); '3 m' with a space is the metre and must have the declared dimension.
    rest = m.group(3)
    if rest in _PREFIXES and (not m.group(2) or parse_unit_or_none(rest) is None):
        rest = "\x00" + rest
    return Fraction(m.group(1)), rest


@lru_cache(maxsize=8192)
def _conversion(rest: str, unit: str) -> Unit:
    """How to convert a number written with ``rest`` to SI for a declared ``unit``."""
    declared = parse_unit(unit)
    if rest.startswith("\x00"):  # '2k' for a declared Ohm: 2 kOhm
        prefix = rest[1:]
        if parse_unit_or_none(prefix) is not None and parse_unit(prefix).dim == declared.dim:
            return parse_unit(prefix)
        return Unit(_PREFIXES[prefix] * declared.factor, declared.dim, declared.offset)
    try:
        given = parse_unit(rest)
    except UnitError:
        given = None
    if given is not None and given.dim == declared.dim:
        return given
    if given is None:
        parse_unit(rest)  # re-raise the parse error
    want = unit if unit else "dimensionless"
    raise UnitError(
        f"unit {rest!r} has dimension {format_dim(given.dim)}, expected {want} ({format_dim(declared.dim)})"
    )


def parse_quantity(text: str | float | int, unit: str) -> float:
    """The SI value of a number or quantity string for a declared unit.

    A plain number is SI already; ``"2k"`` (a bare prefix) means 2000 of the declared unit; a
    unit of another dimension is a :class:`UnitError`.
    """
    if isinstance(text, bool):
        raise UnitError("expected a number or a quantity, got a boolean")
    if isinstance(text, (int, float)):
        try:
            value = float(text)
        except OverflowError:  # an int beyond the float range
            value = math.inf
        if not math.isfinite(value):
            raise UnitError("number out of range")
        return value
    return _parse_text(text, unit)


@lru_cache(maxsize=8192)
def _parse_text(text: str, unit: str) -> float:
    value, rest = _split(text)
    conv = _conversion(rest, unit) if rest else Unit(_F(1), _ONE)
    try:
        si = float(value * conv.factor + conv.offset)
    except OverflowError:
        si = math.inf
    if not math.isfinite(si):
        raise UnitError(f"quantity out of range: {text!r}")
    return si
