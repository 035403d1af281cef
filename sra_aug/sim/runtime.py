"""Helpers that generated code calls: branches, table lookups, linear solves, Newton steps.

All accept scalars or arrays with trailing batch dimensions (everything broadcasts).
"""

from __future__ import annotations

import functools

import numpy as np

MAXIT = 100
#: step halvings of the line search before a short step is taken anyway
HALVINGS = 8
NEWTON_TOL = 1e-10


class BlockFailure(ArithmeticError):
    """A nonlinear block did not converge (carries the block index and the time)."""

    def __init__(self, block: int, time) -> None:
        super().__init__(block, time)
        self.block = block
        self.time = time


def where(cond, a, b):
    if isinstance(cond, (bool, np.bool_)):
        return a if cond else b
    return np.where(cond, a, b)


def interp(x, tab: np.ndarray):
    """Piecewise-linear interpolation in rows (x, y), holding the end values."""
    return np.interp(x, tab[:, 0], tab[:, 1])


def slope(x, tab: np.ndarray):
    """Slope of :func:`interp` at x (zero outside the table's range)."""
    xs, ys = tab[:, 0], tab[:, 1]
    if len(xs) < 2:
        return np.zeros_like(np.asarray(x, dtype=float))
    k = np.clip(np.searchsorted(xs, x, side="right") - 1, 0, len(xs) - 2)
    s = (ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k])
    return np.where((x < xs[0]) | (x > xs[-1]), 0.0, s)


def _stack(rows, n: int):
    """A list of n rows of broadcastable entries as an array (..., n, n) or (..., n)."""
    nd = 2 if isinstance(rows[0], list) else 1
    try:  # entries of one shape (all scalars at a single point): one conversion
        arr = np.array(rows, dtype=float)
    except (ValueError, TypeError):  # scalars mixed with batched entries: broadcast them
        arr = None
    if arr is not None:
        return arr if arr.ndim == nd else np.moveaxis(arr, tuple(range(nd)), tuple(range(-nd, 0)))
    flat = np.broadcast_arrays(*[np.asarray(v, dtype=float) for row in rows for v in
                                 (row if isinstance(row, list) else [row])])
    shape = flat[0].shape
    arr = np.stack(flat, axis=-1)
    if isinstance(rows[0], list):
        return arr.reshape(shape + (n, n))
    return arr.reshape(shape + (n,))


def linsolve(matrix: list[list], rhs0: list):
    """Solve matrix @ y + rhs0 = 0 exactly (LU), batched over trailing dimensions."""
    n = len(rhs0)
    a = _stack(matrix, n)
    b = _stack(rhs0, n)
    y = np.linalg.solve(a, -b[..., None])[..., 0]
    return [y[..., i] for i in range(n)]


def newton(fn, z0, k: int, t):
    """Solve the residuals of a nonlinear block, ``fn(z) -> (res, jac)``, from the start ``z0``.

    1. Damped Newton: a full step is taken where it lowers the residual norm (Armijo), else it is
       halved up to ``HALVINGS`` times; a trial with non-finite residuals counts as no decrease.
    2. Batched residuals (an output grid, a batch of scenarios): the entries that did not converge
       restart from the solution of their nearest converged neighbour (continuation along the
       grid: a diode at the crest of a 50 V sine from a start of 0 A has exp(1250) in its
       residual, its neighbour's solution is a step away), for as long as that gains entries.
    3. Entries still failing are a :class:`BlockFailure` of block ``k`` at time ``t``.

    Returns z with shape (n,) or (n, *batch)."""
    z = np.asarray(z0, dtype=float)
    r, j = _evaluate(fn, z)
    batch = r.shape[:-1]
    n = r.shape[-1]
    if batch and z.shape[1:] != batch:
        # one start for the batch, or one per scenario (n, B) against residuals over (times, B)
        z = np.broadcast_to(z.reshape((n,) + (1,) * (len(batch) - z.ndim + 1) + z.shape[1:]), (n,) + batch)
    zf = np.array(z, dtype=float).reshape(n, -1)
    zf, ok = _damped(fn, zf, batch, r.reshape(-1, n), j.reshape(-1, n, n))
    while not ok.all() and ok.any():
        idx = np.arange(ok.size)
        good = idx[ok]
        # the nearest converged entry in the flattened batch order
        pos = np.clip(np.searchsorted(good, idx), 1, max(1, good.size - 1)) if good.size > 1 else np.zeros_like(idx)
        left, right = good[np.maximum(pos - 1, 0)], good[np.minimum(pos, good.size - 1)]
        near = np.where(np.abs(idx - left) <= np.abs(right - idx), left, right)
        trial = np.where(ok, zf, zf[:, near])
        r2, j2 = _evaluate(fn, trial.reshape((n,) + batch))
        z2, ok2 = _damped(fn, trial, batch, r2.reshape(-1, n), j2.reshape(-1, n, n))
        if ok2.sum() <= ok.sum():
            break
        zf, ok = z2, ok2
    if not ok.all():
        raise BlockFailure(k, t)
    return zf.reshape((n,) + batch) if batch else zf[:, 0]


def _evaluate(fn, z):
    """Residuals (..., n) and Jacobian (..., n, n) of fn at z, broadcast to one batch shape."""
    res, jac = fn(z)
    n = len(res)
    r = _stack(res, n)
    j = _stack(jac, n)
    shape = np.broadcast_shapes(r.shape[:-1], j.shape[:-2])
    return np.broadcast_to(r, shape + (n,)), np.broadcast_to(j, shape + (n, n))


def _norm(r):
    """Residual norms per batch entry (rows of r); a non-finite residual has infinite norm."""
    out = np.sqrt(np.sum(r * r, axis=-1))
    return np.where(np.isfinite(out), out, np.inf)


def _damped(fn, zf, batch, r, j):
    """Damped Newton on the flattened batch zf (n, N); returns (z, converged per entry).

    An entry has converged when its full Newton step is below NEWTON_TOL relative to z."""
    n, count = zf.shape
    zf, r, j = zf.copy(), np.array(r), np.array(j)
    ok = np.zeros(count, dtype=bool)
    norm = _norm(r)
    for _ in range(MAXIT):
        live = ~ok & np.isfinite(norm)
        if not live.any():
            break
        dz, regular = _steps(j, r, live)
        tiny = live & (regular | (norm == 0.0)) & np.all(np.abs(dz) <= NEWTON_TOL * (1.0 + np.abs(zf)), axis=0)
        zf[:, tiny] += dz[:, tiny]
        ok |= tiny
        pending = live & ~tiny
        lam = np.ones(count)
        for h in range(HALVINGS + 1):
            if not pending.any():
                break
            trial = zf + lam * dz
            rt, jt = _evaluate(fn, trial.reshape((n,) + batch) if batch else trial[:, 0])
            rt, jt = rt.reshape(count, n), jt.reshape(count, n, n)
            nt = _norm(rt)
            # sufficient decrease, or after the last halving any finite point (a short step)
            take = pending & ((nt <= (1.0 - 1e-4 * lam) * norm) | ((h == HALVINGS) & np.isfinite(nt)))
            zf[:, take] = trial[:, take]
            r[take], j[take], norm[take] = rt[take], jt[take], nt[take]
            pending &= ~take
            lam = np.where(pending, 0.5 * lam, lam)
        norm[pending] = np.inf  # no finite trial along the step: the entry is stuck
    return zf, ok


def _steps(j, r, live):
    """Newton steps -J^-1 r per entry (n, N) and which entries' Jacobian is regular; a singular
    one gets the least-squares step (a zero step there is no convergence)."""
    count, n = r.shape
    dz = np.zeros((count, n))
    regular = np.ones(count, dtype=bool)
    try:
        dz[live] = np.linalg.solve(j[live], -r[live][..., None])[..., 0]
    except np.linalg.LinAlgError:
        for i in np.flatnonzero(live):
            step, _, rank, _ = np.linalg.lstsq(j[i], -r[i], rcond=None)
            dz[i], regular[i] = step, rank == n
    bad = ~np.all(np.isfinite(dz), axis=1)
    dz[bad], regular[bad] = 0.0, False
    return dz.T, regular


def start(g: list, k: int):
    return g[k]


def store(g: list, k: int, z) -> None:
    """Keep a converged scalar solution as the next start value (not batched ones); ``z`` an
    array, or a list of the block's values (scalars at a single point)."""
    if isinstance(z, list):
        if not all(np.ndim(v) == 0 for v in z):
            return
        z = np.array(z, dtype=float)
    z = np.asarray(z)
    if z.ndim == 1:
        g[k] = z.copy()


def values(n: int, p):
    """Room for the n values of a function of the parameters p (with p's trailing batch
    dimensions), which :mod:`sra_aug.sim.shapes` fills a shape at a time."""
    return np.empty((n,) + np.shape(p)[1:])


def positions_text(idx: list[int]) -> str:
    """Indices (below 2^32) as the text :func:`positions` reads: 8 hexadecimal digits each (the
    big-endian bytes of each, in hexadecimal: what ``f"{i:08x}"`` writes, made in one step)."""
    return np.asarray(idx, dtype=">u4").tobytes().hex()


@functools.lru_cache(maxsize=4096)
def positions(text: str) -> np.ndarray:
    """The indices of :func:`positions_text` (a constant of generated code, read once)."""
    out = np.frombuffer(bytes.fromhex(text), dtype=">u4").astype(np.intp)
    out.flags.writeable = False
    return out


def namespace() -> dict:
    """The globals of generated code."""
    return {
        "_np": np, "_where": where, "_interp": interp, "_slope": slope, "_linsolve": linsolve,
        "_newton": newton, "_start": start, "_store": store, "_BlockFailure": BlockFailure,
        "_values": values, "_ix": positions,
        "_inf": np.inf, "_nan": np.nan,
    }
