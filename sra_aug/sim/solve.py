"""Integration of a compiled model: solve_ivp between events, modes held in between.

Relations of time and parameters only are time events: the integration is split exactly at
their times. Other relations are zero-crossing functions: at a crossing the integration stops
(terminal event), the relation's mode flips, the other modes are made consistent (event
iteration) and integration restarts; the algebraic part is re-solved from the states by the
generated code. ``solve_ivp`` reports failure through ``status``; it is checked on every call.
The method of ``solver: auto`` is chosen at the start (:mod:`sra_aug.sim.stiffness`); where the
choice fails (an explicit segment past its evaluation budget, LSODA giving up) the run goes on
with BDF from the segment's start.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from sra_aug.errors import InputError, SimulationError
from sra_aug.gcpause import paused_gc
from sra_aug.sim import continuation, homotopy, scalar, stiffness, sundials
from sra_aug.sim.events import EventIteration
from sra_aug.sim.result import Result
from sra_aug.sim.runtime import BlockFailure

_IMPLICIT = ("BDF", "Radau", "LSODA", "CVODE")
MAX_EVENTS = 10_000
#: an automatically chosen LSODA run of a model with state relations takes at least this many steps
LSODA_STEPS = 50
#: a run that needs more evaluations than this is stopped with a SimulationError instead of hanging
#: (a horizon of 1e30 s for dynamics on a 1 s scale: scipy's BDF then crawls)
MAX_EVALUATIONS = 200_000
_TINY = 1e-300
DEFAULT_POINTS = 501

@dataclass
class Settings:
    t_start: float
    t_end: float
    method: str
    rtol: float
    atol: float
    max_step: float | None
    interval: float | None
    init: str


def bind_parameters(st, p: np.ndarray, tb: dict) -> tuple[np.ndarray, np.ndarray]:
    """(p with the inverses of the constant linear blocks' matrices appended row-major and then
    the parameter-only subexpressions (codegen.Hoist), which block is singular): the generated
    code applies the inverses instead of solving these blocks at every evaluation and reads the
    subexpressions instead of computing them. ``p`` is (n_params,) or (n_params, B) for B scenarios, each with its
    own inverses; ``singular`` is (n_blocks,) or (n_blocks, B), a singular matrix's inverse NaN."""
    batch = p.shape[1:]
    parts = [p]
    singular = np.zeros((len(st.linear_sizes),) + batch, dtype=bool)
    vals = st.fns["linear_matrices"](p, tb)
    k = 0
    for i, n in enumerate(st.linear_sizes):
        a = np.stack([np.broadcast_to(np.asarray(v, dtype=float), batch) for v in vals[k:k + n * n]], axis=-1)
        k += n * n
        inv, singular[i] = _inverses(a.reshape(batch + (n, n)))
        parts.append(np.moveaxis(inv.reshape(batch + (n * n,)), -1, 0))
    bound = np.concatenate(parts, axis=0)
    with np.errstate(all="ignore"):  # a value that is not finite is met (and reported) where it is used
        if not batch:  # one run: on floats
            return np.concatenate([bound, scalar.of_parameters(st, "hoisted", bound, tb)]), singular
        pre = st.fns["hoisted"](bound, tb)
    if len(pre) == 0:
        return bound, singular
    try:  # every value a number (one run) or of the batch's shape
        values = np.array(pre, dtype=float)
    except ValueError:  # numbers and arrays mixed: each broadcast to the batch
        values = None
    if values is None or values.shape != (len(pre),) + batch:
        values = np.stack([np.broadcast_to(np.asarray(v, dtype=float), batch) for v in pre], axis=0)
    return np.concatenate([bound, values], axis=0), singular


def _inverses(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Inverses of the matrices a (..., n, n) and which are singular (their inverse NaN): one
    stacked call, matrix by matrix only where LAPACK finds a singular one among them."""
    try:
        return np.linalg.inv(a), np.zeros(a.shape[:-2], dtype=bool)
    except np.linalg.LinAlgError:
        inv = np.full(a.shape, np.nan)
        bad = np.zeros(a.shape[:-2], dtype=bool)
        for idx in np.ndindex(a.shape[:-2]):
            try:
                inv[idx] = np.linalg.inv(a[idx])
            except np.linalg.LinAlgError:
                bad[idx] = True
        return inv, bad


class _Run:
    """One simulation of a structure with one parameter vector."""

    def __init__(self, st, p: np.ndarray, tb: dict) -> None:
        p, singular = bind_parameters(st, p, tb)
        if singular.any():
            k = int(np.flatnonzero(singular)[0])
            raise SimulationError("the matrix of a linear algebraic loop is singular with these parameter values "
                                  f"(it depends on parameters only); unknowns and equations: {st.linear_info[k]}")
        self.st, self.p, self.tb = st, p, tb
        self.fast = scalar.bind(st, ("rest", "jac_rest", "crossings"), p, tb)  # on floats (sim.scalar)
        self.n = len(st.states)
        flat_g = scalar.of_parameters(st, "guesses", p, tb)
        self.g, k = [], 0
        for row in st.newton_start_params:
            self.g.append(flat_g[k:k + len(row)].copy())
            k += len(row)
        vals = scalar.of_parameters(st, "affine", p, tb)
        na = len(st.affine_rows)
        self.b0 = vals[na:].reshape(self.n)  # one offset per state row
        data = vals[:na]
        self.sparse = self.n > 64
        if self.sparse:
            from scipy.sparse import csr_matrix

            self.A = csr_matrix((data, (st.affine_rows, st.affine_cols)), shape=(self.n, self.n))
        else:  # repeated entries summed in their order, as a CSR matrix's toarray sums them
            self.A = np.zeros((self.n, self.n))
            np.add.at(self.A, (st.affine_rows, st.affine_cols), data)
        self.m = np.zeros(len(st.relations), dtype=bool)
        self.iteration = EventIteration(st.state_relations, [st.rel_ops[k] for k in st.state_relations])
        self.nfev = 0
        self.budget = None  # evaluations after which an explicit segment is redone implicitly
        self.last_t = None
        self._cross_key = self._jac_key = None
        self.block_failure: BlockFailure | None = None
        self.g_start = [g.copy() for g in self.g]  # the loops' solutions at the start (after priming)

    def _count(self, t, x, perm: np.ndarray | None = None) -> None:
        """Count one evaluation at (t, x): past MAX_EVALUATIONS, or an explicit segment's budget, it raises.
        ``perm``: x is renumbered (``x[i]`` is state ``perm[i]``); the states are put back in
        sra's order only where it raises."""
        self.last_t = t
        self.nfev += 1
        if self.nfev > MAX_EVALUATIONS or (self.budget is not None and self.nfev > self.budget):
            if perm is not None:
                x0 = np.empty(self.n)
                x0[perm] = x
                x = x0
            if self.nfev > MAX_EVALUATIONS:
                raise _Failed(t, x, f"more than {MAX_EVALUATIONS} right-hand-side evaluations: the horizon is too "
                                    f"long for the model's time scales, or the model too stiff", described=True)
            raise _Stiff(t)

    def rhs(self, t, x):
        self._count(t, x)
        dx = self.A @ x + self.b0
        if self.st.rest_rows.size:
            try:
                rest = self.fast["rest"](t, x, self.m, self.g)
            except BlockFailure as err:
                # a trial point of the integrator where a loop has no solution near the last one
                # (a step too long): NaN derivatives make the solver reject the step and retry
                # shorter; a failure that persists is reported as this loop's
                self.block_failure = err
                return np.full(self.n, np.nan)
            dx[self.st.rest_rows] += np.asarray(rest, dtype=float)
        return dx

    def rhs_into(self, perm: np.ndarray):
        """:meth:`rhs` as ``f(t, y, out)`` on states renumbered by ``perm`` (``y[i]`` is state
        ``perm[i]``), writing into ``out``: CVODE's callback in one layer, with its buffers made
        once. The same operations as :meth:`rhs` in the same order, so the same values to the bit
        (``A.dot`` into a buffer is the product that ``@`` computes). A sparse ``A`` is renumbered
        once (:func:`_renumbered`: its rows and columns in ``y``'s order, each row's entries in
        their order, so every sum is the same) and applied to ``y`` itself: the states are put
        back in sra's order only for the rest of the right-hand side."""
        n, rows = self.n, self.st.rest_rows
        x, r = np.empty(n), np.empty(rows.size)
        # the modes are held while CVODE integrates a segment (this is made at its start)
        count = self._count
        rest = self.fast["rest"].held(self.m, self.g) if rows.size else None

        def failed(err: BlockFailure, into: np.ndarray) -> None:
            """A loop without a solution: NaN derivatives (as in :meth:`rhs`: CVODE retries shorter)."""
            self.block_failure = err
            into[:] = np.nan

        if self.sparse:
            pos = np.empty(n, dtype=int)
            pos[perm] = np.arange(n)
            a, b0, out_rows = _renumbered(self.A, perm, pos), self.b0[perm], pos[rows]

            def f(t, y, out):
                count(t, y, perm)
                np.add(a @ y, b0, out=out)
                if rest is not None:
                    x[perm] = y
                    try:
                        rest(t, x, r)
                    except BlockFailure as err:
                        failed(err, out)
                        return
                    out[out_rows] += r
            return f
        A, b0, dx = self.A, self.b0, np.empty(n)

        def f(t, y, out):
            x[perm] = y
            count(t, x)
            A.dot(x, out=dx)
            np.add(dx, b0, out=dx)
            if rest is not None:
                try:
                    rest(t, x, r)
                except BlockFailure as err:
                    failed(err, out)
                    return
                dx[rows] += r
            out[:] = dx[perm]
        return f

    def jac(self):
        st = self.st
        if st.analytic_jac and not st.jac_rows.size:
            return self.A
        if not st.analytic_jac:
            return None
        if not self.sparse:  # a small model: the entries added into a copy of the dense A
            def dense(t, x):
                out = self.A.copy()
                np.add.at(out, (st.jac_rows, st.jac_cols), self._jac_rest(t, x))
                return out
            return dense
        from scipy.sparse import csr_matrix

        def jac(t, x):
            vals = self._jac_rest(t, x)
            return self.A + csr_matrix((vals, (st.jac_rows, st.jac_cols)), shape=(self.n, self.n))
        return jac

    def _jac_rest(self, t, x) -> np.ndarray:
        """The rest's Jacobian entries at (t, x) in the current modes, the last point's kept: the
        start's stiffness probe, the segment's finiteness check and CVODE's first Jacobian ask
        for the same one (the vehicle's: 0.3 ms each)."""
        key = (t, x.tobytes(), self.m.tobytes(), tuple(g.tobytes() for g in self.g))
        if key != self._jac_key:
            self._jac_key, self._jac_val = key, self.fast["jac_rest"](t, x, self.m, self.g)
        return self._jac_val

    def dense_jac(self):
        """The Jacobian as a callable returning a dense array (LSODA accepts nothing else)."""
        jac = self.jac()
        if jac is None:
            return None
        if callable(jac):
            return lambda t, x: _dense(jac(t, x))
        a = _dense(jac)
        return lambda t, x: a

    def crossings(self, t, x):
        key = (t, x.tobytes())
        if key != self._cross_key:
            self._cross_val = self.fast["crossings"](t, x, self.m, self.g)
            self._cross_key = key
        return self._cross_val

    def crossing_values(self, t, x) -> np.ndarray:
        """The state relations' crossing functions at (t, x) in the current modes (not cached)."""
        self._cross_key = None
        return self.crossings(t, x).copy() if self.st.state_relations else np.zeros(0)

    def wanted(self, g: np.ndarray) -> np.ndarray:
        """The modes the state relations want where their crossing functions are g (in the
        current modes: a latch's g depends on its own mode, and a latch that is true stays so at g = 0)."""
        held = self.m[self.iteration.rows]
        return self.iteration.wanted(np.asarray(g, dtype=float).reshape(-1, 1), held.reshape(-1, 1))[:, 0]

    def wrong_side(self, g: np.ndarray) -> np.ndarray:
        """g where it is not on its mode's side (else 0). At the start of a segment a crossing
        function can sit a rounding error past its threshold (the relation that fired is located
        on either side of its root): a band of twice that size around the threshold then counts
        as the mode's side, so the next crossing is found (a sign change from the start would
        never come) and no interpolation noise at the start is taken for one."""
        if not g.size:
            return np.zeros(0)
        return np.where(self.wanted(g) != self.m[self.iteration.rows], g, 0.0)

    def settle_modes(self, t, x, skip=(), before: np.ndarray | None = None, recheck=frozenset()) -> None:
        """The event iteration (:class:`~sra_aug.sim.events.EventIteration`, one scenario) at (t, x):
        ``skip`` the relations that fired, ``before`` the crossing values before they were
        switched, ``recheck`` relations re-decided even if their crossing value did not move."""
        it = self.iteration
        rows = list(it.rows)
        masks = [np.array([k in ks for k in rows], dtype=bool).reshape(-1, 1) for ks in (skip, recheck)]
        failed = it.settle(self.m.reshape(-1, 1), lambda cols: self.crossing_values(t, x).reshape(-1, 1),
                           skip=masks[0], before=None if before is None else np.reshape(before, (-1, 1)),
                           recheck=masks[1])
        if failed[0]:
            raise SimulationError(f"event iteration does not settle at t = {t:g} (relations keep switching)")


def simulate_structure(st, p: np.ndarray, tb: dict, s: Settings, outputs: list[str] | None = None) -> Result:
    """Integrate from t_start to t_end; on failure raise SimulationError with the partial result.

    Where ``solver: auto`` picked LSODA or CVODE and the run fails, the run is integrated again by BDF: the
    right-hand side answers a trial state beyond a nonlinear loop's reach with NaN derivatives,
    which scipy's own methods reject as a step (they retry a shorter one) but LSODA's error test
    lets through, so a loop that BDF follows can fail under LSODA.

    The cyclic garbage collector is paused for the run (:func:`sra_aug.gcpause.paused_gc`): the
    integration allocates small arrays at every callback, which start collections that traverse
    every object the process holds, and a compiled large model holds many (the 1000-mass chain:
    830,000; a full pass tens of ms at a random point of a run)."""
    with paused_gc():
        try:
            return _simulate(st, p, tb, s, outputs)
        except SimulationError as err:
            chosen = err.partial.solver if err.partial is not None else {}
            if chosen.get("requested") != "auto" or chosen.get("method") not in ("LSODA", "CVODE"):
                raise
            return _simulate(st, p, tb, s, outputs, fallback=f"{chosen['method']} failed ({err}); BDF")


def _simulate(st, p: np.ndarray, tb: dict, s: Settings, outputs: list[str] | None,
              fallback: str | None = None) -> Result:
    """One integration (``fallback``: why an automatic choice is BDF after a failed run)."""
    f = st.fns
    t0, t1 = s.t_start, s.t_end
    with np.errstate(all="ignore"):  # non-finite values are reported where a segment starts
        run = _Run(st, p, tb)
        x = np.array(f["initial"](p, tb), dtype=float).reshape(run.n)
        tcoef = f["time_events"](p, tb)
    time_events: dict[float, list[int]] = {}
    for j, k in enumerate(st.time_relations):
        a, b = float(tcoef[2 * j]), float(tcoef[2 * j + 1])
        g0 = a * t0 + b
        run.m[k] = g0 > 0 if st.rel_ops[k] == ">" else g0 >= 0
        if a != 0.0:
            te = -b / a
            if t0 < te < t1:
                time_events.setdefault(te, []).append((k, a > 0))
    events: list[tuple[float, str]] = []
    segments: list[tuple[float, float, object, np.ndarray, np.ndarray, np.ndarray]] = []
    choice = None
    with np.errstate(all="ignore"):
        try:
            x, choice = _start(run, x, s, p, tb, fallback)
            _halts_at_start(run, t0, x)
            method = choice.method
            jac, extra = _options(run, method, s, chosen=choice.requested == "auto", lmm=choice.lmm)
            t = t0
            stops = sorted(time_events)
            while t < t1:
                t_stop = next((te for te in stops if te > t), t1)
                if run.n == 0:
                    t_end_seg, fired = _algebraic_crossing(run, t, t_stop, s)
                    segments.append((t, t_end_seg, None, run.m.copy(), x, x))
                    status, x_end = (1 if fired else 0), x
                    if fired:
                        sol = _Located(t_end_seg, fired, run.n, len(st.state_relations))
                else:
                    seg_events = _SegmentEvents(run, t, x)
                    evs = seg_events.functions()
                    if method == "CVODE":
                        extra.update(events_into=seg_events.values_into, rhs_into=run.rhs_into)
                    _check_finite(run, t, x, jac)
                    sol = None
                    while sol is None:
                        # an automatic explicit or CVODE Adams segment may crawl: stiff after all
                        budgeted = choice.requested == "auto" and (method not in _IMPLICIT or choice.lmm == "Adams")
                        run.budget = run.nfev + stiffness.explicit_budget(choice, t_stop - t) if budgeted else None
                        try:
                            with warnings.catch_warnings():
                                if choice.requested == "auto":  # a failure falls back to BDF below
                                    warnings.simplefilter("ignore", UserWarning)
                                sol = _integrator(method)(run.rhs, (t, t_stop), x, method=method, rtol=s.rtol,
                                                          atol=s.atol, dense_output=True, events=evs or None,
                                                          **extra)
                        except ValueError as err:  # scipy's LU refuses a Jacobian with infs or NaNs
                            raise _Failed(t, x, f"the solver met non-finite values ({err})") from None
                        except _Stiff as err:  # the explicit method (or Adams) crawls: stiff after all
                            if method == "CVODE":  # CVODE goes on with BDF
                                choice.reason += (f"; stiff at t = {err.t:.6g} (an Adams segment ran past its "
                                                  f"evaluation budget): BDF from t = {t:.6g} on")
                                choice.lmm = "BDF"
                                jac, extra = _options(run, method, s, chosen=True)
                                extra.update(events_into=seg_events.values_into, rhs_into=run.rhs_into)
                                continue
                            why = f"stiff at t = {err.t:.6g} (an explicit segment ran past its evaluation budget)"
                            method, (jac, extra) = _fall_back(choice, why, t), _options(run, "BDF", s)
                            continue
                        if sol.status == -1 and choice.requested == "auto" and method != "BDF":
                            why = f"{method} failed at t = {sol.t[-1]:.6g} ({sol.message})"
                            method, (jac, extra) = _fall_back(choice, why, t), _options(run, "BDF", s)
                            sol, run.block_failure = None, None
                    run.budget = None
                    # LSODA integrates on through a blow-up, into NaN (one sum finds a value that is
                    # not finite: the 1000-mass chain's million states 0.4 ms against 1.2 ms)
                    bad = ~np.all(np.isfinite(sol.y), axis=0) if not np.isfinite(np.sum(sol.y)) else None
                    if sol.status != -1 and bad is not None and bad.any():
                        k = max(int(np.argmax(bad)) - 1, 0)
                        if k > 0:
                            segments.append((t, sol.t[k], sol.sol, run.m.copy(), x, sol.y[:, k]))
                        raise _Failed(sol.t[k], sol.y[:, k], "the states became infinite or NaN")
                    if sol.status == -1:
                        if sol.sol is not None and sol.t[-1] > t:
                            segments.append((t, sol.t[-1], sol.sol, run.m.copy(), x, sol.y[:, -1]))
                        if run.block_failure is not None:
                            raise run.block_failure
                        raise _Failed(sol.t[-1], sol.y[:, -1], sol.message)
                    segments.append((t, sol.t[-1], sol.sol, run.m.copy(), x, sol.y[:, -1]))
                    status, t_end_seg, x_end = sol.status, sol.t[-1], sol.y[:, -1]
                if status == 1:
                    fired = [j for j, te in enumerate(sol.t_events) if len(te)]
                    x = sol.y_events[fired[0]][0]
                    t = float(sol.t_events[fired[0]][0])
                    before = run.crossing_values(t, x)
                    # relations that crossed in the same last step as the one that stopped it
                    prev = run.crossing_values(sol.t[-2], sol.y[:, -2]) if len(sol.t) > 1 else before
                    held = run.m[st.state_relations]
                    crossed = {k for k, was, now in zip(st.state_relations, run.wanted(prev) == held,
                                                        run.wanted(before) != held) if was and now}
                    flipped, m_before = set(), run.m.copy()
                    for j in fired:
                        k = st.state_relations[j]
                        run.m[k] = not run.m[k]
                        flipped.add(k)
                        events.append((float(t_end_seg), f"{st.relations[k]} became {bool(run.m[k])}"))
                    x = _settle_with_actions(run, t, x, m_before, events, skip=flipped, before=before, recheck=crossed)
                else:
                    t, x = t_stop, x_end
                    before, m_before = run.crossing_values(t, x), run.m.copy()
                    for k, rising in time_events.get(t_stop, []):
                        run.m[k] = rising
                        events.append((float(t), f"{st.relations[k]} became {rising}"))
                    if t_stop in time_events:
                        x = _settle_with_actions(run, t, x, m_before, events, before=before)
                if len(events) > MAX_EVENTS:
                    raise SimulationError(f"more than {MAX_EVENTS} events by t = {t:g}: the model chatters "
                                          f"({events[-1][1]})")
            return _result(run, segments, s, outputs, events, "ok", "", choice)
        except _Failed as err:
            partial = _result(run, segments, s, outputs, events, "failed", err.describe(run), choice)
            raise SimulationError(partial.message, partial=partial, time=err.t) from None
        except BlockFailure as err:
            info = st.newton_info[err.block]
            when = np.min(err.time) if np.size(err.time) else t0
            msg = (f"solver failed at t = {float(when):.6g}: "
                   f"a nonlinear algebraic loop does not converge; unknowns and equations: {info}")
            try:
                partial = _result(run, segments, s, outputs, events, "failed", msg, choice)
            except BlockFailure:
                partial = None
            raise SimulationError(msg, partial=partial, time=run.last_t) from None
        except (ArithmeticError, np.linalg.LinAlgError) as err:
            msg = (f"solver failed at t = {float(run.last_t if run.last_t is not None else t0):.6g}: "
                   f"the equations cannot be evaluated ({err}): a coefficient that an equation was "
                   "solved with, or the matrix of a linear algebraic loop, became zero")
            try:
                partial = _result(run, segments, s, outputs, events, "failed", msg, choice)
            except (ArithmeticError, np.linalg.LinAlgError):
                partial = None
            raise SimulationError(msg, partial=partial, time=run.last_t) from None


class _SegmentEvents:
    """The state relations' crossing functions of one segment (the modes held) as solver events.

    Exactly zero (or inside the band of a relation that started past its threshold) counts as
    the side of the current mode: a relation resting on its threshold (a constant zero) is not a
    crossing. At the segment's start the mode's side is taken as given: the solver evaluates
    there at its state and at its interpolant, which may differ in the last bit. ``values`` gives
    all of them in one call (``values_into`` the same as CVODE's root function); ``functions``
    one terminal event each, with the direction away from the mode's side, for scipy's solve_ivp."""

    def __init__(self, run: _Run, t: float, x: np.ndarray) -> None:
        self.run, self.t_seg = run, t
        band = 2.0 * np.abs(run.wrong_side(run.crossing_values(t, x)))
        held = run.m[run.st.state_relations]
        self.side = np.where(held, _TINY, -_TINY)
        self.direction = np.where(held, -1.0, 1.0)
        # (on floats: twelve relations of the vehicle take 2 us here, 14 us in numpy's small-array calls)
        self._rows = list(zip(band.tolist(), self.side.tolist()))
        self._key, self._val = None, None

    def values(self, tt, xx) -> list[float]:
        if tt == self.t_seg:
            return self.side.tolist()
        run = self.run  # each point asked once: no cache (run.crossings) in between
        v = run.fast["crossings"](tt, xx, run.m, run.g).tolist()
        return [side if (g == 0.0 or abs(g) <= band) else g for g, (band, side) in zip(v, self._rows)]

    def values_into(self, perm: np.ndarray):
        """:meth:`values` as ``f(t, y, out)`` on states renumbered by ``perm`` (``y[i]`` is state
        ``perm[i]``), writing into ``out``: CVODE's root function in one layer (the same values)."""
        run, t_seg, side = self.run, self.t_seg, self.side
        x, cross = np.empty(run.n), run.fast["crossings"].held(run.m, run.g)  # the segment's modes
        # the relations with a band (started past their threshold): |g| <= band is the mode's side
        banded = [(j, band, s) for j, (band, s) in enumerate(self._rows) if band > 0.0]

        def f(tt, y, out):
            if tt == t_seg:
                out[:] = side
                return
            x[perm] = y
            v = cross(tt, x, out)  # written into out, and returned (a list on floats)
            for j, band, s in banded:
                if abs(v[j]) <= band:
                    out[j] = s
            if 0.0 in v:  # exactly on the threshold: the mode's side (seldom)
                np.copyto(out, side, where=out == 0.0)
        return f

    def _value(self, tt, xx, j: int) -> float:
        key = (tt, xx.tobytes())
        if key != self._key:
            self._val, self._key = self.values(tt, xx), key
        return float(self._val[j])

    def functions(self) -> list:
        evs = []
        for j in range(len(self.side)):
            def ev(tt, xx, j=j):
                return self._value(tt, xx, j)
            ev.terminal = True
            ev.direction = float(self.direction[j])
            evs.append(ev)
        return evs


def _reinit(run: _Run, t: float, x: np.ndarray, m_before: np.ndarray, events: list, done: set) -> np.ndarray:
    """The states after the event actions (expr.reinit) whose relation is true now and was not
    before the event (and that have not acted yet, ``done``), computed from the states before
    them, as Modelica's reinit. The caller makes the modes consistent with the new states."""
    st = run.st
    fire = [j for j, k in enumerate(st.reinit_relations) if run.m[k] and not m_before[k] and j not in done]
    if not fire:
        return x
    vals = st.fns["reinits"](t, x, run.p, run.tb, run.m, run.g)
    x = x.copy()
    for j in fire:
        i = st.reinit_states[j]
        if i < 0:  # a halt (expr.halt)
            _halt(st, j, t, x, vals[j])
            done.add(j)
            continue
        x[i] = float(np.asarray(vals[j], dtype=float))
        done.add(j)
        events.append((float(t), f"reinit {st.states[i]} = {x[i]:.6g}"))
    return x


def _halt(st, j: int, t: float, x: np.ndarray, guard) -> None:
    """Stop the run at t where the halt j's guard holds."""
    if float(np.asarray(guard, dtype=float)) > 0.0:
        raise _Failed(t, x, st.reinit_messages[j], described=True)


def _halts_at_start(run: _Run, t0: float, x: np.ndarray) -> None:
    """The halts whose relation holds at the start (an event action needs no event there)."""
    st = run.st
    halts = [j for j, i in enumerate(st.reinit_states) if i < 0 and run.m[st.reinit_relations[j]]]
    if halts:
        vals = st.fns["reinits"](t0, x, run.p, run.tb, run.m, run.g)
        for j in halts:
            _halt(st, j, t0, x, vals[j])


def _settle_with_actions(run: _Run, t: float, x: np.ndarray, m_before: np.ndarray, events: list, **settle):
    """Event iteration with event actions: the reinits of the relations that turned true act
    first (a hard stop's impact sets the speed to zero before the friction modes are decided),
    then the modes settle; a reinit whose relation turned true while settling acts then, and the
    modes settle again (relations whose crossing function kept its value keep their mode). A
    relation whose crossing function the actions moved is decided again even if it fired: a
    periodic table's sawtooth, put back by its period where it reached it, is below it again."""
    done: set = set()
    g_before = run.crossing_values(t, x)
    x_new = _reinit(run, t, x, m_before, events, done)
    if x_new is not x:
        moved = {k for j, k in enumerate(run.st.state_relations) if run.crossing_values(t, x_new)[j] != g_before[j]}
        settle["skip"] = set(settle.get("skip", ())) - moved
        settle["recheck"] = set(settle.get("recheck", ())) | moved
    x = x_new
    run.settle_modes(t, x, **settle)
    for _ in range(len(run.st.reinit_relations)):
        before = run.crossing_values(t, x)
        x_new = _reinit(run, t, x, m_before, events, done)
        if x_new is x:
            break
        x = x_new
        run.settle_modes(t, x, before=before)
    return x


def _start(run: _Run, x: np.ndarray, s: Settings, p: np.ndarray, tb: dict,
           fallback: str | None = None) -> tuple[np.ndarray, stiffness.Choice]:
    """(the consistent start states, the solver for the run): the loops' Newton starts primed
    (``p`` the unbound parameters), modes settled at t_start, given inits solved for or the
    steady state found, then the method chosen (``solver: auto``)."""
    st, t0 = run.st, s.t_start
    jac = run.jac() if s.method in _IMPLICIT + ("auto",) else None
    homotopy.prime(lambda q, tb_: _Run(st, q, tb_), run, p, tb, t0, x)
    run.g_start = [g.copy() for g in run.g]
    run.settle_modes(t0, x)
    if st.init_names and s.init != "steady":
        x = _consistent_start(run, t0, x)
        run.settle_modes(t0, x)
    if s.init == "steady":
        x = _steady(run, t0, x, jac)
        run.settle_modes(t0, x)
    if fallback is not None:
        return x, stiffness.Choice("BDF", "auto", fallback)
    if s.method != "auto":
        return x, stiffness.Choice(s.method, s.method, "as requested")
    return x, stiffness.choose(run.rhs, jac, run.n, t0, x, s.t_end - t0, s.rtol,
                               cvode=not st.n_newton and sundials.available())


def solver_choice(st, p: np.ndarray, tb: dict, s: Settings) -> stiffness.Choice:
    """The method a run with these values would start with, without integrating (``--emit``)."""
    with np.errstate(all="ignore"):
        try:
            run = _Run(st, p, tb)
            x = np.array(st.fns["initial"](p, tb), dtype=float).reshape(run.n)
            return _start(run, x, s, p, tb)[1]
        except (SimulationError, InputError, ArithmeticError, np.linalg.LinAlgError, _Failed) as err:
            return stiffness.Choice("BDF" if s.method == "auto" else s.method, s.method,
                                    f"undecided at the start values ({err}); BDF is the fallback")


class _Located:
    """The event fields of a solve_ivp solution for a crossing found without states."""

    def __init__(self, t: float, fired: list[int], n: int, n_rel: int) -> None:
        self.t, self.y = np.array([t]), np.zeros((n, 1))
        self.t_events = [np.array([t]) if j in fired else np.zeros(0) for j in range(n_rel)]
        self.y_events = [np.zeros((1, n)) if j in fired else np.zeros((0, n)) for j in range(n_rel)]


def _algebraic_crossing(run: _Run, t_a: float, t_b: float, s: Settings) -> tuple[float, list[int]]:
    """A model without states is a function of time in each mode: sample its crossing functions
    (the output grid, refined to at least 8 samples per output interval), bracket the first
    change of a relation against its mode and locate it by Brent's method. Returns (time of the
    first crossing or t_b, the crossing functions that change there)."""
    from scipy.optimize import brentq

    st = run.st
    if not st.state_relations:
        return t_b, []
    h = (s.interval or (s.t_end - s.t_start) / (DEFAULT_POINTS - 1)) / 8.0
    tt = np.linspace(t_a, t_b, max(2, int(np.ceil((t_b - t_a) / h)) + 1))
    def no_states(t):
        return np.zeros((0,) + np.shape(t))
    tracker = continuation.Tracker(run, "crossings", run.m, no_states)
    g = np.array(continuation.evaluate(run, "crossings", tt, no_states, run.m, tracker))
    first, fired = None, []
    for j, k in enumerate(st.state_relations):
        # a relation resting exactly on its threshold keeps its mode, as in the integration
        flips = np.flatnonzero(((g[j] < 0) if run.m[k] else (g[j] > 0))[1:]) + 1
        if not flips.size:
            continue
        i = flips[0]
        fun = lambda tau, j=j: float(np.asarray(tracker.at(tau)[j]))  # noqa: E731
        ga = g[j][i - 1]
        te = tt[i - 1] if ga == 0.0 or not np.isfinite(ga) else brentq(fun, tt[i - 1], tt[i], xtol=1e-14, rtol=1e-14)
        if first is None or te < first - 1e-15:
            first, fired = te, [j]
        elif abs(te - first) <= 1e-15:
            fired.append(j)
    return (t_b, []) if first is None else (float(first), fired)


def _check_finite(run: _Run, t: float, x: np.ndarray, jac) -> None:
    """Non-finite derivatives (or Jacobian) where a segment starts are an error naming the
    states: typically an equation solved for its unknown with a coefficient that a fault or a
    parameter value made zero (a structural change the compiled model cannot follow)."""
    run.block_failure = None
    dx = run.rhs(t, x)
    if run.block_failure is not None:
        raise run.block_failure
    bad = np.flatnonzero(~np.isfinite(dx))
    if not bad.size and callable(jac):
        jx = _dense(jac(t, x))
        bad = np.flatnonzero(~np.all(np.isfinite(jx), axis=1))
    if bad.size:
        st = run.st
        who = ", ".join(f"{st.states[i]} (component '{st.state_owner[i]}')" for i in bad[:6])
        raise _Failed(t, x, "the derivatives are not finite (a division by a zero coefficient: does a "
                      f"parameter or fault value change the model's structure?); states: {who}", described=True)


def _options(run: _Run, method: str, s: Settings, chosen: bool = False, lmm: str = "BDF") -> tuple[object, dict]:
    """(the Jacobian handed to the method, solve_ivp's keyword options) for ``method``: the
    analytic Jacobian where the compiler has one (LSODA takes only a callable returning a dense
    array), else the structural sparsity for finite differences of a large model; ``lmm``
    CVODE's multistep method (BDF or Adams).

    LSODA picks its first step from the horizon: where the derivatives start at zero it steps
    over a crossing function that rises and falls back within that step (a relay's threshold on
    a sine). Where ``solver: auto`` (``chosen``) picked it for a model with state relations,
    its step is bounded by 1/LSODA_STEPS of the horizon unless a max_step is set."""
    extra = {}
    jac = None
    if method == "CVODE":
        jac = run.jac()
        extra.update(jac=jac, layout=sundials.layout(run.st), grid=_grid(s), lmm=lmm,
                     tol_scale=sundials.AUTO_TOL_SCALE if chosen else 1.0)
    elif method in _IMPLICIT:
        jac = run.dense_jac() if method == "LSODA" else run.jac()
        if jac is not None:
            extra["jac"] = jac
        elif run.n > 64 and method != "LSODA":
            extra["jac_sparsity"] = run.st.sparsity
    if s.max_step:
        extra["max_step"] = s.max_step
    elif chosen and method == "LSODA" and run.st.state_relations:
        extra["max_step"] = (s.t_end - s.t_start) / LSODA_STEPS
    return jac, extra


def _integrator(method: str):
    """solve_ivp of scipy, or its CVODE counterpart (scipy.integrate is imported only where used)."""
    if method == "CVODE":
        return sundials.solve_ivp
    from scipy.integrate import solve_ivp

    return solve_ivp


def _fall_back(choice: stiffness.Choice, why: str, t: float) -> str:
    """Switch an automatic choice to BDF for the rest of the run, saying why in its reason."""
    choice.reason += f"; {why}: BDF from t = {t:.6g} on"
    choice.method = "BDF"
    return "BDF"


class _Stiff(Exception):
    """An explicit segment chosen by ``solver: auto`` ran past its evaluation budget at time t."""

    def __init__(self, t) -> None:
        super().__init__(t)
        self.t = float(t)


class _Failed(Exception):
    def __init__(self, t, x, message, described: bool = False) -> None:
        super().__init__(message)
        self.t, self.x, self.message, self.described = float(t), x, message, described

    def describe(self, run: _Run) -> str:
        st = run.st
        if self.described:
            return f"solver failed at t = {self.t:.6g}: {self.message}"
        try:
            dx = run.rhs(self.t, self.x)
            scale = np.abs(dx) / (np.abs(self.x) + 1e-8)
            scale[~np.isfinite(scale)] = np.inf
            order = np.argsort(-scale)[:3]
        except Exception:  # noqa: BLE001 - the description must not hide the failure itself
            order = np.arange(min(3, run.n))
        who = ", ".join(f"{st.states[i]} (component '{st.state_owner[i]}')" for i in order)
        return f"solver failed at t = {self.t:.6g}: {self.message}; fastest-changing states: {who}"


#: Relative tolerance of a given init that is an initial equation: |var - start| <= INIT_TOL (1 + |start|).
INIT_TOL = 1e-8


class OverSpecified(InputError):
    """Given initial values that no start state satisfies; ``variables`` names those involved
    (``vehicle.v``), for :func:`sra_aug.sim.compile.located_variables` to add their components."""

    def __init__(self, message: str, variables, pos=None) -> None:
        super().__init__(message, pos)
        self.variables = tuple(variables)


def _consistent_start(run: _Run, t0: float, x0: np.ndarray) -> np.ndarray:
    """Start states that satisfy the initial equations var(t0) = var.start of the given inits
    that set no state directly (a mass's speed when the wheel's angle is the state): the states
    without a given init of their own are solved for them (least squares from their defaults);
    an init that no choice of them satisfies is an error naming the variables."""
    st = run.st

    def residuals(x):
        r = st.fns["init_residuals"](t0, x, run.p, run.tb, run.m, run.g)
        return np.array([np.broadcast_to(np.asarray(v, dtype=float), ()) for v in r], dtype=float)

    starts = np.array([run.p[st.param_names.index(f"{n}.start")] for n in st.init_names])
    tol = INIT_TOL * (1.0 + np.abs(starts))
    r0 = residuals(x0)
    if np.all(np.abs(r0) <= tol):
        return x0
    free = np.asarray(st.init_free, dtype=int)
    x = x0.copy()
    if free.size:
        from scipy.optimize import least_squares  # only where the given start is not consistent

        def f(z):
            x[free] = z
            return residuals(x)
        sol = least_squares(f, x0[free], method="lm" if len(starts) >= free.size else "trf", xtol=1e-14,
                            ftol=1e-14, gtol=1e-14)
        x[free] = sol.x
    r = residuals(x)
    bad = [f"{n} = {starts[i]:.6g} (it would be {starts[i] + r[i]:.6g})"
           for i, n in enumerate(st.init_names) if not abs(r[i]) <= tol[i]]
    if bad:
        free = set(st.init_free)
        given = [st.start_params.get(name, name)[: -len(".start")] for i, name in enumerate(st.states) if i not in free]
        raise OverSpecified("the initial values are over-specified: cannot satisfy " + "; ".join(bad)
                            + (f" together with the given init of {', '.join(given)}" if given else ""),
                            [n for i, n in enumerate(st.init_names) if not abs(r[i]) <= tol[i]] + given)
    return x


def _steady(run: _Run, t0: float, x0: np.ndarray, jac) -> np.ndarray:
    """Steady state with the given start values kept: the states without a given init are
    solved for der(x) = 0 of their own rows together with the initial equations of the given
    inits that set no state (MINPACK Levenberg-Marquardt from the start values; least squares
    where there are more equations than free states). A state whose init is given keeps it,
    and its derivative need not vanish: in a controller's test rig the angle of a shaft that
    starts at rest at its fixed 0 is kept, and only the controller's states are settled."""
    from scipy.optimize import least_squares

    st = run.st
    free = np.asarray(st.init_free, dtype=int)
    if run.n == 0 or not free.size:
        return x0
    x = x0.copy()

    def residuals(z):
        x[free] = z
        parts = [run.rhs(t0, x)[free]]
        if st.init_names:
            r = st.fns["init_residuals"](t0, x, run.p, run.tb, run.m, run.g)
            parts.append(np.array([np.broadcast_to(np.asarray(v, dtype=float), ()) for v in r], dtype=float))
        return np.concatenate(parts)

    jfun = "2-point"
    if callable(jac) and not st.init_names:
        jfun = lambda z: _dense(jac(t0, _with(x, free, z)))[np.ix_(free, free)]  # noqa: E731
    elif jac is not None and not callable(jac) and not st.init_names:
        jfun = lambda z: _dense(jac)[np.ix_(free, free)]  # noqa: E731
    m = free.size + len(st.init_names)
    sol = least_squares(residuals, x0[free], jac=jfun, method="lm" if m >= free.size else "trf",
                        xtol=1e-15, ftol=1e-15, gtol=1e-15)
    r = residuals(sol.x)
    res = float(np.max(np.abs(r))) if r.size else 0.0
    if not np.all(np.isfinite(sol.x)) or res > 1e-6 * (1.0 + float(np.max(np.abs(sol.x)))):
        worst = int(np.argmax(np.abs(r)))
        what = (f"der({st.states[free[worst]]})" if worst < free.size
                else f"the given init of {st.init_names[worst - free.size]}")
        raise SimulationError(f"no steady state found from the start values with the given inits kept "
                              f"(largest residual {res:.3g}, of {what})")
    x[free] = sol.x
    return x


def _with(x: np.ndarray, idx: np.ndarray, z: np.ndarray) -> np.ndarray:
    """x with the entries idx replaced by z (a copy)."""
    out = x.copy()
    out[idx] = z
    return out


def _dense(a):
    return a.toarray() if hasattr(a, "toarray") else np.asarray(a)


def _renumbered(a, perm: np.ndarray, pos: np.ndarray):
    """The CSR matrix ``a`` with rows and columns renumbered (new row i is row ``perm[i]``, column
    j goes to ``pos[j]``), each row's entries kept in their order (its column indices are then
    unsorted): ``b @ y`` sums every row in the same order as ``a @ x``, so the same values."""
    from scipy.sparse import csr_matrix

    lengths = np.diff(a.indptr)[perm]
    indptr = np.concatenate([[0], np.cumsum(lengths)])
    take = np.repeat(a.indptr[perm] - indptr[:-1], lengths) + np.arange(indptr[-1])
    b = csr_matrix((a.data[take], pos[a.indices[take]], indptr), shape=a.shape)
    b.has_sorted_indices = False
    return b


def _grid(s: Settings) -> np.ndarray:
    if s.interval:
        n = int(np.floor((s.t_end - s.t_start) / s.interval + 1e-9))
        g = s.t_start + s.interval * np.arange(n + 1)
        return g if abs(g[-1] - s.t_end) < 1e-12 * max(1.0, abs(s.t_end)) else np.append(g, s.t_end)
    return np.linspace(s.t_start, s.t_end, DEFAULT_POINTS)


def _result(run: _Run, segments, s: Settings, outputs, events, status, message, choice=None) -> Result:
    st = run.st
    grid = _grid(s)
    event_times = {round(e[0], 15) for e in events}
    times_all, cols = [], []
    tracker = continuation.Tracker(run, "outputs", run.m, None, run.g_start)
    last = len(segments) - 1
    for k, (ta, tb_, sol, m, xa, xb) in enumerate(segments):
        sel = grid[(grid >= ta) & ((grid < tb_) | ((k == last) & (grid <= tb_)))]
        extra = [ta] if (k > 0 or round(ta, 15) in event_times) else []
        if k < last or status != "ok" or round(tb_, 15) in event_times:
            extra.append(tb_)
        tt = sundials.distinct(np.concatenate([sel, np.array(extra, dtype=float)]))
        if not tt.size:
            continue
        if sol is None:
            def states(t, xa=xa):
                return np.repeat(np.asarray(xa, dtype=float).reshape(run.n, 1), np.size(t), axis=1).reshape(
                    (run.n,) + np.shape(t))
        else:
            def states(t, sol=sol):
                return sol(t).reshape((run.n,) + np.shape(t))
        cols.append(continuation.evaluate(run, "outputs", tt, states, m, tracker))
        times_all.append(tt)
    names = st.output_names
    if times_all:
        time = np.concatenate(times_all)
        values = {n: np.concatenate([c[i] for c in cols]) for i, n in enumerate(names)}
    else:
        time = np.zeros(0)
        values = {n: np.zeros(0) for n in names}
    res = Result(time, values, status=status, message=message, events=events,
                 stats={"nfev": float(run.nfev), "n_events": float(len(events)), "n_states": float(run.n)},
                 solver=choice.as_dict() if choice is not None else {})
    if outputs:
        res = res.select(outputs)
    return res
