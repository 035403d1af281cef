"""Compare two results with a tolerance tube, as the Modelica regression tools do.

Around each reference signal a tube is built: horizontally ``tol`` times the time span (so an
event located a little earlier or later does not fail), vertically ``tol`` times the signal's
range (its magnitude where it is constant). A test signal is inside when every one of its
samples lies within the tube; the deviation is how far outside, in units of that range.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sra_aug.sim.result import Result


@dataclass(frozen=True)
class SignalDeviation:
    """Worst excursion of one signal outside the tube (0 when inside), relative to its range."""

    name: str
    deviation: float
    time: float
    inside: bool
    note: str = ""


def compare(reference: Result, test: Result, tol: float = 2e-3, names: list[str] | None = None) -> list[SignalDeviation]:
    """Per signal (the reference's, or ``names``), the worst deviation, worst first."""
    names = list(names) if names else reference.names
    out = []
    for name in names:
        if name not in reference:
            out.append(SignalDeviation(name, np.inf, float("nan"), False, "missing in the reference"))
        elif name not in test:
            out.append(SignalDeviation(name, np.inf, float("nan"), False, "missing in the compared result"))
        else:
            dev, t = _tube_deviation(reference.time, reference[name], test.time, test[name], tol)
            out.append(SignalDeviation(name, dev, t, dev == 0.0))
    return sorted(out, key=lambda d: -d.deviation)


def _tube_deviation(tr, yr, tt, yt, tol: float) -> tuple[float, float]:
    tr, yr, tt, yt = (np.asarray(a, dtype=float) for a in (tr, yr, tt, yt))
    if tr.size == 0 or tt.size == 0:
        return (0.0, float("nan")) if tr.size == tt.size else (np.inf, float("nan"))
    span = float(tr[-1] - tr[0]) or 1.0
    dt = tol * span
    scale = float(np.ptp(yr)) or float(np.max(np.abs(yr))) or 1.0
    dy = tol * scale
    lo_t, hi_t = tt - dt, tt + dt
    cands = [np.interp(lo_t, tr, yr), np.interp(tt, tr, yr), np.interp(hi_t, tr, yr)]
    lower = np.minimum.reduce(cands)
    upper = np.maximum.reduce(cands)
    i0 = np.searchsorted(tr, lo_t, side="left")
    i1 = np.searchsorted(tr, hi_t, side="right")
    has = i1 > i0
    if np.any(has):
        # windowed min/max of the reference samples between the window's ends
        idx = np.flatnonzero(has)
        starts = i0[idx]
        for k, s in zip(idx, starts):
            seg = yr[s:i1[k]]
            lower[k] = min(lower[k], seg.min())
            upper[k] = max(upper[k], seg.max())
    excess = np.maximum(lower - dy - yt, yt - upper - dy)
    excess = np.where(np.isfinite(yt), excess, np.inf)
    k = int(np.argmax(excess))
    worst = float(excess[k])
    return (max(worst, 0.0) / scale, float(tt[k])) if worst > 0 else (0.0, float(tt[k]))
