"""The generated functions evaluated on Python floats, for single runs.

The generated code (:mod:`sra_aug.sim.codegen`) is numpy throughout so that the batched path
can broadcast it over scenarios; a single run calls it with one state vector, where every numpy
call on a scalar costs about a microsecond of dispatch. The same code with globals
whose ``_np`` holds the :mod:`math` functions, with states, parameters and modes handed over as
Python lists, is 4-5x faster (the vehicle's right-hand side: 840 us -> 190 us, docs/decisions.md).

Only the semantics of exceptional values differ: :mod:`math` raises where numpy answers inf or
NaN (a division by zero, ``log(0)``, ``sqrt(-1)``, an overflow), and a negative base to a
fractional power is complex in Python. Any such evaluation is repeated by the numpy function,
so results are numpy's exactly; a comparison or ``abs`` of a complex raises too, so no complex
value reaches a result. Functions that run a Newton iteration or take table slopes stay numpy
(their helpers work on arrays).
"""

from __future__ import annotations

import math
import types

import numpy as np

from sra_aug.sim import runtime

_ARRAY_HELPERS = ("_newton(", "_slope(", "_start(", "_store(")


def _maximum(a, b):
    return a if a >= b or a != a else b


def _minimum(a, b):
    return a if a <= b or a != a else b


def _abs(v):
    return v if v >= 0.0 else -v


def _sign(v):
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else (0.0 if v == 0.0 else v))


class _Math:
    """What generated code calls as ``_np.<name>``, on floats."""

    sin, cos, tan, exp, log, sqrt = math.sin, math.cos, math.tan, math.exp, math.log, math.sqrt
    tanh, sinh, cosh = math.tanh, math.sinh, math.cosh
    arctan, arcsin, arccos, arctan2 = math.atan, math.asin, math.acos, math.atan2
    maximum, minimum = staticmethod(_maximum), staticmethod(_minimum)
    abs, sign = staticmethod(_abs), staticmethod(_sign)

    @staticmethod
    def logical_and(a, b):
        return bool(a) and bool(b)

    @staticmethod
    def logical_or(a, b):
        return bool(a) or bool(b)

    @staticmethod
    def logical_not(a):
        return not a


def _where(cond, a, b):
    return a if cond else b


def _namespace() -> dict:
    ns = runtime.namespace()
    ns.update({"_np": _Math, "_where": _where})
    return ns


_FAILED = (ArithmeticError, ValueError, TypeError)


def bind(st, names: tuple[str, ...], p: np.ndarray, tb: dict) -> dict:
    """{name: f(t, x, m, g)} for each of ``names``, on floats where the function allows it (else
    numpy), with one run's parameters and tables bound."""
    cache = st.fns.setdefault("_scalar", {})
    missing = [n for n in names if n not in cache]
    ns = _namespace() if missing else None
    for name in missing:
        if any(h in _definition(st.source, name) for h in _ARRAY_HELPERS):
            cache[name] = None
            continue
        # the numpy function's code with the float namespace as its globals: nothing is compiled again
        cache[name] = types.FunctionType(st.fns[name].__code__, ns, name)
    return {n: _bound(cache[n], st.fns[n], p, tb) for n in names}


def _definition(source: str, name: str) -> str:
    """The top-level ``def name`` of the generated source (each function stands alone)."""
    start = 0 if source.startswith(f"def {name}(") else source.index(f"\ndef {name}(") + 1
    end = source.find("\ndef ", start)
    return source[start:end if end > 0 else None]


def _bound(fast, exact, p: np.ndarray, tb: dict):
    """f(t, x, m, g), with ``f.held(m, g)``: ``h(t, x, out)`` for the modes and loop starts held
    over an integration segment (its modes converted once), writing the values into the float
    array ``out`` (converted there: a complex value raises there as in ``np.array``) and
    returning them (a list, or numpy's values)."""
    if fast is None:
        def f(t, x, m, g):
            return np.asarray(exact(t, x, p, tb, m, g), dtype=float)

        def held(m, g):
            def h(t, x, out):
                out[:] = v = f(t, x, m, g)
                return v
            return h
        f.held = held
        return f
    p_list = p.tolist()

    def f(t, x, m, g):
        try:
            return np.array(fast(float(t), x.tolist(), p_list, tb, m.tolist(), g), dtype=float)
        except _FAILED:
            return np.asarray(exact(t, x, p, tb, m, g), dtype=float)

    def held(m, g):
        m_list = m.tolist()

        def h(t, x, out):
            try:
                out[:] = v = fast(float(t), x.tolist(), p_list, tb, m_list, g)
            except _FAILED:
                out[:] = v = np.asarray(exact(t, x, p, tb, m, g), dtype=float)
            return v
        return h
    f.held = held
    return f
