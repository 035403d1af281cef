"""The fault functions (1)-(4) of the SRA paper: how a fault moves a parameter away from p0.

Continuous functions take the ``intensity`` in [0, 1], discrete ones the ``active`` flag; both
get the fault's positive ``scale`` and the function's coefficients. Each function is written once
over numbers and symbolic expressions alike (the operators of :mod:`sra_aug.expr` accept floats),
so the equations of a counterpart and the values printed by ``sra faults`` cannot disagree.

At intensity 0 / active false every function returns p0 itself, exactly: the multiplicative and
exponential forms because ``(scale*0)**n == 0`` and ``exp(0) == 1``; the discrete forms because
they select p0 by a relation on ``active``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sra_aug import expr as ex


@dataclass(frozen=True)
class FaultFunction:
    """One parameter fault function: its class, its coefficients (name -> default) and formula."""

    name: str
    discrete: bool
    coefficients: tuple[tuple[str, float], ...]
    formula: str
    doc: str

    def defaults(self) -> dict[str, float]:
        return dict(self.coefficients)


FUNCTIONS: dict[str, FaultFunction] = {
    f.name: f
    for f in (
        FaultFunction("multiplicative", False, (("c0", 1.0), ("n", 1.0)),
                      "p = p0*(1 + c0*(scale*intensity)^n)", "equation (1): gradual relative change"),
        FaultFunction("exponential", False, (("c0", 1.0), ("n", 1.0)),
                      "p = p0*exp(c0*(scale*intensity)^n)", "equation (2): gradual change over decades"),
        FaultFunction("proportional", True, (("d0", 1.0),),
                      "p = p0*d0*scale when active", "equation (3): switched to a multiple of p0"),
        FaultFunction("alternative", True, (("p1", 1.0),),
                      "p = p1*scale when active", "equation (4): switched to another value"),
    )
}


def _exp(x):
    return ex.exp(x) if isinstance(x, ex.Expr) else math.exp(x)


def _select(level, faulty, nominal):
    """``faulty`` where the discrete level is on (> 0.5), else ``nominal``; event-safe."""
    if isinstance(level, ex.Expr) or isinstance(faulty, ex.Expr) or isinstance(nominal, ex.Expr):
        return ex.ifelse(ex.rel(">", level, 0.5), faulty, nominal)
    return faulty if level > 0.5 else nominal


def fault_function(name: str, p0, level, scale, coefficients: dict | None = None):
    """The faulty parameter value ``p`` by function ``name`` (numbers or expressions).

    ``level`` is the intensity for continuous functions and the activity (0 or 1, possibly
    switched in time) for discrete ones. Missing coefficients take the function's defaults.
    """
    try:
        f = FUNCTIONS[name]
    except KeyError:
        raise ValueError(f"unknown fault function {name!r} (known: {', '.join(FUNCTIONS)})") from None
    c = f.defaults()
    c.update(coefficients or {})
    unknown = set(c) - set(f.defaults())
    if unknown:
        raise ValueError(f"fault function {name!r} has no coefficient {sorted(unknown)[0]!r}")
    if name == "multiplicative":
        return p0 * (1 + c["c0"] * (scale * level) ** c["n"])
    if name == "exponential":
        return p0 * _exp(c["c0"] * (scale * level) ** c["n"])
    if name == "proportional":
        return _select(level, p0 * c["d0"] * scale, p0)
    return _select(level, c["p1"] * scale, p0)
