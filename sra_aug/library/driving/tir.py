"""Reader of MF-Tyre / MF-Swift tyre property files (``.tir``) for the Magic Formula 5.2 tyre.

A ``.tir`` file (the TNO / ADAMS "TeimOrbit" property-file convention) is a list of sections::

    [UNITS]
    LENGTH = 'meter'                $ a comment after a dollar sign
    [LONGITUDINAL_COEFFICIENTS]
    PCX1   = 1.6411                 $Shape factor Cfx for longitudinal force

Lines starting with ``$`` or ``!`` are comments, a ``$`` or ``!`` outside quotes ends a line's
content, keys are case-insensitive, values are numbers or quoted strings. :func:`load` returns a
frozen :class:`TyreModel`; every problem is an :class:`~sra_aug.errors.InputError` located at
``file:line:col`` (a bad line, a duplicate or unknown key, a missing required coefficient, a value
that is not a finite number, a unit that is not SI). The file's size is bounded before it is read,
and nothing in it is evaluated.

Sections read and checked key by key: ``[UNITS]`` (SI only: meter, newton, radian, kg, second),
``[DIMENSION]``, ``[VERTICAL]``, ``[SCALING_COEFFICIENTS]``, ``[LONGITUDINAL_COEFFICIENTS]`` and
``[LATERAL_COEFFICIENTS]`` (their MF 5.2 keys, :data:`SECTIONS`). ``[MODEL]`` is checked for
``FITTYP`` (5, 51 or 52: MF 5.x; MF 6.x files carry pressure and turn-slip terms this tyre does
not have) and ``TYRESIDE``. The other sections of the format (:data:`SKIPPED`: the header, slip and
load ranges, aligning, overturning and rolling-resistance moments, MF-Swift's structure and
contact data, tables such as ``[SHAPE]``) are checked for their line syntax only (``KEY = ...``
a table row, a ``(SUBSECTION)`` or a quoted text; values are not read): the planar vehicle uses
neither moments nor the tyre's shape. A section that the format does not have is an error.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass, fields
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from sra_aug.errors import InputError, SourcePos, file_pos, read_text_bounded

#: Largest property file read (real ones are 10 to 30 kB).
MAX_BYTES = 256 * 1024


@dataclass(frozen=True)
class Scaling:
    """The MF 5.2 scaling factors (all 1 for the tyre as measured).

    Values are floats or symbolic expressions (a component's run-time parameters), so a wheel's
    ``LMUY`` can be set per run. ``LMUX = LMUY = 0.6`` scales the peak friction by 0.6 and leaves
    the slip and cornering stiffness (scaled by ``LKX``, ``LKY``) unchanged.
    """

    LFZO: object = 1.0   # nominal (rated) load
    LCX: object = 1.0    # Fx shape factor
    LMUX: object = 1.0   # Fx peak friction coefficient
    LEX: object = 1.0    # Fx curvature factor
    LKX: object = 1.0    # Fx slip stiffness
    LHX: object = 1.0    # Fx horizontal shift
    LVX: object = 1.0    # Fx vertical shift
    LGAX: object = 1.0   # camber for Fx
    LCY: object = 1.0    # Fy shape factor
    LMUY: object = 1.0   # Fy peak friction coefficient
    LEY: object = 1.0    # Fy curvature factor
    LKY: object = 1.0    # Fy cornering stiffness
    LHY: object = 1.0    # Fy horizontal shift
    LVY: object = 1.0    # Fy vertical shift
    LGAY: object = 1.0   # camber for Fy
    LXAL: object = 1.0   # alpha influence on Fx(kappa)
    LYKA: object = 1.0   # kappa influence on Fy(alpha)
    LVYKA: object = 1.0  # kappa-induced side force Svyk
    LSGKP: object = 1.0  # longitudinal relaxation length
    LSGAL: object = 1.0  # lateral relaxation length

    def times(self, other: "Scaling") -> "Scaling":
        """Factor by factor product (a road set times a fault times the file's own scaling)."""
        return Scaling(**{f.name: _mul(getattr(self, f.name), getattr(other, f.name)) for f in fields(self)})

    def replace(self, **factors) -> "Scaling":
        """This scaling with the named factors replaced (unknown names raise TypeError)."""
        return Scaling(**{**{f.name: getattr(self, f.name) for f in fields(self)}, **factors})


def _mul(a, b):
    if isinstance(a, (int, float)) and a == 1.0:
        return b
    if isinstance(b, (int, float)) and b == 1.0:
        return a
    return a * b


SCALING_KEYS = tuple(f.name for f in fields(Scaling))

#: MF 5.2 keys of the sections read, with what each one is. Absent coefficients are 0 (scaling
#: factors 1), as in MF-Tyre; :data:`REQUIRED` must be present.
SECTIONS: dict[str, dict[str, str]] = {
    "DIMENSION": {
        "UNLOADED_RADIUS": "free tyre radius [m]", "WIDTH": "nominal section width [m]",
        "ASPECT_RATIO": "nominal aspect ratio", "RIM_RADIUS": "nominal rim radius [m]",
        "RIM_WIDTH": "rim width [m]",
    },
    "VERTICAL": {
        "FNOMIN": "nominal wheel load [N]", "VERTICAL_STIFFNESS": "tyre vertical stiffness [N/m]",
        "VERTICAL_DAMPING": "tyre vertical damping [N s/m]", "BREFF": "low-load stiffness of the effective rolling radius",
        "DREFF": "peak value of the effective rolling radius", "FREFF": "high-load stiffness of the effective rolling radius",
        "Q_RE0": "ratio of free tyre radius to nominal radius", "Q_V1": "radius growth with speed",
        "Q_V2": "vertical stiffness growth with speed", "Q_FZ1": "linear load-deflection term",
        "Q_FZ2": "quadratic load-deflection term", "Q_FCX": "longitudinal force influence on the load",
        "Q_FCY": "lateral force influence on the load", "Q_CAM": "camber influence on the load",
        "BOTTOM_OFFST": "distance to rim when bottoming starts [m]", "BOTTOM_STIFF": "stiffness of the bottomed tyre [N/m]",
    },
    "SCALING_COEFFICIENTS": {
        **{k: "scaling factor (used)" for k in SCALING_KEYS},
        **{k: "scaling factor of a moment or of rolling resistance (read, not used)"
           for k in ("LTR", "LRES", "LGAZ", "LS", "LGYR", "LMX", "LVMX", "LMY")},
    },
    "LONGITUDINAL_COEFFICIENTS": {
        "PCX1": "shape factor Cfx", "PDX1": "longitudinal friction Mux at Fznom",
        "PDX2": "variation of friction Mux with load", "PDX3": "variation of friction Mux with camber squared",
        "PEX1": "longitudinal curvature Efx at Fznom", "PEX2": "variation of curvature Efx with load",
        "PEX3": "variation of curvature Efx with load squared", "PEX4": "factor in curvature Efx while driving",
        "PKX1": "slip stiffness Kfx/Fz at Fznom", "PKX2": "variation of slip stiffness Kfx/Fz with load",
        "PKX3": "exponent in slip stiffness Kfx/Fz with load", "PHX1": "horizontal shift Shx at Fznom",
        "PHX2": "variation of shift Shx with load", "PVX1": "vertical shift Svx/Fz at Fznom",
        "PVX2": "variation of shift Svx/Fz with load", "RBX1": "slope factor for combined slip Fx reduction",
        "RBX2": "variation of slope Fx reduction with kappa", "RCX1": "shape factor for combined slip Fx reduction",
        "REX1": "curvature factor of combined Fx", "REX2": "curvature factor of combined Fx with load",
        "RHX1": "shift factor for combined slip Fx reduction", "PTX1": "relaxation length SigKap0/Fz at Fznom",
        "PTX2": "variation of SigKap0/Fz with load", "PTX3": "variation of SigKap0/Fz with exponent of load",
    },
    "LATERAL_COEFFICIENTS": {
        "PCY1": "shape factor Cfy", "PDY1": "lateral friction Muy", "PDY2": "variation of friction Muy with load",
        "PDY3": "variation of friction Muy with camber squared", "PEY1": "lateral curvature Efy at Fznom",
        "PEY2": "variation of curvature Efy with load", "PEY3": "zero-order camber dependency of curvature Efy",
        "PEY4": "variation of curvature Efy with camber", "PKY1": "maximum value of stiffness Kfy/Fznom",
        "PKY2": "load at which Kfy reaches its maximum value", "PKY3": "variation of Kfy/Fznom with camber",
        "PHY1": "horizontal shift Shy at Fznom", "PHY2": "variation of shift Shy with load",
        "PHY3": "variation of shift Shy with camber", "PVY1": "vertical shift Svy/Fz at Fznom",
        "PVY2": "variation of shift Svy/Fz with load", "PVY3": "variation of shift Svy/Fz with camber",
        "PVY4": "variation of shift Svy/Fz with camber and load", "RBY1": "slope factor for combined Fy reduction",
        "RBY2": "variation of slope Fy reduction with alpha", "RBY3": "shift term for alpha in slope Fy reduction",
        "RCY1": "shape factor for combined Fy reduction", "REY1": "curvature factor of combined Fy",
        "REY2": "curvature factor of combined Fy with load", "RHY1": "shift factor for combined Fy reduction",
        "RHY2": "shift factor for combined Fy reduction with load", "RVY1": "kappa-induced side force Svyk/Muy*Fz at Fznom",
        "RVY2": "variation of Svyk/Muy*Fz with load", "RVY3": "variation of Svyk/Muy*Fz with camber",
        "RVY4": "variation of Svyk/Muy*Fz with alpha", "RVY5": "variation of Svyk/Muy*Fz with kappa",
        "RVY6": "variation of Svyk/Muy*Fz with atan(kappa)", "PTY1": "peak value of relaxation length SigAlp0/R0",
        "PTY2": "value of Fz/Fznom where SigAlp0 is extreme",
    },
}

#: Coefficients without which the Magic Formula is undefined (a zero would divide or flatten it).
REQUIRED = {
    "DIMENSION": ("UNLOADED_RADIUS",),
    "VERTICAL": ("FNOMIN",),
    "LONGITUDINAL_COEFFICIENTS": ("PCX1", "PDX1", "PKX1", "RBX1", "RCX1"),
    "LATERAL_COEFFICIENTS": ("PCY1", "PDY1", "PKY1", "PKY2", "RBY1", "RCY1"),
}
#: Required values that must also be positive.
_POSITIVE = ("UNLOADED_RADIUS", "FNOMIN", "PCX1", "PDX1", "PCY1", "PDY1", "RCX1", "RCY1", "VERTICAL_STIFFNESS")
#: Required values that must not be zero.
_NONZERO = ("PKX1", "PKY1", "PKY2")

#: Sections of the format that are checked for syntax only.
SKIPPED = frozenset((
    "MDI_HEADER", "SHAPE", "LONG_SLIP_RANGE", "SLIP_ANGLE_RANGE", "INCLINATION_ANGLE_RANGE",
    "VERTICAL_FORCE_RANGE", "OVERTURNING_COEFFICIENTS", "ROLLING_COEFFICIENTS", "ALIGNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS", "OPERATING_CONDITIONS", "INFLATION_PRESSURE_RANGE", "INERTIA", "STRUCTURAL",
    "CONTACT_PATCH", "DYNAMIC_COEFFICIENTS", "LOADED_RADIUS_COEFFICIENTS", "DEFLECTION_LOAD_CURVE",
    "TIRE_CONDITIONS", "PARAMETER", "FITTING_PARAMETERS",
))

#: Accepted spellings of the SI units (the coefficients of MF 5.2 are fitted in SI and radians).
_UNITS = {
    "LENGTH": {"meter", "metre", "m"},
    "FORCE": {"newton", "n"},
    "ANGLE": {"radian", "radians", "rad"},
    "MASS": {"kg", "kilogram"},
    "TIME": {"second", "sec", "s"},
}
_MF5_FITTYP = (5, 51, 52)

_SECTION = re.compile(r"\[\s*([A-Za-z0-9_]+)\s*\]\s*$")
_KEY = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\s*=\s*")
_NUM = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_NUMBER = re.compile(_NUM + "$")
_TABLE_ROW = re.compile(rf"""(?:\{{[^{{}}]*\}}|\([A-Za-z0-9_ ]+\)|'[^']*'|"[^"]*"|{_NUM}(?:\s+{_NUM})*)$""")


@dataclass(frozen=True)
class TyreModel:
    """One tyre's Magic Formula 5.2 coefficients, as read from a property file.

    ``coefficients`` holds the numbers of the checked sections by key; attribute access
    (``model.PCX1``) gives a coefficient, 0.0 for an absent one. ``scaling`` is the file's
    ``[SCALING_COEFFICIENTS]`` (1 where absent). ``side`` is ``TYRESIDE`` (``LEFT`` unless given):
    the side of the car the tyre was measured for.
    """

    name: str
    coefficients: Mapping[str, float]
    scaling: Scaling
    side: str = "LEFT"

    def __hash__(self) -> int:
        return hash((self.name, tuple(sorted(self.coefficients.items())), self.scaling, self.side))

    def __getattr__(self, key: str) -> float:
        if key in _ALL_KEYS:
            return self.coefficients.get(key, 0.0)
        raise AttributeError(key)

    @property
    def fz0(self) -> float:
        """Nominal load FNOMIN [N]."""
        return self.coefficients["FNOMIN"]

    @property
    def radius(self) -> float:
        """Free (unloaded) radius UNLOADED_RADIUS [m]."""
        return self.coefficients["UNLOADED_RADIUS"]


_ALL_KEYS = frozenset(k for keys in SECTIONS.values() for k in keys)


def load(path: str | Path) -> TyreModel:
    """Read a ``.tir`` file; its name (without suffix) names the model."""
    return parse(read_text_bounded(path, MAX_BYTES, "tyre property file"), str(path), Path(path).stem)


_BUNDLED_DIR = Path(__file__).with_name("tyres")


def bundled_names() -> tuple[str, ...]:
    """Names of the tyre files shipped with the library (``tyres/<name>.tir``), sorted."""
    return tuple(sorted(p.stem for p in _BUNDLED_DIR.glob("*.tir")))


@functools.lru_cache(maxsize=None)
def bundled(name: str) -> TyreModel:
    """A tyre file shipped with the library, read once (the record is frozen)."""
    return load(bundled_path(name))


def bundled_path(name: str) -> Path:
    """Path of a bundled tyre file; unknown names raise an InputError naming the choices."""
    if name not in bundled_names():
        raise InputError(f"no bundled tyre {name!r} (bundled: {', '.join(bundled_names())})")
    return _BUNDLED_DIR / f"{name}.tir"


def parse(text: str, file: str = "<tir>", name: str = "tyre") -> TyreModel:
    """Parse the text of a ``.tir`` file (``file`` is used in error positions)."""
    if len(text) > MAX_BYTES:
        raise InputError(f"tyre property file larger than {MAX_BYTES} bytes", file_pos(file))
    values: dict[str, float] = {}
    where: dict[str, SourcePos] = {}
    section_pos: dict[str, SourcePos] = {}
    strings: dict[tuple[str, str], tuple[str, SourcePos]] = {}
    section = None
    for lineno, line in enumerate(text.splitlines(), start=1):
        body, col0 = _strip(line)
        if not body:
            continue
        pos = SourcePos(file, lineno, col0 + 1)
        m = _SECTION.match(body)
        if m:
            section = m.group(1).upper()
            if section not in SECTIONS and section not in SKIPPED and section not in ("UNITS", "MODEL"):
                raise InputError(f"unknown section [{m.group(1)}]", pos)
            if section in section_pos:
                raise InputError(f"duplicate section [{m.group(1)}] (first at line {section_pos[section].line})", pos)
            section_pos[section] = pos
            continue
        if section is None:
            raise InputError("content before the first [SECTION] header", pos)
        m = _KEY.match(body)
        if m is None:
            if section in SKIPPED and _TABLE_ROW.match(body):
                continue
            raise InputError(f"expected KEY = value in [{section}]", pos)
        key = m.group(1).upper()
        raw = body[m.end():].rstrip()
        vpos = SourcePos(file, lineno, col0 + m.end() + 1)
        if section in SKIPPED:
            continue
        if section in ("UNITS", "MODEL"):
            if (section, key) in strings:
                raise InputError(f"duplicate key {key} (first at line {strings[section, key][1].line})", pos)
            strings[section, key] = (_value(raw, vpos, allow_empty=section == "MODEL"), vpos)
            if (section, key) == ("MODEL", "FITTYP"):
                _check_fittyp(*strings[section, key])
            continue
        if key not in SECTIONS[section]:
            raise InputError(f"unknown key {m.group(1)} in [{section}]", pos)
        if key in values:
            raise InputError(f"duplicate key {key} (first at line {where[key].line})", pos)
        value = _value(raw, vpos)
        if not isinstance(value, float):
            raise InputError(f"{key} must be a number, not {raw}", vpos)
        values[key], where[key] = value, vpos
    _check_units(strings)
    side = _check_model(strings)
    for sec, keys in REQUIRED.items():
        for key in keys:
            if key not in values:
                at = section_pos.get(sec, file_pos(file))
                raise InputError(f"missing required coefficient {key} in [{sec}]", at)
    for key in _POSITIVE:
        if key in values and not values[key] > 0.0:
            raise InputError(f"{key} must be positive, not {values[key]:g}", where[key])
    for key in _NONZERO:
        if values[key] == 0.0:
            raise InputError(f"{key} must not be zero", where[key])
    scaling = Scaling(**{k: values[k] for k in SCALING_KEYS if k in values})
    return TyreModel(name, MappingProxyType(dict(values)), scaling, side)


def _strip(line: str) -> tuple[str, int]:
    """A line's content without its comment and surrounding blanks, and the content's column."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in "$!":
            line = line[:i]
            break
    stripped = line.strip()
    return stripped, (line.index(stripped) if stripped else 0)


def _value(raw: str, pos: SourcePos, allow_empty: bool = False) -> float | str:
    """A value: a finite number or a quoted string (never evaluated)."""
    if not raw:
        if allow_empty:
            return ""
        raise InputError("missing value after '='", pos)
    if raw[0] in "'\"":
        if len(raw) < 2 or raw[-1] != raw[0]:
            raise InputError(f"unterminated string {raw}", pos)
        return raw[1:-1]
    if _NUMBER.match(raw):
        number = float(raw)
        if not math.isfinite(number):
            raise InputError(f"value {raw} is not a finite number", pos)
        return number
    if raw.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        raise InputError(f"value {raw} is not a finite number", pos)
    raise InputError(f"expected a number or a quoted string, not {raw}", pos)


def _check_units(strings) -> None:
    for (section, key), (value, pos) in strings.items():
        if section != "UNITS":
            continue
        if key not in _UNITS:
            raise InputError(f"unknown key {key} in [UNITS]", pos)
        if not isinstance(value, str) or value.strip().lower() not in _UNITS[key]:
            raise InputError(f"{key} unit {value!r} is not supported: the coefficients are read in SI "
                             f"(meter, newton, radian, kg, second)", pos)


def _check_fittyp(value, pos: SourcePos) -> None:
    """Refuse a file of another Magic Formula version as soon as its FITTYP is read."""
    if value not in tuple(float(v) for v in _MF5_FITTYP):
        raise InputError(f"FITTYP {value!r} is not a Magic Formula 5.x tyre (5, 51 or 52): "
                         "this reader reads MF 5.2 / PAC2002 files", pos)


def _check_model(strings) -> str:
    side = strings.get(("MODEL", "TYRESIDE"))
    if side is None:
        return "LEFT"
    value = str(side[0]).strip().upper()
    if value not in ("LEFT", "RIGHT"):
        raise InputError(f"TYRESIDE must be 'LEFT' or 'RIGHT', not {side[0]!r}", side[1])
    return value
