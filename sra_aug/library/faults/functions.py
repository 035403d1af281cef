"""The fault functions (1)-(4) of the SRA paper: how a fault moves a parameter away from p0.

Continuous functions take the ``intensity`` in [0, 1], discrete ones the ``active`` flag; both
get the fault's positive ``scale`` and the function's coefficients. Each function is written once,
as its formula text in the equation language of user types (:mod:`sra_aug.library.equation_text`):
``p = <expression>`` for a continuous function, ``p = <expression> when active`` for a discrete
one, which is p0 while not active. The counterparts' equations, the Modelica export's
``<p>_faulty`` equation, the numbers of ``sra faults`` and the text shown by ``sra library show``
and docs/faults.md all come from that one text, so they cannot disagree.

At intensity 0 / active false every function returns p0 itself, exactly: the multiplicative and
exponential forms because ``(scale*0)^n == 0`` and ``exp(0) == 1``; the discrete forms because
they select p0 by a relation on ``active``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from sra_aug import expr as ex
from sra_aug.library.equation_text import Node, build, parse_equation


#: the suffix of a discrete function's formula: the expression holds while active, p0 otherwise
WHEN_ACTIVE = " when active"


@dataclass(frozen=True)
class FaultFunction:
    """One parameter fault function: its class, its coefficients (name -> default) and formula.

    ``formula`` is the function's only definition (see the module docstring); it may name p0,
    scale, the intensity (continuous functions) and the coefficients.
    """

    name: str
    discrete: bool
    coefficients: tuple[tuple[str, float], ...]
    formula: str
    doc: str

    def defaults(self) -> dict[str, float]:
        return dict(self.coefficients)

    @cached_property
    def tree(self) -> Node:
        """The parsed right-hand side of the formula."""
        text = self.formula.removesuffix(WHEN_ACTIVE) if self.discrete else self.formula
        lhs, rhs = parse_equation(text)
        if lhs != ("name", 0, "p") or (self.discrete and not self.formula.endswith(WHEN_ACTIVE)):
            raise ValueError(f"fault function {self.name!r}: the formula must read 'p = ...'"
                             + (f" ending in {WHEN_ACTIVE.strip()!r}" if self.discrete else ""))
        return rhs

    def value(self, p0, level, scale, coefficients: dict):
        """The faulty value by this function's formula (numbers give a number)."""
        known = {"p0": p0, "scale": scale, **coefficients}
        if not self.discrete:
            known["intensity"] = level

        def lookup(name: str) -> ex.Expr:
            if name not in known:
                raise ValueError(f"fault function {self.name!r}: its formula names {name!r}, which is not p0, scale, "
                                 "the intensity or a coefficient")
            return ex.as_expr(known[name])

        faulty = build(self.tree, lookup)
        if not self.discrete:
            return _number_if_all(faulty, p0, level, scale, *coefficients.values())
        return _select(level, _number_if_all(faulty, p0, scale, *coefficients.values()), p0)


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


def _number_if_all(e: ex.Expr, *inputs):
    """``e`` as a float where every input is a number (the expression then folded to a constant)."""
    if any(isinstance(x, ex.Expr) for x in inputs):
        return e
    return ex.value(e)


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
    return f.value(p0, level, scale, c)
