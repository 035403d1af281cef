"""The right-hand side of a chunk of scenarios from the compiler's affine split.

The compiler splits the state derivatives into ``A(p) x + b0(p) + rest(t, x, p)``
(:func:`sra_aug.sim.build._affine_split`): ``A`` and ``b0`` are evaluated once per parameter set
by the generated ``affine`` function, ``rest`` is the generated code of the rows that are not
affine in the states (events, loops, nonlinear laws), computed from the blocks they need. Both
batched integrators (:mod:`sra_aug.sim.batch`, :mod:`sra_aug.sim.batch_explicit`) evaluate their
right-hand side this way, as the single run does (:mod:`sra_aug.sim.solve`): the entries of A
that every scenario of the chunk shares form one sparse (small models: dense) matrix applied to
all columns at once; the few that differ (those of the varied parameter) are row updates with
per-scenario values (many: one scatter product).
"""

from __future__ import annotations

import numpy as np

#: models up to this many states apply the shared part of A(p) as a dense matrix (a sparse
#: product's call costs more than the dense one's arithmetic there)
DENSE_STATES = 64
#: up to this many entries of A(p) that differ between the scenarios are applied one by one,
#: more as one sparse scatter product
FEW_ENTRIES = 16


def stack_rows(vals, n: int, shape) -> np.ndarray:
    """The generated code's list of n values (scalars or arrays) as one (n, *shape) array."""
    out = np.empty((n,) + tuple(shape))
    for i, v in enumerate(vals):  # assignment broadcasts a scalar or a row (no broadcast views made)
        out[i] = v
    return out


class AffineRhs:
    """``A(p) x + b0(p) + rest(t, x, p)`` for the B scenarios of parameters P (bound: the
    constant blocks' inverses and the hoisted slots filled, :func:`sra_aug.sim.solve.bind_parameters`)."""

    def __init__(self, st, P: np.ndarray, tb: dict) -> None:
        from scipy.sparse import csr_matrix

        self.st, self.tb = st, tb
        self.rest_rows = st.rest_rows.tolist()
        n, B = len(st.states), P.shape[1]
        self.B = B
        na = len(st.affine_rows)
        vals = st.fns["affine"](P, tb)
        #: (na, B) the entries of A(p) per scenario
        self.data = stack_rows(vals[:na], na, (B,))
        self.b0 = stack_rows(vals[na:], n, (B,))
        self.has_b0 = bool(np.any(self.b0))
        data = self.data
        same = np.all(data == data[:, :1], axis=1) if B else np.ones(na, dtype=bool)
        rows, cols = st.affine_rows, st.affine_cols
        shared = csr_matrix((data[same, 0] if B else np.zeros(0), (rows[same], cols[same])), shape=(n, n))
        self.shared = shared.toarray() if n <= DENSE_STATES else shared
        vary = np.flatnonzero(~same)
        self.vary_data, self.vary_rows, self.vary_cols = data[vary], rows[vary], cols[vary]
        self.scatter = csr_matrix((np.ones(vary.size), (rows[vary], np.arange(vary.size))), shape=(n, vary.size))

    def matrices(self) -> np.ndarray:
        """(B, n, n) A(p) of every scenario, dense (the batched Rosenbrock method's Jacobian)."""
        st, n = self.st, len(self.st.states)
        A = np.zeros((self.B, n, n))
        for k, (r, c) in enumerate(zip(st.affine_rows, st.affine_cols)):
            A[:, r, c] += self.data[k]
        return A

    def __call__(self, cols: np.ndarray, t, x: np.ndarray, p, m: np.ndarray, g: list) -> np.ndarray:
        """(n, cols.size) derivatives of scenarios ``cols`` at (t, x) with their parameters p,
        modes m and loop starts g (as the generated code takes them)."""
        every = cols.size == self.B  # then cols is arange(B): no copies
        dx = self.shared @ x
        if self.vary_cols.size > FEW_ENTRIES:
            dx += self.scatter @ ((self.vary_data if every else self.vary_data[:, cols]) * x[self.vary_cols])
        else:
            for r, c, d in zip(self.vary_rows, self.vary_cols, self.vary_data):
                dx[r] += (d if every else d[cols]) * x[c]
        if self.has_b0:
            dx += self.b0 if every else self.b0[:, cols]
        if self.rest_rows:
            # each row added in place (a scalar or a row of the batch): no stacked copy
            for r, v in zip(self.rest_rows, self.st.fns["rest"](t, x, p, self.tb, m, g)):
                dx[r] += v
        return dx

    def rest(self, t, x: np.ndarray, p, m: np.ndarray, g: list, shape) -> np.ndarray:
        """(len(rest_rows), *shape) the rest rows alone at states x of shape (n, *shape)."""
        st = self.st
        return stack_rows(st.fns["rest"](t, x, p, self.tb, m, g), st.rest_rows.size, shape)
