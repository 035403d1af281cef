"""The features of :mod:`sra_aug.analysis.features` on many runs at once (a batched sweep's chunk).

Each function takes the runs' time grids and a signal as (runs, samples) arrays (runs with as
many samples; their times may differ) and scalar arguments as numbers or (runs, 1) arrays, and
returns the feature per run with a mask of the runs it leaves to the single-run feature: where
that feature is undefined (the reason is the single run's to give), refuses its input (a time
grid that goes back) or gives a non-finite value. Where the mask is clear the value is the
single-run feature's to the last bit: the same IEEE operations on the same operands, row by row;
the only reductions are min and max, whose result does not depend on their order.
"""

from __future__ import annotations

import numpy as np


def _column(v, runs: int) -> np.ndarray:
    """A scalar argument as one value per run."""
    return np.broadcast_to(np.asarray(v, dtype=float), (runs, 1))[:, 0]


def _bad_grid(t: np.ndarray) -> np.ndarray:
    """Runs whose time goes back somewhere (the single feature's ValueError)."""
    return (t[:, 1:] < t[:, :-1]).any(axis=1)


def _inside(t: np.ndarray, at: np.ndarray) -> np.ndarray:
    """:func:`~sra_aug.analysis.features._inside` per run."""
    first, last = t[:, 0], t[:, -1]
    slack = 1e-9 * np.maximum(last - first, 1e-300)
    at = np.where((first - slack <= at) & (at < first), first, at)
    return np.where((last < at) & (at <= last + slack), last, at)


def _count(t: np.ndarray, at: np.ndarray, strict: bool) -> np.ndarray:
    """np.searchsorted(t_b, at_b, side="left" if strict else "right") per run of sorted times."""
    return ((t < at[:, None]) if strict else (t <= at[:, None])).sum(axis=1)


def _pick(a: np.ndarray, i: np.ndarray) -> np.ndarray:
    return a[np.arange(a.shape[0]), i]


def _at(t: np.ndarray, x: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The interpolant at ``at`` (inside each run), as value_at computes it."""
    last = t.shape[1] - 1
    i = np.clip(_count(t, at, strict=False) - 1, 0, last)
    j = np.minimum(i + 1, last)
    ti, xi, xj = _pick(t, i), _pick(x, i), _pick(x, j)
    w = (at - ti) / (_pick(t, j) - ti)
    return np.where(i >= last, x[:, -1], xi + w * (xj - xi))


def _before(t: np.ndarray, x: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The left limit at ``at``, as features._value_before computes it."""
    i = np.clip(_count(t, at, strict=True), 0, t.shape[1] - 1)
    h = np.maximum(i - 1, 0)
    th, ti, xh, xi = _pick(t, h), _pick(t, i), _pick(x, h), _pick(x, i)
    w = (at - th) / (ti - th)
    return np.where((i == 0) | (ti == at), xi, xh + w * (xi - xh))


def _finite(value: np.ndarray, bad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return value, bad | ~np.isfinite(value)


def value_at(t, x, at) -> tuple[np.ndarray, np.ndarray]:
    """features.value_at per run."""
    at = _inside(t, _column(at, t.shape[0]))
    bad = _bad_grid(t) | ~((t[:, 0] <= at) & (at <= t[:, -1]))
    return _finite(_at(t, x, at), bad)


def initial(t, x) -> tuple[np.ndarray, np.ndarray]:
    return _finite(x[:, 0].copy(), _bad_grid(t))


def final(t, x) -> tuple[np.ndarray, np.ndarray]:
    return _finite(x[:, -1].copy(), _bad_grid(t))


def _bounds(t, t0, t1):
    """features.window's ends per run: (t0, t1, first inner sample, end of the inner samples,
    mask of the runs where the window is undefined)."""
    runs = t.shape[0]
    a = t[:, 0] if t0 is None else _inside(t, _column(t0, runs))
    b = t[:, -1] if t1 is None else _inside(t, _column(t1, runs))
    bad = _bad_grid(t) | ~np.isfinite(a) | ~np.isfinite(b) | (a > b) | (a < t[:, 0]) | (b > t[:, -1])
    return a, b, _count(t, a, strict=False), _count(t, b, strict=True), bad


def window(t, x, t0=None, t1=None):
    """features.window per run: (times, values, samples per run, mask); each run's window is
    its first ``samples`` columns, the rest padding."""
    runs, size = t.shape
    a, b, lo, hi, bad = _bounds(t, t0, t1)
    inner = np.maximum(hi - lo, 0)
    k = np.arange(int(inner.max(initial=0)) + 2)
    src = np.clip(lo[:, None] + k[None, :] - 1, 0, size - 1)
    tw, xw = np.take_along_axis(t, src, axis=1), np.take_along_axis(x, src, axis=1)
    rows = np.arange(runs)
    tw[:, 0], xw[:, 0] = a, _at(t, x, a)
    tw[rows, inner + 1], xw[rows, inner + 1] = b, _before(t, x, b)
    return tw, xw, inner + 2, bad


def _valid(tw: np.ndarray, n: np.ndarray) -> np.ndarray:
    return np.arange(tw.shape[1])[None, :] < n[:, None]


def _extreme(reduce, fill, t, x, t0, t1) -> tuple[np.ndarray, np.ndarray]:
    """min or max over the window: its end values and the samples inside it, taken in place
    (the same values as the window's, whose order a min or max does not see)."""
    a, b, lo, hi, bad = _bounds(t, t0, t1)
    k = np.arange(t.shape[1])[None, :]
    inside = reduce(np.where((k >= lo[:, None]) & (k < hi[:, None]), x, fill), axis=1)
    return _finite(reduce(np.stack([_at(t, x, a), inside, _before(t, x, b)]), axis=0), bad)


def minimum(t, x, t0=None, t1=None) -> tuple[np.ndarray, np.ndarray]:
    return _extreme(np.min, np.inf, t, x, t0, t1)


def maximum(t, x, t0=None, t1=None) -> tuple[np.ndarray, np.ndarray]:
    return _extreme(np.max, -np.inf, t, x, t0, t1)


def _rising(tw, xw, n, level, hysteresis) -> tuple[np.ndarray, np.ndarray]:
    """features._rising per run: (crossing time, whether there is one)."""
    k = np.arange(tw.shape[1])[None, :]
    valid = _valid(tw, n)
    below = valid & (xw < (level - hysteresis)[:, None])
    first_below = np.argmax(below, axis=1)
    above = valid & (k >= first_below[:, None]) & (xw >= (level + hysteresis)[:, None])
    found = below.any(axis=1) & above.any(axis=1)
    fire = np.argmax(above, axis=1)
    armed = np.max(np.where(below & (k < fire[:, None]), k, -1), axis=1)
    j = np.argmax(valid & (k > armed[:, None]) & (k <= fire[:, None]) & (xw >= level[:, None]), axis=1)
    h = np.maximum(j - 1, 0)
    tj, th, xj, xh = _pick(tw, j), _pick(tw, h), _pick(xw, j), _pick(xw, h)
    dx = xj - xh
    return np.where((tj == th) | (dx == 0), tj, th + (level - xh) / dx * (tj - th)), found


def crossing_time(t, x, level, direction="rising", hysteresis=0.0, after=None) -> tuple[np.ndarray, np.ndarray]:
    """features.crossing_time per run (an unknown direction or a negative hysteresis: every run
    to the single feature, which refuses it)."""
    runs = t.shape[0]
    level, hysteresis = _column(level, runs), _column(hysteresis, runs)
    tw, xw, n, bad = window(t, x, after, None)
    bad = bad | ~np.isfinite(level) | ~np.isfinite(hysteresis) | (hysteresis < 0)
    if direction not in ("rising", "falling", "either"):
        return np.full(runs, np.nan), np.ones(runs, dtype=bool)
    if direction == "rising":
        value, found = _rising(tw, xw, n, level, hysteresis)
    elif direction == "falling":
        value, found = _rising(tw, -xw, n, -level, hysteresis)
    else:
        up, found_up = _rising(tw, xw, n, level, hysteresis)
        down, found_down = _rising(tw, -xw, n, -level, hysteresis)
        value = np.where(found_up & found_down, np.minimum(up, down), np.where(found_up, up, down))
        found = found_up | found_down
    return _finite(value, bad | ~found)
