"""Helpers that generated code calls: branches, table lookups, linear solves, Newton steps.

All accept scalars or arrays with trailing batch dimensions (everything broadcasts).
"""

from __future__ import annotations

import numpy as np

MAXIT = 50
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


def newton_step(z, res: list, jac: list[list]):
    """One Newton step for residuals res(z) with Jacobian jac; returns (z_new, converged)."""
    n = len(res)
    r = _stack(res, n)
    j = _stack(jac, n)
    try:
        dz = np.linalg.solve(j, -r[..., None])[..., 0]
    except np.linalg.LinAlgError:  # a singular Jacobian: no step; the caller's loop reports it
        return np.asarray(z, dtype=float), False
    z = np.asarray(z, dtype=float)
    if dz.ndim > 1:  # batched residuals: a scalar start (z of shape (n,)) broadcasts over the batch
        step = np.moveaxis(dz, -1, 0)
        znew = (z.reshape(z.shape + (1,) * (step.ndim - z.ndim)) if z.ndim < step.ndim else z) + step
    else:
        znew = z + dz
    done = bool(np.all(np.abs(dz) <= NEWTON_TOL * (1.0 + np.abs(np.moveaxis(znew, 0, -1) if dz.ndim > 1 else znew))))
    if not np.all(np.isfinite(znew)):
        return znew, False
    return znew, done


def start(g: list, k: int):
    return g[k]


def store(g: list, k: int, z) -> None:
    """Keep a converged scalar solution as the next start value (not batched ones)."""
    z = np.asarray(z)
    if z.ndim == 1:
        g[k] = z.copy()


def fail(k: int, t):
    raise BlockFailure(k, t)


def namespace() -> dict:
    """The globals of generated code."""
    return {
        "_np": np, "_where": where, "_interp": interp, "_slope": slope, "_linsolve": linsolve,
        "_newton_step": newton_step, "_start": start, "_store": store, "_fail": fail,
        "_MAXIT": MAXIT, "_inf": np.inf, "_nan": np.nan,
    }
