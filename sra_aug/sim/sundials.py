"""CVODE (SUNDIALS, through scikit-sundae) as a single-run method: ``solver: CVODE``.

CVODE's variable-order BDF (orders 1-4: :data:`BDF_MAX_ORDER`) or Adams (orders 1-12) with a
direct linear solver chosen from the structure of the Jacobian the compiler knows (its analytic
entries, or its structural sparsity):

- the states are renumbered by reverse Cuthill-McKee (:func:`scipy.sparse.csgraph.reverse_cuthill_mckee`
  on the symmetrised pattern), which makes a chain, a ladder or a drivetrain a narrow band;
- **band** LU where that band is narrow (its storage ``(ml + mu + 1) * n`` at most
  :data:`BAND_FILL` times the pattern's nonzeros), **sparse** LU (SuperLU_MT) for a wide band of
  a large model, **dense** LU for small models (up to :data:`DENSE_LIMIT` states);
- the analytic Jacobian fills SUNDIALS' matrix where the compiler has one. For a band matrix
  scikit-sundae hands over an ``n x n`` array (allocated zero, its pages committed only where
  written) and copies the band out of it: only the pattern's entries are written there, so a
  call costs the pattern's size, not ``n**2``. Above :data:`BAND_TEMPLATE_LIMIT` states (that
  array's address space) CVODE's own band difference quotients (``ml + mu + 1`` evaluations)
  are used instead.

Calling convention: :func:`solve_ivp` takes the arguments of :func:`scipy.integrate.solve_ivp`
that :mod:`sra_aug.sim.solve` passes (terminal events with a direction) plus the output grid,
and returns an object with the fields that module reads: ``t``, ``y`` (the states at the grid
points inside the span and at its end, a located event being the end), ``sol`` (exact at those
points, which are all that the result is assembled from; linear between them),
``status`` (0 end reached, 1 a terminal event, -1 failure), ``message``, ``t_events`` and
``y_events``. CVODE interpolates the grid points from its own history (of the method's order)
without stopping there, and locates roots of the event functions itself.

A right-hand side answering NaN (a nonlinear loop out of reach) cannot ask CVODE for a shorter
step as scipy's methods do, so ``solver: auto`` does not pick CVODE for models with loops.
"""

from __future__ import annotations

import functools
import warnings

import numpy as np

from sra_aug.sim import sundae_import

#: models up to this many states get the dense LU
DENSE_LIMIT = 16
#: a band is chosen where its storage is at most this many times the Jacobian's nonzeros
BAND_FILL = 8.0
#: above this many states a band Jacobian is CVODE's own difference quotients (no n x n template:
#: 4096 states are 134 MB of address space, of which the band's pages are used)
BAND_TEMPLATE_LIMIT = 4096
#: ``solver: auto`` runs CVODE at this fraction of the tolerances: its local error test is looser
#: than scipy's at the same rtol (the vehicle at rtol 1e-4: 3.6e-2 of a signal's range from a
#: reference against LSODA's 1.1e-3; at a tenth of the tolerances 1.2e-3)
AUTO_TOL_SCALE = 0.1
#: CVODE's steps per call are unbounded in practice: sra bounds a run by its evaluations instead
MAX_STEPS = 10_000_000
#: the highest order of CVODE's BDF: order 5 is stable only within 51.8 degrees of the negative
#: real axis (order 4: 73.4), so lightly damped oscillations (a vehicle's wheel and suspension
#: modes) hold it to short steps or make it fail error tests; the vehicle study at order 4 takes
#: 0.91x the evaluations and deviates half as much from a reference (docs/decisions.md)
BDF_MAX_ORDER = 4


def pattern(st) -> tuple[np.ndarray, np.ndarray]:
    """The structural pattern of the Jacobian of structure ``st`` as (rows, cols) of its entries
    (repeats allowed): its analytic entries (the affine part and the rest's derivatives), else
    the compiler's structural sparsity, else every entry. Index arrays, not a scipy matrix: a
    warm run of an analytic model then imports no scipy.sparse (0.1-0.2 s of CPU time)."""
    n = len(st.states)
    if st.analytic_jac:
        return (np.concatenate([st.affine_rows, st.jac_rows]).astype(int),
                np.concatenate([st.affine_cols, st.jac_cols]).astype(int))
    if st.sparsity is not None:
        q = st.sparsity.tocoo()  # every stored entry is structural
        return q.row.astype(int), q.col.astype(int)
    return np.repeat(np.arange(n), n), np.tile(np.arange(n), n)


def distinct(keys: np.ndarray) -> np.ndarray:
    """The distinct values of the 1-d array ``keys`` (integers, or floats without NaN),
    ascending: what ``np.unique`` gives (the same sort, then the first of each run of equal
    values), without its import of numpy.ma (6-10 ms of a warm run)."""
    k = np.sort(keys)
    return k[np.concatenate(([True], k[1:] != k[:-1]))] if k.size else k


def canonical_csr(rows: np.ndarray, cols: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(indptr, indices) of the n x n pattern with entries at (rows, cols): each entry once, the
    columns of a row ascending (the arrays of scipy's canonical CSR of that pattern)."""
    keys = distinct(rows.astype(np.int64) * n + cols)
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(keys // max(n, 1), minlength=n), out=indptr[1:])
    return indptr, keys % max(n, 1)


_LAYOUTS: dict[str, "Layout"] = {}


def layout(st) -> "Layout":
    """The renumbering and linear solver of structure ``st`` (kept per structure hash)."""
    found = _LAYOUTS.get(st.hash)
    if found is None or found.n != len(st.states):
        if len(_LAYOUTS) >= 64:
            _LAYOUTS.clear()
        found = _LAYOUTS[st.hash] = Layout(pattern(st), len(st.states))
    return found


def available() -> bool:
    """Whether scikit-sundae can be imported."""
    try:
        sundae_import.cvode()
    except ImportError:
        return False
    return True


class Layout:
    """The renumbering and linear solver of one structure (computed once per run)."""

    def __init__(self, pattern: tuple[np.ndarray, np.ndarray], n: int) -> None:
        from sra_aug.sim.band_order import reverse_cuthill_mckee

        self.n = n
        diag = np.arange(n)
        rows, cols = (np.concatenate([np.asarray(a, dtype=int), diag]) for a in pattern)  # the diagonal: h*J - I
        keys = distinct(rows.astype(np.int64) * n + cols)
        src_rows, src_cols = keys // max(n, 1), keys % max(n, 1)
        # the symmetrised pattern's CSR arrays are the graph reverse Cuthill-McKee orders
        sym = canonical_csr(np.concatenate([src_rows, src_cols]), np.concatenate([src_cols, src_rows]), n)
        self.perm = np.asarray(reverse_cuthill_mckee(*sym), dtype=int) if n else np.zeros(0, int)
        self.pos = np.empty(n, dtype=int)  # position in CVODE's vector of the state with this index
        self.pos[self.perm] = np.arange(n)
        self._src = (src_rows.astype(int), src_cols.astype(int))  # the pattern's entries, sra's numbering
        rows, cols = self.pos[self._src[0]], self.pos[self._src[1]]
        self._dst = (rows, cols)
        self.lband = int(max(0, np.max(rows - cols))) if n else 0
        self.uband = int(max(0, np.max(cols - rows))) if n else 0
        nnz = max(keys.size, 1)
        if n <= DENSE_LIMIT:
            self.linsolver = "dense"
        elif (self.lband + self.uband + 1) * n <= BAND_FILL * nnz:
            self.linsolver = "band"
        else:
            self.linsolver = "sparse"

    @functools.cached_property
    def pattern(self):
        """The pattern in CVODE's numbering as a canonical CSC matrix (the sparse LU's)."""
        from scipy.sparse import csc_matrix

        indptr, indices = canonical_csr(self._dst[1], self._dst[0], self.n)  # CSC of A: CSR of its transpose
        return csc_matrix((np.ones(indices.size), indices, indptr), shape=(self.n, self.n))

    @functools.cached_property
    def _keys(self) -> np.ndarray:
        """CSC data slot of entry (r, c): keys c*n + r are ascending in CSC order."""
        p = self.pattern
        col_of = np.repeat(np.arange(self.n), np.diff(p.indptr))
        return col_of.astype(np.int64) * self.n + p.indices

    def describe(self) -> str:
        if self.linsolver == "band":
            return f"band LU (lower {self.lband}, upper {self.uband} after reverse Cuthill-McKee)"
        if self.linsolver == "sparse":
            return f"sparse LU (SuperLU_MT, {self.pattern.nnz} nonzeros)"
        return "dense LU"

    def options(self) -> dict:
        if self.linsolver == "band":
            return {"linsolver": "band", "lband": self.lband, "uband": self.uband}
        if self.linsolver == "sparse":
            return {"linsolver": "sparse", "sparsity": self.pattern}
        return {"linsolver": "dense"}

    def jacobian_filler(self, jac):
        """A scikit-sundae ``jacfn`` from sra's Jacobian (a matrix, or a callable of (t, x)
        returning one), renumbered; None where CVODE's own difference quotients are used.
        scikit-sundae hands the same zero-allocated array to every call and copies it into
        CVODE's matrix: a constant Jacobian (a linear model's) is written into it once, a
        varying one at the pattern's entries only (all others stay zero)."""
        if jac is None or (self.linsolver == "band" and self.n > BAND_TEMPLATE_LIMIT):
            return None
        constant = None if callable(jac) else self._entries(jac)
        iperm, pattern = self.perm, (slice(None) if self.linsolver == "sparse" else self._dst)
        filled: list = []  # the array a constant Jacobian was written into

        def fill(t, y, yp, jj):
            if constant is not None:
                if filled and filled[0] is jj:
                    return
                where, vals = constant
                filled[:] = [jj]
            else:
                x = np.empty(self.n)
                x[iperm] = y
                where, vals = self._entries(jac(t, x))
                jj[pattern] = 0.0
            jj[where] = vals
        return fill

    def _entries(self, j):
        """The Jacobian's entries in CVODE's numbering: (CSC slots or (rows, cols), values). A
        dense Jacobian (of a small model) is read at the pattern's entries, which hold all of its
        nonzeros, without a sparse conversion."""
        if isinstance(j, np.ndarray) and self.linsolver != "sparse":
            return self._dst, j[self._src]
        from scipy.sparse import coo_matrix

        c = coo_matrix(j)
        rows, cols = self.pos[c.row], self.pos[c.col]
        if self.linsolver == "sparse":
            return np.searchsorted(self._keys, cols.astype(np.int64) * self.n + rows), c.data
        return (rows, cols), c.data


class _Solution:
    """The fields of a solve_ivp result that sra_aug.sim.solve reads."""

    def __init__(self, t, y, status, message, t_events, y_events, nodes) -> None:
        self.t, self.y, self.status, self.message = t, y, status, message
        self.t_events, self.y_events = t_events, y_events
        self.sol = _Nodes(*nodes) if nodes is not None else None
        self.success = status >= 0


class _Nodes:
    """The states at CVODE's output points: exact there, linear in between."""

    def __init__(self, t: np.ndarray, y: np.ndarray) -> None:
        self.t, self.y = t, y  # y: (n, points)

    def __call__(self, t):
        tt = np.atleast_1d(np.asarray(t, dtype=float))
        at = np.minimum(np.searchsorted(self.t, tt), self.t.size - 1)
        if np.array_equal(self.t[at], tt):  # output points only (what a result is made of): their states
            run = at.size and np.all(np.diff(at) == 1)
            out = self.y[:, at[0]:at[-1] + 1] if run else self.y[:, at]  # consecutive ones: a view
        else:
            out = np.empty((self.y.shape[0], tt.size))
            for i in range(self.y.shape[0]):
                out[i] = np.interp(tt, self.t, self.y[i])
        return out if np.ndim(t) else out[:, 0]


def solve_ivp(fun, t_span, y0, *, layout: Layout, grid: np.ndarray, rtol: float, atol: float, events=None,
              jac=None, max_step: float | None = None, tol_scale: float = 1.0, rhs_into=None, events_into=None,
              lmm: str = "BDF", **_ignored) -> _Solution:
    """Integrate ``fun`` over ``t_span`` with CVODE (``lmm``: BDF, orders 1-4, or Adams, orders
    1-12; Newton's iteration on the Jacobian in ``layout``'s linear solver), at ``tol_scale``
    times the tolerances. ``rhs_into(perm)`` and ``events_into(perm)``, where
    given, make CVODE's callbacks themselves: ``f(t, y, out)`` on the renumbered states ``y``
    (``y[i]`` is state ``perm[i]``), writing ``fun``'s values, or the values of all ``events``
    (CVODE's root function asks for all at once), into ``out`` (no layer or copy in between)."""
    CVODE = sundae_import.cvode().CVODE

    t0, t1 = float(t_span[0]), float(t_span[1])
    n = layout.n
    iperm, perm = layout.perm, layout.perm
    x = np.empty(n)

    if rhs_into is not None:
        rhs = rhs_into(perm)
    else:
        def rhs(t, y, yp):
            x[iperm] = y
            yp[:] = np.asarray(fun(t, x), dtype=float)[perm]

    opts = {"method": lmm, "rtol": rtol * tol_scale, "atol": atol * tol_scale, "max_num_steps": MAX_STEPS, **layout.options()}
    if lmm == "BDF":
        opts["max_order"] = BDF_MAX_ORDER
    if max_step:
        opts["max_step"] = float(max_step)
    filler = layout.jacobian_filler(jac)
    if filler is not None:
        opts["jacfn"] = filler
    evs = list(events or [])
    if evs:
        if events_into is not None:
            eventsfn = events_into(perm)
        else:
            xe = np.empty(n)

            def eventsfn(t, y, out):
                xe[iperm] = y
                for k, ev in enumerate(evs):
                    out[k] = ev(t, xe)
        eventsfn.terminal = [True] * len(evs)
        eventsfn.direction = [int(np.sign(getattr(ev, "direction", 0.0))) for ev in evs]
        opts["eventsfn"] = eventsfn
        opts["num_events"] = len(evs)
    inside = grid[(grid > t0) & (grid < t1)]
    # more than two output times: CVODE interpolates them without stopping (normal mode)
    tspan = np.concatenate([[t0], inside if inside.size else [0.5 * (t0 + t1)], [t1]])
    y0p = np.asarray(y0, dtype=float)[perm]
    with warnings.catch_warnings():  # a sparse pattern with our jacfn: scikit-sundae's own FD is unused
        warnings.filterwarnings("ignore", "Custom sparse Jacobian approximation", UserWarning)
        solver = CVODE(rhs, **opts)
    res = solver.solve(tspan, y0p)
    ys = np.empty((n, len(res.t)))
    ys[iperm] = np.asarray(res.y, dtype=float).T
    ts = np.asarray(res.t, dtype=float)
    t_events = [np.zeros(0) for _ in evs]
    y_events = [np.zeros((0, n)) for _ in evs]
    status = 0
    if res.status == 2:  # a root of an event function (CV_ROOT_RETURN)
        status = 1
        te = float(res.t_events[-1])
        ye = np.empty(n)
        ye[iperm] = np.asarray(res.y_events[-1], dtype=float)
        for k in np.flatnonzero(np.asarray(res.i_events[-1]) != 0):
            t_events[k] = np.array([te])
            y_events[k] = ye.reshape(1, n)
    elif not res.success:
        status = -1
    return _Solution(ts, ys, status, str(res.message), t_events, y_events, (ts, ys) if len(ts) > 1 else None)
