"""Tables of time (Modelica.Blocks.Sources.CombiTimeTable and TimeTable) with exact breakpoints.

The table is a structural matrix: its rows become constants of the equations, and each
breakpoint a relation ``time >= shiftTime + t_k*timeScale``, linear in time with parameter
coefficients, so the compiler splits the integration exactly there (a time event) and the
output is affine in time between two events. The interval is chosen by a balanced tree of
these relations (depth log2 of the rows; duplicate times share one relation and mark a jump).

Periodic extrapolation repeats the table's span P = t_last - t_first: the abscissa is then the
sawtooth state ``tau`` (der(tau) = 1/timeScale), put back by P where it reaches t_last (an event
action, located exactly: tau is linear in time), so no breakpoint of any period is stepped over.
Its start is the phase of the start time, ``t_first + P*frac(...)``, an initial equation.
"""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.library.components.signal import SO
from sra_aug.library.types import Parameter, Port, Variable, define, register

#: outputs of a CombiTimeTable: MSL's y[nout] as y1 .. y8 (unused ones are 0)
OUTPUTS = 8
SMOOTHNESS = ("LinearSegments", "ConstantSegments", "ContinuousDerivative")
EXTRAPOLATION = ("HoldLastPoint", "LastTwoPoints", "Periodic", "NoExtrapolation")

_TIMING = (
    Parameter("timeScale", "s", 1.0, "time scale of the first table column", min=0.0, min_inclusive=False,
              faultable=False),
    Parameter("startTime", "s", 0.0, "output = offset for time < startTime", faultable=False),
    Parameter("shiftTime", "s", 0.0, "shift time of the first table column (MSL's default startTime is what "
              "the Modelica import gives where the source leaves it out)", faultable=False),
)


def _fail(s, what: str):
    raise ModelStructureError(f"component '{s.instance}': {what}")


def _rows(s) -> list[tuple[float, ...]]:
    rows = [tuple(r) for r in s.param("table")]
    if not rows:
        _fail(s, "parameter 'table' is empty")
    return rows


def _akima_slopes(times: list[float], values: list[float]) -> list[float]:
    """Akima's slopes at the rows (Akima 1970; MSL's ContinuousDerivative): a weighted mean of the
    divided differences either side, weights |d_{i+1} - d_i| and |d_{i-1} - d_{i-2}|, the
    differences continued past the ends as MSL does (d_{-1} = 2 d_0 - d_1, d_{-2} = 3 d_0 - 2 d_1,
    and mirrored at the right end)."""
    n = len(times)
    d = [(values[k + 1] - values[k]) / (times[k + 1] - times[k]) for k in range(n - 1)]
    ext = [3 * d[0] - 2 * d[1], 2 * d[0] - d[1], *d, 2 * d[-1] - d[-2], 3 * d[-1] - 2 * d[-2]]
    slopes = []
    for i in range(n):  # d_{i-2} .. d_{i+1} are ext[i] .. ext[i + 3]
        w_right, w_left = abs(ext[i + 3] - ext[i + 2]), abs(ext[i + 1] - ext[i])
        total = w_right + w_left
        slopes.append((w_right * ext[i + 1] + w_left * ext[i + 2]) / total if total > 0
                      else 0.5 * (ext[i + 1] + ext[i + 2]))
    return slopes


class _Column:
    """One table column as pieces of the abscissa x: interval j is t_j <= x < t_{j+1}."""

    def __init__(self, rows, col: int, smooth: str) -> None:
        self.t = [r[0] for r in rows]
        self.y = [r[col] for r in rows]
        # MSL interpolates a table of two rows linearly whatever the smoothness
        self.smooth = "LinearSegments" if smooth == "ContinuousDerivative" and len(rows) <= 2 else smooth
        self.m = _akima_slopes(self.t, self.y) if self.smooth == "ContinuousDerivative" else None

    def segment(self, j: int, x: ex.Expr) -> ex.Expr:
        t0, y0 = self.t[j], self.y[j]
        if self.smooth == "ConstantSegments" or self.t[j + 1] == t0:
            return ex.const(y0)
        h, slope = self.t[j + 1] - t0, (self.y[j + 1] - y0) / (self.t[j + 1] - t0)
        if self.m is None:
            return y0 + slope * (x - t0)
        m0, m1 = self.m[j], self.m[j + 1]  # the cubic Hermite piece through both rows with these slopes
        u = x - t0
        return y0 + u * (m0 + u * ((3 * slope - 2 * m0 - m1) / h + u * (m0 + m1 - 2 * slope) / (h * h)))

    def line(self, right: bool, x: ex.Expr) -> ex.Expr:
        """LastTwoPoints beyond an end: through the end row with the end's slope (of the last two
        rows; of the spline with ContinuousDerivative); the end value where those rows share a time."""
        k, j = (len(self.t) - 1, len(self.t) - 2) if right else (0, 0)
        if self.m is not None:
            slope = self.m[k]
        elif self.t[j + 1] == self.t[j]:
            return ex.const(self.y[k])
        else:
            slope = (self.y[j + 1] - self.y[j]) / (self.t[j + 1] - self.t[j])
        return self.y[k] + slope * (x - self.t[k])

    def piece(self, j: int, x: ex.Expr, extrapolation: str) -> ex.Expr:
        """Interval j of x: -1 before the first row, n - 1 from the last row on."""
        n = len(self.t)
        if n == 1:
            return ex.const(self.y[0])
        if extrapolation == "Periodic" and j == n - 1:  # the left limit at t_last (tau is put back at once)
            return self.segment(n - 2, x)
        if j < 0 or j == n - 1:
            if extrapolation == "LastTwoPoints":
                return self.line(j == n - 1, x)
            return ex.const(self.y[0] if j < 0 else self.y[-1])
        return self.segment(j, x)


def _select(column: _Column, lo: int, hi: int, x: ex.Expr, reached, extrapolation: str) -> ex.Expr:
    """The value on the intervals lo..hi, chosen by a balanced tree of the breakpoint relations."""
    if lo == hi:
        return column.piece(lo, x, extrapolation)
    mid = (lo + hi + 1) // 2
    return ex.ifelse(reached(mid), _select(column, mid, hi, x, reached, extrapolation),
                     _select(column, lo, mid - 1, x, reached, extrapolation))


def _frac(x: ex.Expr) -> ex.Expr:
    """x - floor(x) in [0, 1), from the angle 2*pi*x (0 at every integer)."""
    theta = 2.0 * math.pi * x
    return (ex.fn("atan2", -ex.sin(theta), -ex.cos(theta)) + math.pi) / (2.0 * math.pi)


def table_outputs(s, rows, outputs: list[str], columns: list[int], offsets: list[ex.Expr], smooth: str,
                  extrapolation: str) -> list:
    """outputs[k] = offsets[k] + column columns[k] (0-based) of the table at the scaled time,
    offsets[k] before startTime; and the sawtooth tau's equations (tau = 0 unless Periodic)."""
    n = len(rows)
    times = [r[0] for r in rows]
    eqs: list = []
    if extrapolation == "Periodic":
        period = times[-1] - times[0]
        if n < 2 or period <= 0.0:
            _fail(s, "Periodic extrapolation needs a table spanning a positive time")
        x = s.tau
        phase = (s.time - s.shiftTime) / s.timeScale - times[0]
        eqs += [ex.der(s.tau) - 1.0 / s.timeScale,
                s.tau_init - (s.tau - (times[0] + period * _frac(phase / period))),
                ex.reinit(ex.rel(">=", s.tau, times[-1]), s.tau, s.tau - period)]
        lo = 0

        def reached(k):
            return ex.rel(">=", s.tau, times[k])
    else:
        x = (s.time - s.shiftTime) / s.timeScale
        eqs += [s.tau, s.tau_init]  # no sawtooth
        lo = -1

        def reached(k):
            return ex.rel(">=", s.time, s.shiftTime + times[k] * s.timeScale)
    started = ex.rel(">=", s.time, s.startTime)
    for out, col, off in zip(outputs, columns, offsets):
        value = _select(_Column(rows, col, smooth), lo, n - 1, x, reached, extrapolation)
        eqs.append(s[out] - (off + ex.ifelse(started, value, 0.0)))
    if extrapolation == "NoExtrapolation":
        eqs += _range_checks(s, times)
    return eqs


def _range_checks(s, times: list[float]) -> list:
    """NoExtrapolation, as MSL: from startTime on, a time outside the table's range
    [shiftTime + t_first*timeScale, shiftTime + t_last*timeScale] stops the run with an error
    (event actions: where the run passes the range's end, and where startTime comes, or the run
    starts, before the range's start or after its end)."""
    first, last = s.shiftTime + times[0] * s.timeScale, s.shiftTime + times[-1] * s.timeScale
    started = ex.rel(">=", s.time, s.startTime)
    span = f"the table's range {times[0]:g} .. {times[-1]:g} (times timeScale, plus shiftTime)"
    message = f"extrapolation = NoExtrapolation: the time is outside {span}"
    return [ex.halt(ex.rel(">", s.time, last), ex.ifelse(started, 1.0, 0.0), message),
            ex.halt(started, first - s.time, message),
            ex.halt(started, s.time - last, message)]


def _combi(s) -> list:
    rows = _rows(s)
    width = len(rows[0])
    wanted = s.param("columns")
    flat = [v for r in wanted for v in r] if wanted else list(range(2, width + 1))
    if not 1 <= len(flat) <= OUTPUTS:
        _fail(s, f"{len(flat)} columns to interpolate; 1 to {OUTPUTS} are supported (outputs y1 .. y{OUTPUTS})")
    bad = [c for c in flat if c != int(c) or not 2 <= c <= width]
    if bad:
        _fail(s, f"columns {bad}: each must be a column 2 .. {width} of the table (column 1 is the time)")
    offsets = [v for r in s.param("offset") for v in r] or [0.0]
    if len(offsets) not in (1, len(flat)):
        _fail(s, f"offset has {len(offsets)} entries; it needs 1 or one per column ({len(flat)})")
    offsets = offsets * len(flat) if len(offsets) == 1 else offsets
    if s.param("smoothness") == "ContinuousDerivative" and any(a[0] == b[0] for a, b in zip(rows, rows[1:])):
        _fail(s, "ContinuousDerivative needs increasing times (a time given twice is a jump, which a spline "
                 "with a continuous derivative cannot make)")
    outputs = [f"y{k}" for k in range(1, len(flat) + 1)]
    eqs = table_outputs(s, rows, outputs, [int(c) - 1 for c in flat], [ex.const(o) for o in offsets],
                        s.param("smoothness"), s.param("extrapolation"))
    return eqs + [s[f"y{k}"] for k in range(len(flat) + 1, OUTPUTS + 1)]


_SAWTOOTH = (
    Variable("tau", "", "abscissa of the periodic table (a sawtooth; constant without Periodic extrapolation)"),
    Variable("tau_init", "", "initial equation of the sawtooth (0 at the start)", given=True),
)

CombiTimeTable = register(define(
    "signal.CombiTimeTable",
    "Table look-up in time (MSL Sources.CombiTimeTable, table given as a matrix): y_k = offset_k + column "
    "columns[k] of the table at (time - shiftTime)/timeScale, interpolated by smoothness (LinearSegments; "
    "ConstantSegments: the value of the previous row; ContinuousDerivative: Akima's spline, linear for two "
    "rows) and extrapolated by extrapolation (HoldLastPoint; LastTwoPoints: the line with the slope at the "
    "end, of the last two rows or of the spline; Periodic; NoExtrapolation: a time outside the table's range "
    "from startTime on stops the run with an error, as MSL's); y_k = offset_k before startTime. Every "
    "breakpoint is a time event; a time given twice is a jump. MSL's y[k] are y1 .. y8.",
    ports=tuple(Port(f"y{k}", "signal", f"output {k} (MSL y[{k}])", causality="output") for k in range(1, OUTPUTS + 1)),
    parameters=(
        Parameter("table", "", ((0.0, 0.0), (1.0, 1.0)), "rows (time, value of column 2, column 3, ...)",
                  kind="matrix", faultable=False),
        Parameter("columns", "", (), "table columns interpolated (2 .. width; empty: all after the time)",
                  kind="matrix", faultable=False),
        Parameter("offset", "", ((0.0,),), "offsets of the outputs (one for all or one per column)", kind="matrix",
                  faultable=False),
        Parameter("smoothness", "", "LinearSegments", "interpolation between the rows", kind="choice",
                  choices=SMOOTHNESS, faultable=False),
        Parameter("extrapolation", "", "LastTwoPoints", "outside the table's time span", kind="choice",
                  choices=EXTRAPOLATION, faultable=False),
        *_TIMING,
    ),
    variables=_SAWTOOTH,
    equations=_combi,
    tags=("source",),
))


def _time_table(s) -> list:
    rows = _rows(s)
    if len(rows[0]) != 2:
        _fail(s, f"parameter 'table' has {len(rows[0])} columns; a TimeTable has two (time, value)")
    if len(rows) > 1 and rows[0][0] != 0.0:
        _fail(s, f"the first time of the table must be 0, got {rows[0][0]:g}")
    return table_outputs(s, rows, ["y"], [1], [s.offset], "LinearSegments", "LastTwoPoints")


TimeTable = register(define(
    "signal.TimeTable",
    "Piecewise-linear signal from rows (time, value) (MSL Sources.TimeTable): y = offset + the table at "
    "(time - shiftTime)/timeScale, extrapolated through the first or last two rows, y = offset before "
    "startTime; the first time is 0, a time given twice is a jump, every breakpoint is a time event.",
    extends=(SO,),
    parameters=(
        Parameter("table", "", ((0.0, 0.0), (1.0, 1.0)), "rows (time, value)", kind="matrix", faultable=False),
        Parameter("offset", "", 0.0, "value added to the signal"),
        *_TIMING,
    ),
    variables=_SAWTOOTH,
    equations=_time_table,
    tags=("source",),
))
