"""Elementary functions that accept floats, numpy arrays or symbolic expressions alike.

The driving library writes each law (tyre forces, body dynamics, path geometry, driver control)
once, as a plain function of its inputs. Called with :class:`~sra_aug.expr.Expr` arguments it
builds the component's equations; called with numbers or arrays it evaluates the same law, which
is what the closed-form tests and the geometry helpers need. Only smooth functions and ``min``/
``max`` are offered: they need no solver events, which keeps a vehicle run fast.
"""

from __future__ import annotations

from sra_aug import expr as ex


def _np():
    """numpy, imported on the first numeric call: building equations (and the CLI's start-up) needs none."""
    import numpy

    return numpy


def _symbolic(*xs) -> bool:
    return any(isinstance(x, ex.Expr) for x in xs)


def sin(x):
    return ex.sin(x) if _symbolic(x) else _np().sin(x)


def cos(x):
    return ex.cos(x) if _symbolic(x) else _np().cos(x)


def tan(x):
    return ex.tan(x) if _symbolic(x) else _np().tan(x)


def exp(x):
    return ex.exp(x) if _symbolic(x) else _np().exp(x)


def atan(x):
    return ex.atan(x) if _symbolic(x) else _np().arctan(x)


def atan2(y, x):
    return ex.atan2(y, x) if _symbolic(y, x) else _np().arctan2(y, x)


def tanh(x):
    return ex.tanh(x) if _symbolic(x) else _np().tanh(x)


def sqrt(x):
    return ex.sqrt(x) if _symbolic(x) else _np().sqrt(x)


def absolute(x):
    return ex.absolute(x) if _symbolic(x) else _np().abs(x)


def minimum(a, b):
    return ex.smin(a, b) if _symbolic(a, b) else _np().minimum(a, b)


def maximum(a, b):
    return ex.smax(a, b) if _symbolic(a, b) else _np().maximum(a, b)


def clip(x, lo, hi):
    """``x`` limited to ``[lo, hi]`` (continuous, no event)."""
    return minimum(maximum(x, lo), hi)
