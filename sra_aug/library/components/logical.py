"""Boolean sources and logical blocks (Modelica.Blocks.Sources/Logical names).

A Boolean travels on a signal as 0 (false) or 1 (true) and is read as true above 0.5, so a
Boolean output drives a real input (a switch's control, a Switch's u2) and a relation of reals
(Greater, Less) gives a Boolean. The OnOffController's Boolean memory (pre(y) in MSL) is a latch
relation (``expr.latch``): set and reset at events, exactly as MSL's discrete block.
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.components.electrical_ideal import is_true
from sra_aug.library.components.signal import SI2SO, SISO, SO
from sra_aug.library.types import Parameter, Port, define, register

Sig = "signal"


def boolean(cond: ex.Expr) -> ex.Expr:
    """The Boolean signal (1.0 or 0.0) of a relation."""
    return ex.ifelse(cond, 1.0, 0.0)


BooleanStep = register(define(
    "signal.BooleanStep",
    "Boolean step: y = startValue before startTime, not startValue from startTime on.",
    extends=(SO,),
    parameters=(
        Parameter("startTime", "s", 0.0, "time of the step", faultable=False),
        Parameter("startValue", "", False, "output before startTime", faultable=False, kind="bool"),
    ),
    equations=lambda s: [s.y - boolean(ex.rel(">=", s.time, s.startTime) if not s.param("startValue")
                                       else ex.rel(">", s.startTime, s.time))],
    tags=("source",),
))


def _boolean_pulse(s) -> list:
    # true during the first width % of each period from startTime on: with theta the phase angle,
    # cos(theta - pi*w) > cos(pi*w) holds exactly on (0, 2*pi*w) of each period (see signal.Pulse)
    w = s.width / 100.0
    theta = 2.0 * math.pi * (s.time - s.startTime) / s.period
    on = ex.rel(">", ex.cos(theta - math.pi * w), ex.cos(math.pi * w))
    return [s.y - boolean(ex.logical_and(ex.rel(">=", s.time, s.startTime), on))]


BooleanPulse = register(define(
    "signal.BooleanPulse",
    "Boolean pulse: true during the first width % of every period from startTime on. Its edges are zero "
    "crossings of a periodic function: keep max_step below width*period/100 so that no pulse is stepped over.",
    extends=(SO,),
    parameters=(
        Parameter("width", "", 50.0, "width of the pulse in % of the period", min=0.0, max=100.0,
                  min_inclusive=False),
        Parameter("period", "s", 1.0, "time for one period", min=0.0, min_inclusive=False, faultable=False),
        Parameter("startTime", "s", 0.0, "time of the first pulse", faultable=False),
    ),
    equations=_boolean_pulse,
    tags=("source",),
))

Not = register(define(
    "signal.Not",
    "Logical not: y = not u.",
    extends=(SISO,),
    equations=lambda s: [s.y - boolean(ex.logical_not(is_true(s.u)))],
))

And = register(define(
    "signal.And",
    "Logical and: y = u1 and u2.",
    extends=(SI2SO,),
    equations=lambda s: [s.y - boolean(ex.logical_and(is_true(s.u1), is_true(s.u2)))],
))

Or = register(define(
    "signal.Or",
    "Logical or: y = u1 or u2.",
    extends=(SI2SO,),
    equations=lambda s: [s.y - boolean(ex.logical_or(is_true(s.u1), is_true(s.u2)))],
))

Greater = register(define(
    "signal.Greater",
    "Comparison of reals: y = u1 > u2 (Boolean).",
    extends=(SI2SO,),
    equations=lambda s: [s.y - boolean(ex.rel(">", s.u1, s.u2))],
))

Less = register(define(
    "signal.Less",
    "Comparison of reals: y = u1 < u2 (Boolean).",
    extends=(SI2SO,),
    equations=lambda s: [s.y - boolean(ex.rel(">", s.u2, s.u1))],
))


def _on_off(s) -> list:
    # MSL: y = pre(y) and u < reference + bandwidth/2 or u < reference - bandwidth/2: a set-reset
    # latch, set below the band, reset from its top; pre_y_start = true starts it set (the latch
    # of "y is false" then, which starts unset unless its set condition holds)
    low = s.reference - s.bandwidth / 2.0 - s.u
    high = s.u - (s.reference + s.bandwidth / 2.0)
    if s.param("pre_y_start"):
        on = ex.logical_not(ex.latch(high, low))
    else:
        on = ex.latch(low, high)
    return [s.y - boolean(on)]


OnOffController = register(define(
    "signal.OnOffController",
    "On-off controller (MSL Logical.OnOffController): y = pre(y) and u < reference + bandwidth/2 or u < "
    "reference - bandwidth/2, i.e. y becomes true when the measurement u falls below reference - bandwidth/2 "
    "and false when it rises above reference + bandwidth/2, and holds in between (a latch: exact, at events); "
    "at the start pre(y) = pre_y_start.",
    extends=(SO,),
    ports=(Port("reference", Sig, "reference signal", causality="input"),
           Port("u", Sig, "measurement", causality="input")),
    parameters=(Parameter("bandwidth", "", 0.1, "bandwidth around the reference", min=0.0),
                Parameter("pre_y_start", "", False, "value of pre(y) at the start", faultable=False, kind="bool")),
    equations=_on_off,
))
