"""MSL functions that the reader evaluates where a modifier calls them, as data and formulas.

A modifier may compute a table parameter by an MSL function (Translational.Examples.Friction:
``f_pos=Examples.Utilities.GenerateStribeckFrictionTable(F_prop=1, F_Coulomb=5, ...)``). The
reader runs no Modelica algorithm; the functions listed here are evaluated by the formula their
MSL documentation states. Arguments are given by position or name (pymoca keeps no names: the
parse step records them, :attr:`.parse.ParsedFile.named`); any other function is refused.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

#: Largest table a function may generate (rows), bounded before it is computed.
MAX_ROWS = 10_000


@dataclass(frozen=True)
class TableFunction:
    """A function returning a table: its inputs in order (with units), defaults, the formula."""

    inputs: tuple[tuple[str, str], ...]  # (name, unit)
    defaults: dict[str, float]
    rows: Callable[..., list[list[float]]]


def _stribeck(F_prop: float, F_Coulomb: float, F_Stribeck: float, fexp: float, v_max: float,
              nTable: float) -> list[list[float]]:
    """GenerateStribeckFrictionTable: nTable rows v = v_max*(i-1)/(nTable-1), i = 1 .. nTable, and
    f = F_Coulomb + F_prop*v + F_Stribeck*exp(-fexp*v) (MSL v4.0.0 documentation)."""
    n = int(nTable)
    if n != nTable or not 2 <= n <= MAX_ROWS:
        raise ValueError(f"nTable must be an integer in 2 .. {MAX_ROWS}")
    rows = []
    for i in range(n):
        v = v_max * i / (n - 1)
        rows.append([v, F_Coulomb + F_prop * v + F_Stribeck * math.exp(-fexp * v)])
    return rows


FUNCTIONS: dict[str, TableFunction] = {
    "Modelica.Mechanics.Translational.Examples.Utilities.GenerateStribeckFrictionTable": TableFunction(
        (("F_prop", "N.s/m"), ("F_Coulomb", "N"), ("F_Stribeck", "N"), ("fexp", "s/m"), ("v_max", ""), ("nTable", "")),
        {"nTable": 100.0}, _stribeck),
}
