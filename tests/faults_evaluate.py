"""A plain recursive evaluator of sra_aug.expr expressions, independent of the compiler, so the
fault library's equations can be checked against hand calculations on their own."""

from __future__ import annotations

import math

import numpy as np

from sra_aug import expr as ex

_FN = {
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "exp": math.exp, "log": math.log, "abs": abs,
    "tanh": math.tanh, "atan": math.atan, "sqrt": math.sqrt, "sign": lambda x: (x > 0) - (x < 0),
    "min": min, "max": max, "atan2": math.atan2, "sinh": math.sinh, "cosh": math.cosh,
}


def evaluate(e: ex.Expr, values: dict, tables: dict | None = None):
    """Value of ``e`` with symbols from ``values`` (keys: names, or (name, order) for derivatives)."""
    tables = tables or {}
    k = e.kind
    if k == "const":
        return e.args[0]
    if k == "sym":
        name, order = e.args
        return values[name] if order == 0 else values[(name, order)]
    if k == "add":
        c0, items = e.args
        return c0 + sum(c * evaluate(t, values, tables) for c, t in items)
    if k == "mul":
        out = 1.0
        for f in e.args:
            out *= evaluate(f, values, tables)
        return out
    if k == "pow":
        return evaluate(e.args[0], values, tables) ** evaluate(e.args[1], values, tables)
    if k == "fn":
        return _FN[e.args[0]](*(evaluate(a, values, tables) for a in e.args[1]))
    if k == "rel" and e.args[0] == "latch":
        return values["latch"]  # the held mode, given by the test (see latch_conditions)
    if k == "rel":
        g = evaluate(e.args[1], values, tables)
        return g > 0 if e.args[0] == ">" else g >= 0
    if k == "bool":
        return e.args[0]
    if k == "and":
        return evaluate(e.args[0], values, tables) and evaluate(e.args[1], values, tables)
    if k == "or":
        return evaluate(e.args[0], values, tables) or evaluate(e.args[1], values, tables)
    if k == "not":
        return not evaluate(e.args[0], values, tables)
    if k == "if":
        return evaluate(e.args[1] if evaluate(e.args[0], values, tables) else e.args[2], values, tables)
    if k == "table":
        rows = np.asarray(tables[e.args[0]], dtype=float)
        return float(np.interp(evaluate(e.args[1], values, tables), rows[:, 0], rows[:, 1]))
    raise TypeError(k)


def latch_conditions(e: ex.Expr, values: dict, tables: dict | None = None) -> tuple[bool, bool]:
    """(set holds, reset holds) of the first latch in ``e`` at ``values``: where its crossing
    function (:func:`sra_aug.expr.latch_parts`) is > 0."""
    node = next(n for n in ex.topological([e]) if n.kind == "rel" and n.args[0] == "latch")
    set_, reset = (evaluate(c, values, tables) > 0 for c in ex.latch_parts(node))
    return set_, reset


def defaults(ctype, instance: str, structural: dict | None = None) -> tuple[dict, dict]:
    """Runtime parameter defaults of an instance as symbol values, and its table defaults."""
    values, tables = {}, {}
    for p in ctype.parameters:
        if p.kind == "real" and p.default is not None:
            values[f"{instance}.{p.name}"] = float(p.default)
        elif p.kind == "table":
            tables[f"{instance}.{p.name}"] = p.default
    return values, tables


def solve_for(eqs, name: str, values: dict, tables: dict | None = None) -> float:
    """Value of the symbol ``name`` from the one equation of eqs linear in it."""
    s = ex.sym(name)
    for e in eqs:
        if s in ex.free_symbols(e):
            a, b = ex.linear_coefficient(e, s)
            try:
                return -evaluate(b, values, tables) / evaluate(a, values, tables)
            except KeyError:  # another unknown in this equation: try the next one
                continue
    raise AssertionError(f"no equation gives {name}")
