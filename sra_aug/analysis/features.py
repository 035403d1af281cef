"""Signal features: single numbers from a time series that do not depend on the output grid.

Every feature treats a signal as the piecewise-linear interpolant of its samples and computes
its functional of that interpolant exactly: times of events (crossings, pulse edges, entering a
band) are interpolated inside the segment where they happen, integrals and means are exact
integrals of the interpolant, and a window [t0, t1] is cut at interpolated end points. Refining
the grid therefore changes a feature by O(h^2 max|x''|) (h the sample spacing), never by the
O(h) of picking the nearest sample, and nothing refers to the solver tolerance: thresholds that
separate a real pulse from a numerical one (prominence, width) are in the signal's own units.

A feature that cannot be computed on this run (no crossing, a window beyond the end of the run)
raises :class:`FeatureUndefined` with the reason; requirements turn it into 'undecided'.
At a jump (two samples at the same time) the value at that time is the one after the jump;
a window [t0, t1] starts after a jump at t0 and ends before one at t1.
"""

from __future__ import annotations

import numpy as np

Direction = str  # "rising" | "falling" | "either"


class FeatureUndefined(Exception):
    """The feature has no value on this signal (the message says why)."""


def _arrays(t, x) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if x.shape != t.shape:  # a constant signal
        x = np.broadcast_to(x, t.shape)
    if t.ndim != 1 or t.size == 0:
        raise FeatureUndefined("the signal has no samples")
    if (t[1:] < t[:-1]).any():
        raise ValueError("time must be non-decreasing")
    return t, x


def _inside(t: np.ndarray, at: float) -> float:
    """``at`` moved onto the run when it misses an end only by rounding (1e-9 of the run's length),
    so an event time plus a delay that lands on the end of the run is not 'outside' it."""
    slack = 1e-9 * max(t[-1] - t[0], 1e-300)
    if t[0] - slack <= at < t[0]:
        return float(t[0])
    if t[-1] < at <= t[-1] + slack:
        return float(t[-1])
    return float(at)


def value_at(t, x, at: float) -> float:
    """The value of the interpolant at time ``at`` (undefined outside the run)."""
    t, x = _arrays(t, x)
    at = _inside(t, at)
    if not (t[0] <= at <= t[-1]):
        raise FeatureUndefined(f"time {at:.6g} s is outside the run [{t[0]:.6g}, {t[-1]:.6g}] s")
    i = int(np.searchsorted(t, at, side="right")) - 1
    if i >= t.size - 1:
        return float(x[-1])
    w = (at - t[i]) / (t[i + 1] - t[i])
    return float(x[i] + w * (x[i + 1] - x[i]))


def _value_before(t: np.ndarray, x: np.ndarray, at: float) -> float:
    """The left limit of the interpolant at ``at`` (the value before a jump there)."""
    i = int(np.searchsorted(t, at, side="left"))
    if i == 0 or t[i] == at:
        return float(x[i])
    w = (at - t[i - 1]) / (t[i] - t[i - 1])
    return float(x[i - 1] + w * (x[i] - x[i - 1]))


def window(t, x, t0: float | None = None, t1: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The samples of the interpolant on [t0, t1], with interpolated end points.

    A jump exactly at an end belongs outside the window: it starts with the value after a jump
    at t0 and ends with the value before a jump at t1, so a window that opens at an event (the
    brake pedal pressed) does not see the value from before it.
    """
    t, x = _arrays(t, x)
    t0 = t[0] if t0 is None else _inside(t, float(t0))
    t1 = t[-1] if t1 is None else _inside(t, float(t1))
    if t0 > t1:
        raise FeatureUndefined(f"empty window: t0 = {t0:.6g} s is after t1 = {t1:.6g} s")
    if t0 < t[0] or t1 > t[-1]:
        raise FeatureUndefined(
            f"window [{t0:.6g}, {t1:.6g}] s is not inside the run [{t[0]:.6g}, {t[-1]:.6g}] s"
        )
    lo = int(np.searchsorted(t, t0, side="right"))
    hi = int(np.searchsorted(t, t1, side="left"))
    inner = slice(lo, max(lo, hi))
    tw = np.concatenate(([t0], t[inner], [t1]))
    xw = np.concatenate(([value_at(t, x, t0)], x[inner], [_value_before(t, x, t1)]))
    return tw, xw


def initial(t, x) -> float:
    """The first value of the run."""
    return float(_arrays(t, x)[1][0])


def final(t, x) -> float:
    """The last value of the run."""
    return float(_arrays(t, x)[1][-1])


def minimum(t, x, t0=None, t1=None) -> float:
    """The minimum over [t0, t1] (the interpolant's minimum lies at a sample or an end point)."""
    return float(np.min(window(t, x, t0, t1)[1]))


def maximum(t, x, t0=None, t1=None) -> float:
    """The maximum over [t0, t1]."""
    return float(np.max(window(t, x, t0, t1)[1]))


def integral(t, x, t0=None, t1=None) -> float:
    """The integral over [t0, t1] (trapezoid rule = exact for the interpolant)."""
    tw, xw = window(t, x, t0, t1)
    return float(np.sum(np.diff(tw) * (xw[1:] + xw[:-1])) / 2.0)


def mean(t, x, t0=None, t1=None) -> float:
    """The time-weighted mean over [t0, t1], so idle time outside the window does not dilute it."""
    tw, xw = window(t, x, t0, t1)
    span = tw[-1] - tw[0]
    if span <= 0:
        raise FeatureUndefined("the mean over a window of zero length is undefined")
    return float(np.sum(np.diff(tw) * (xw[1:] + xw[:-1])) / 2.0 / span)


def rms(t, x, t0=None, t1=None) -> float:
    """The root mean square over [t0, t1]: exact integral of the squared interpolant."""
    tw, xw = window(t, x, t0, t1)
    span = tw[-1] - tw[0]
    if span <= 0:
        raise FeatureUndefined("the RMS over a window of zero length is undefined")
    a, b = xw[:-1], xw[1:]
    return float(np.sqrt(np.sum(np.diff(tw) * (a * a + a * b + b * b)) / 3.0 / span))


def _segment_crossing(t, x, j: int, level: float) -> float:
    """Time in segment (j-1, j] at which the interpolant reaches ``level`` (x[j-1] < level <= x[j])."""
    dx = x[j] - x[j - 1]
    if t[j] == t[j - 1] or dx == 0:
        return float(t[j])
    return float(t[j - 1] + (level - x[j - 1]) / dx * (t[j] - t[j - 1]))


def _rising(t, x, level: float, hysteresis: float) -> float | None:
    """First rising crossing (Schmitt trigger) on the window samples, or None."""
    below = x < level - hysteresis
    if not below.any():
        return None
    first_below = int(np.argmax(below))
    above = x[first_below:] >= level + hysteresis
    if not above.any():
        return None
    fire = first_below + int(np.argmax(above))
    armed = int(np.flatnonzero(below[:fire])[-1])
    j = armed + 1 + int(np.argmax(x[armed + 1 : fire + 1] >= level))
    return _segment_crossing(t, x, j, level)


def crossing_time(
    t, x, level: float, direction: Direction = "rising", hysteresis: float = 0.0, after: float | None = None
) -> float:
    """Time of the first crossing of ``level`` at or after ``after``, interpolated.

    A rising crossing counts once the signal has been below ``level - hysteresis`` and then
    reaches ``level + hysteresis``; the time reported is when it first reached ``level`` on that
    way up. Noise that stays inside the hysteresis band makes no crossing. Falling is the mirror
    image; ``either`` takes the earlier of the two.
    """
    if hysteresis < 0:
        raise ValueError("hysteresis must be non-negative")
    tw, xw = window(t, x, after, None)
    found = []
    if direction in ("rising", "either"):
        found.append(_rising(tw, xw, level, hysteresis))
    if direction in ("falling", "either"):
        found.append(_rising(tw, -xw, -level, hysteresis))
    if direction not in ("rising", "falling", "either"):
        raise ValueError(f"unknown direction {direction!r}")
    times = [f for f in found if f is not None]
    if not times:
        start = "" if after is None else f" after {float(after):.6g} s"
        band = f" with hysteresis {hysteresis:.6g}" if hysteresis else ""
        raise FeatureUndefined(f"no {direction} crossing of {level:.6g}{band}{start}")
    return min(times)


def pulses(t, x, prominence: float, width: float = 0.0) -> list[tuple[float, float]]:
    """The pulses of a signal as (leading edge, trailing edge) times at half their prominence.

    A pulse is a peak whose prominence (height above the higher of the two surrounding minima)
    is at least ``prominence`` and whose width at half prominence is at least ``width`` seconds;
    both thresholds are in the signal's own units, so a one-sample spike or a solver wiggle is
    not a pulse whatever the tolerance. Edges are the interpolated crossings of the half-prominence
    level, the usual reference for pulse timing (IEEE 181's 50 % reference level).
    """
    from scipy.signal import find_peaks, peak_widths

    t, x = _arrays(t, x)
    if prominence <= 0:
        raise ValueError("prominence must be positive")
    if t.size < 3:
        return []
    peaks, props = find_peaks(x, prominence=prominence)
    if peaks.size == 0:
        return []
    _, _, left, right = peak_widths(
        x, peaks, rel_height=0.5, prominence_data=(props["prominences"], props["left_bases"], props["right_bases"])
    )
    index = np.arange(t.size, dtype=float)
    lead, trail = np.interp(left, index, t), np.interp(right, index, t)
    return [(float(a), float(b)) for a, b in zip(lead, trail) if b - a >= width]


def pulse_time(t, x, prominence: float, width: float = 0.0, n: int = 1) -> float:
    """Leading-edge time of the n-th pulse (1-based); see :func:`pulses`."""
    found = pulses(t, x, prominence, width)
    if n < 1:
        raise ValueError("pulse number n starts at 1")
    if len(found) < n:
        raise FeatureUndefined(
            f"pulse {n} requested but {len(found)} pulse(s) of prominence >= {prominence:.6g} "
            f"and width >= {width:.6g} s found"
        )
    return found[n - 1][0]


def pulse_count(t, x, prominence: float, width: float = 0.0) -> float:
    """The number of pulses; see :func:`pulses`."""
    return float(len(pulses(t, x, prominence, width)))


def band_margin(t, x, lo, hi, t0=None, t1=None) -> float:
    """Smallest distance to the band edges over [t0, t1]: min of (x - lo, hi - x), negative outside.

    ``lo`` and ``hi`` are numbers or arrays on the same grid (bounds that are functions of time or
    of another signal, e.g. lateral limits as a table of travelled distance).
    """
    t, x = _arrays(t, x)
    # each distance is linear between samples, the smaller of the two is not: take their minima apart
    below = np.min(window(t, x - np.broadcast_to(lo, t.shape), t0, t1)[1])
    above = np.min(window(t, np.broadcast_to(hi, t.shape) - x, t0, t1)[1])
    return float(min(below, above))


def settling_time(t, x, tol: float, final_value: float | None = None, t0: float | None = None) -> float:
    """Time from t0 until the signal stays within ``final_value +- tol`` for the rest of the run.

    ``final_value`` defaults to the last value. The entry time is interpolated on the segment where
    the signal enters the band for the last time; a signal that is outside the band at the end of
    the run (e.g. drifting away) has not settled and the feature is undefined.
    """
    if tol <= 0:
        raise ValueError("tolerance must be positive")
    tw, xw = window(t, x, t0, None)
    target = float(xw[-1]) if final_value is None else float(final_value)
    dev = np.abs(xw - target)
    outside = np.flatnonzero(dev > tol)
    if outside.size == 0:
        return 0.0
    k = int(outside[-1])
    if k == xw.size - 1:
        raise FeatureUndefined(
            f"not settled: |x - {target:.6g}| = {dev[-1]:.6g} > {tol:.6g} at the end of the run"
        )
    edge = target + tol if xw[k] > target else target - tol
    sign = -1.0 if xw[k] > target else 1.0  # make the entry an upward crossing of the edge
    return _segment_crossing(tw, sign * xw, k + 1, sign * edge) - float(tw[0])


def _step(t, x, initial_value, final_value, t0, t1) -> tuple[np.ndarray, np.ndarray, float, float]:
    tw, xw = window(t, x, t0, t1)
    a = float(xw[0]) if initial_value is None else float(initial_value)
    b = float(xw[-1]) if final_value is None else float(final_value)
    if a == b:
        raise FeatureUndefined(f"no step: initial and final value are both {a:.6g}")
    return tw, xw, a, b


def overshoot(t, x, initial_value=None, final_value=None, t0=None, t1=None) -> float:
    """Overshoot of a step response as a fraction of the step: (peak - final) / (final - initial).

    The peak is the extreme value in the direction of the step, so a falling step works alike.
    Initial and final values default to the values at the window's ends.
    """
    tw, xw, a, b = _step(t, x, initial_value, final_value, t0, t1)
    peak = float(np.max(xw)) if b > a else float(np.min(xw))
    return (peak - b) / (b - a)


def rise_time(t, x, low=0.1, high=0.9, initial_value=None, final_value=None, t0=None, t1=None) -> float:
    """Time from the first crossing of ``low`` to the next crossing of ``high`` of the step.

    ``low`` and ``high`` are fractions of the step from initial to final value (10 % to 90 % by
    default); crossings are interpolated; falling steps are measured alike.
    """
    if not (0.0 <= low < high <= 1.0):
        raise ValueError("rise time needs 0 <= low < high <= 1")
    tw, xw, a, b = _step(t, x, initial_value, final_value, t0, t1)
    direction = "rising" if b > a else "falling"
    t_low = crossing_time(tw, xw, a + low * (b - a), direction)
    t_high = crossing_time(tw, xw, a + high * (b - a), direction, after=t_low)
    return t_high - t_low
