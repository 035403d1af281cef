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
from sra_aug.sim.source_text import definition_span

_ARRAY_HELPERS = ("_newton(", "_slope(", "_start(", "_store(", "_values(")


def _maximum(a, b):
    return a if a >= b or a != a else b


def _minimum(a, b):
    return a if a <= b or a != a else b


def _abs(v):
    return v if v >= 0.0 else -v


def _sign(v):
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else (0.0 if v == 0.0 else v))


def _logical_and(a, b):
    return bool(a) and bool(b)


def _logical_or(a, b):
    return bool(a) or bool(b)


def _logical_not(a):
    return not a


#: what generated code calls as ``_np.<name>``, on floats: a module, whose attributes the
#: interpreter reads by a specialised lookup (a class attribute is a generic one, about 12 ns
#: more for each of the vehicle's 150 calls a right-hand side)
_MATH = types.ModuleType("sra_aug.sim.scalar.math")
_MATH.__dict__.update(
    sin=math.sin, cos=math.cos, tan=math.tan, exp=math.exp, log=math.log, sqrt=math.sqrt,
    tanh=math.tanh, sinh=math.sinh, cosh=math.cosh,
    arctan=math.atan, arcsin=math.asin, arccos=math.acos, arctan2=math.atan2,
    maximum=_maximum, minimum=_minimum, abs=_abs, sign=_sign,
    logical_and=_logical_and, logical_or=_logical_or, logical_not=_logical_not)


def _where(cond, a, b):
    return a if cond else b


def _namespace() -> dict:
    ns = runtime.namespace()
    ns.update({"_np": _MATH, "_where": _where})
    return ns


_FAILED = (ArithmeticError, ValueError, TypeError)


def bind(st, names: tuple[str, ...], p: np.ndarray, tb: dict) -> dict:
    """{name: f(t, x, m, g)} for each of ``names``, on floats where the function allows it (else
    numpy), with one run's parameters and tables bound."""
    p_list = p.tolist()
    return {n: _bound(_fast(st, n), st.fns[n], p, p_list, tb) for n in names}


def of_parameters(st, name: str, p: np.ndarray, tb: dict) -> np.ndarray:
    """The values of the generated function ``name(p, tb)`` of one parameter vector (``affine``,
    ``guesses``, ``hoisted``: the 1000-mass chain's affine matrix 4.7 ms in numpy, 0.5 ms on
    floats), as floats; numpy's where :mod:`math` raises, as :func:`bind`'s functions."""
    fast = _fast(st, name)
    if fast is not None:
        try:
            return np.array(fast(p.tolist(), tb), dtype=float)
        except _FAILED:
            pass
    return np.array(st.fns[name](p, tb), dtype=float)


def _fast(st, name: str):
    """The float version of the generated function ``name`` of structure ``st`` (kept with its
    functions), None where it calls a helper that works on arrays."""
    cache = st.fns.setdefault("_scalar", {})
    if name not in cache:
        start, end = definition_span(st.source, name)
        if any(h in st.source[start:end] for h in _ARRAY_HELPERS):
            cache[name] = None
        else:  # the numpy function's code with the float namespace as its globals: nothing is compiled again
            cache[name] = types.FunctionType(st.fns[name].__code__, _namespace(), name)
    return cache[name]


def _bound(fast, exact, p: np.ndarray, p_list: list, tb: dict):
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
