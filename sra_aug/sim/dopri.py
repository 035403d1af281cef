"""Dormand-Prince 5(4) over many scenarios at once, each with its own step size.

The explicit method of a batched sweep of a non-stiff, event-free structure (a chain of masses
with one spring constant varied): states have shape (n, B), one column per scenario, and every
step evaluates the right-hand side once per stage for all scenarios still running. Each column
keeps its own time, step size and error test (the scaled RMS norm and step-size rule of
scipy's RK45, so a column takes the steps its single run would take); columns that reach the
end leave the working arrays.

The coefficients are Dormand and Prince's (J. Comp. Appl. Math. 6, 1980), FSAL: the seventh
stage is the derivative at the step's end, the first of the next step. Output points inside a
step come from the fourth-order continuous extension of Hairer's DOPRI5 (Hairer, Norsett,
Wanner, *Solving ODEs I*, II.6), which needs no extra evaluation.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
A = [np.array(r) for r in (
    [1 / 5],
    [3 / 40, 9 / 40],
    [44 / 45, -56 / 15, 32 / 9],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
)]
#: the fifth-order weights minus the embedded fourth-order ones (over all seven stages)
E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])
#: the continuous extension's weights (DOPRI5's d1..d7)
D = np.array([-12715105075 / 11282082432, 0.0, 87487479700 / 32700410799, -10690763975 / 1880347072,
              701980252875 / 199316789632, -1453857185 / 822651844, 69997945 / 29380423])
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0

#: rhs(cols, t, x) -> derivatives (n, len(cols)) of scenarios ``cols`` (original column
#: indices) at times t (len(cols),) and states x
Rhs = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
#: record(cols, t, x): the solution of scenarios ``cols`` at output times t, one column of x (the
#: recorded rows of the states) per point
Record = Callable[[np.ndarray, np.ndarray, np.ndarray], None]


def interpolate(theta: np.ndarray, h: np.ndarray, x0: np.ndarray, x1: np.ndarray, k: np.ndarray) -> np.ndarray:
    """The continuous extension at step fractions theta (per column) from the step's start x0,
    end x1 and stages k (7, n, columns)."""
    dx = x1 - x0
    b = h * k[0] - dx
    c = dx - h * k[6] - b
    d = h * np.tensordot(D, k, axes=1)
    return x0 + theta * (dx + (1 - theta) * (b + theta * (c + (1 - theta) * d)))


class Outcome:
    """Per scenario: the time reached, steps taken (accepted and rejected), evaluations, and whether it failed
    (step size underflow, a non-finite state it cannot step around, or its step budget)."""

    def __init__(self, b: int, t0: float) -> None:
        self.t = np.full(b, float(t0))  # how far each column got
        self.steps = np.zeros(b, dtype=int)
        self.nfev = np.zeros(b, dtype=int)
        self.failed = np.zeros(b, dtype=bool)


def integrate(rhs: Rhs, x0: np.ndarray, t0: float, t1: float, grid: np.ndarray, record: Record, *, rtol: float,
              atol: float, max_step: float | None = None, max_steps: int = 100_000, rows: np.ndarray | None = None,
              stop: Callable[[Callable[[], float]], bool] | None = None) -> Outcome:
    """Integrate every column of x0 (n, B) from t0 to t1; ``record`` gets the solution (its
    ``rows``, all if None) at every point of ``grid`` (ascending, within [t0, t1]) of every column
    that reaches it. A column whose steps exceed ``max_steps``, or not done where ``stop`` (given
    a function for the share of [t0, t1] the columns got through, on average) says to stop, is
    marked failed."""
    n, B = x0.shape
    rows = np.arange(n) if rows is None else np.asarray(rows, dtype=int)
    out = Outcome(B, t0)
    cols = np.arange(B)
    x = np.array(x0, dtype=float)
    t = np.full(B, float(t0))
    f = rhs(cols, t, x)
    out.nfev += 1
    h = first_step(x, f, t1 - t0, rtol, atol, max_step)
    at_start = int(np.count_nonzero(grid <= t0))
    if at_start:
        record(np.repeat(cols, at_start), np.tile(grid[:at_start], B), np.repeat(x[rows], at_start, axis=1))
    rejected = np.zeros(B, dtype=bool)  # the column's last try was rejected: its step may not grow
    points = _Points(record, grid, rows, t1)
    k = np.empty((7, n, B))
    while cols.size:
        if stop is not None and stop(lambda: (np.sum(t - t0) + (B - cols.size) * (t1 - t0)) / (B * (t1 - t0))):
            out.failed[cols] = True
            out.t[cols] = t
            break
        m = cols.size
        hit = t + h * (1.0 + 1e-12) >= t1
        h = np.where(hit, t1 - t, h)
        flat = k.reshape(7, n * m)
        k[0] = f
        for i, a in enumerate(A, start=1):
            xi = np.dot(a, flat[:i]).reshape(n, m)
            xi *= h
            xi += x
            k[i] = rhs(cols, t + C[i] * h, xi)
        out.nfev[cols] += 6
        out.steps[cols] += 1
        # xi is the fifth-order solution: the seventh stage's argument (FSAL)
        err = np.dot(E, flat).reshape(n, m)
        scale = np.abs(x)
        np.maximum(scale, np.abs(xi), out=scale)
        scale *= rtol
        scale += atol
        err /= scale
        err = h * np.sqrt(np.einsum("ij,ij->j", err, err) / max(n, 1))
        ok = err <= 1.0  # False where not finite
        with np.errstate(divide="ignore", invalid="ignore"):
            fac = np.where(err > 0, SAFETY * err ** -0.2, MAX_FACTOR)
        fac = np.clip(np.where(np.isfinite(err), fac, MIN_FACTOR), MIN_FACTOR, MAX_FACTOR)
        fac = np.where(~ok | rejected, np.minimum(fac, 1.0), fac)
        rejected = ~ok
        points.add(cols, ok, t, h, x, xi, k)
        if ok.all():
            x, f = xi, k[6].copy()
        else:
            x, f = np.where(ok, xi, x), np.where(ok, k[6], f)
        t = np.where(ok, np.where(hit, t1, t + h), t)
        h = h * fac
        if max_step:
            h = np.minimum(h, max_step)
        tiny = h <= 1e-14 * np.maximum(1.0, np.abs(t))
        out.failed[cols[(tiny & ~ok) | (out.steps[cols] > max_steps)]] = True
        keep = ~((ok & hit) | out.failed[cols])
        if not keep.all():
            out.t[cols[~keep]] = t[~keep]
            cols, t, h, x, f, rejected = cols[keep], t[keep], h[keep], x[:, keep], f[:, keep], rejected[keep]
            k = np.empty((7, n, cols.size))
    points.flush()
    return out


class _Points:
    """The accepted steps that contain output points, kept (their recorded rows only) until
    about FLUSH_VALUES values have gathered, then interpolated and recorded in one go: the per
    step work is a few calls whatever the number of columns."""

    FLUSH_VALUES = 1 << 20

    def __init__(self, record: Record, grid: np.ndarray, rows: np.ndarray, t1: float) -> None:
        self.record, self.grid, self.rows, self.t1 = record, grid, rows, t1
        self.parts: list[tuple] = []
        self.size = 0

    def add(self, cols, ok, ta, h, xa, xb, k) -> None:
        """The grid points in (ta, ta + h] of each accepted step (all to the end at t1)."""
        tb = ta + h
        lo = np.searchsorted(self.grid, ta, side="right")
        hi = np.where(tb >= self.t1, self.grid.size, np.searchsorted(self.grid, tb, side="right"))
        counts = np.where(ok, hi - lo, 0)
        sel = np.flatnonzero(counts > 0)
        if not sel.size:
            return
        r = self.rows[:, None]
        self.parts.append((cols[sel], ta[sel], h[sel], lo[sel], counts[sel], xa[r, sel], xb[r, sel], k[:, r, sel]))
        self.size += sel.size * (9 * self.rows.size + 5)
        if self.size >= self.FLUSH_VALUES:
            self.flush()

    def flush(self) -> None:
        if not self.parts:
            return
        cols, ta, h, lo, counts, xa, xb, k = (np.concatenate(z, axis=-1) for z in zip(*self.parts))
        self.parts, self.size = [], 0
        who = np.repeat(np.arange(cols.size), counts)
        first = np.repeat(np.cumsum(counts) - counts, counts)
        gi = np.arange(who.size) - first + np.repeat(lo, counts)
        theta = np.clip((self.grid[gi] - ta[who]) / h[who], 0.0, 1.0)
        xs = interpolate(theta, h[who], xa[:, who], xb[:, who], k[:, :, who])
        order = np.argsort(cols[who], kind="stable")  # the points of each column together, in time order
        self.record(cols[who][order], self.grid[gi][order], xs[:, order])


def first_step(x, f, span: float, rtol: float, atol: float, max_step) -> np.ndarray:
    """A starting step per column from the sizes of state and derivative (as solve_ivp starts)."""
    sc = atol + rtol * np.abs(x)
    d0 = np.sqrt(np.mean((x / sc) ** 2, axis=0)) if x.shape[0] else np.zeros(x.shape[1])
    d1 = np.sqrt(np.mean((f / sc) ** 2, axis=0)) if x.shape[0] else np.zeros(x.shape[1])
    h = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / np.where(d1 > 0, d1, 1.0))
    h = np.minimum(h, span)
    return np.minimum(h, max_step) if max_step else h
