"""Batched simulation: many scenarios of one compiled structure integrated in lock-step.

A sweep runs one structure thousands of times with different runtime parameters. Here the B
scenarios of a chunk are integrated together: the generated functions are called once per step
with states ``x`` of shape (n, B) and parameters ``p`` of shape (n_params, B) (they broadcast over
trailing dimensions), so the per-step Python overhead is paid once for the whole chunk.

Each scenario keeps its *own* time, step size and modes: the integrator is a vectorised
linearly-implicit Rosenbrock method (ROS2, L-stable, order 2) with step doubling, which gives
an order-3 local error estimate and each scenario an independent step-size control. Because no
scenario waits for another, a state event (a brake that locks at a scenario-dependent time) is
located and handled in that scenario alone, without restarting the others, and time events
(faults switching on at different times) end just that scenario's step. The Jacobian is taken by
finite differences in one broadcast call of the generated right-hand side.

A scenario that fails in the batch (step size underflow, non-finite state, a diverging algebraic
loop, chattering) is re-run on its own by the single-run solver, so it cannot spoil the others
and its failure is reported exactly as a single run reports it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sra_aug.errors import SimulationError
from sra_aug.sim.result import Result
from sra_aug.sim.runtime import BlockFailure
from sra_aug.sim.solve import (EVENT_ROUNDS, INIT_TOL, MAX_EVENTS, SIMULTANEOUS_ROUNDS, Settings, _grid,
                                bind_parameters, simulate_structure)

#: ``mode="auto"`` integrates a chunk as a batch only for models of at most this many states and
#: chunks of at least this many scenarios; otherwise scenario by scenario (the single-run solver,
#: LSODA or the stiffness probe's choice). Measured (docs/performance.md): the batched ROS2 is
#: 2-10x the loop for the 1-2-state examples at 200 scenarios, but 0.6-0.9x at 40 scenarios and
#: 0.4x for the 23-state vehicle (dense (B, n, n) factorisations and order 2 against LSODA's
#: variable order): below these bounds the loop is never slower than the batch.
BATCH_MAX_STATES = 4
BATCH_MIN_SCENARIOS = 100
GAMMA = 1.0 + 1.0 / np.sqrt(2.0)
MAX_STEPS = 200_000
JAC_AGE = 8  # steps a Jacobian is reused (ROS2 is a W-method: any matrix keeps its order)
_SQRT_EPS = np.sqrt(np.finfo(float).eps)
_SAFETY = 0.9


def simulate_batch(compiled, params_list: list[dict | None], *, t_end: float | None = None,
                   outputs: list[str] | None = None, rtol: float | None = None, atol: float | None = None,
                   interval: float | None = None, chunk: int = 256, mode: str = "batched") -> list[Result]:
    """One Result per parameter set (name -> SI value, as for ``compiled.simulate``), in order.

    Every result equals the scenario's single run within the solver tolerance; scenarios that
    fail in the batch are re-run singly (their Result then has status 'failed' and the partial
    signals of the single run). ``mode`` as for :func:`simulate_vectors`.
    """
    s = compiled.settings(t_end=t_end, rtol=rtol, atol=atol, interval=interval)
    if outputs:
        compiled.check_outputs(outputs)
    vectors = [compiled.parameter_vector(p) for p in params_list]
    return simulate_vectors(compiled.structure, vectors, s, outputs, chunk, mode)


def simulate_vectors(st, vectors: list[tuple[np.ndarray, dict]], s: Settings, outputs: list[str] | None,
                     chunk: int = 256, mode: str = "auto") -> list[Result]:
    """Batched runs of structure ``st`` for (p vector, tables) pairs; scenarios whose tables
    differ are batched separately (a table is one array shared by the batch).

    ``mode``: ``batched`` integrates every chunk as a batch, ``loop`` every scenario on its own,
    ``auto`` batches where the model is small and the chunk large (:data:`BATCH_MAX_STATES`,
    :data:`BATCH_MIN_SCENARIOS`)."""
    if mode not in ("auto", "batched", "loop"):
        raise ValueError(f"unknown batch mode {mode!r}")
    results: list[Result | None] = [None] * len(vectors)
    groups: dict[bytes, list[int]] = {}
    for i, (_, tb) in enumerate(vectors):
        key = b"".join(k.encode() + np.ascontiguousarray(tb[k]).tobytes() for k in sorted(tb))
        groups.setdefault(key, []).append(i)
    for idx in groups.values():
        for lo in range(0, len(idx), chunk):
            part = idx[lo:lo + chunk]
            tb = vectors[part[0]][1]
            if not _batched(mode, len(st.states), len(part)):
                for i in part:
                    results[i] = _single(st, vectors[i][0], tb, s, outputs)
                continue
            P = np.stack([vectors[i][0] for i in part], axis=1)
            for i, res in zip(part, _run_chunk(st, P, tb, s, outputs)):
                results[i] = res
    return results


def _batched(mode: str, n_states: int, n_scenarios: int) -> bool:
    if mode != "auto":
        return mode == "batched"
    return n_states <= BATCH_MAX_STATES and n_scenarios >= BATCH_MIN_SCENARIOS


def _single(st, p: np.ndarray, tb: dict, s: Settings, outputs) -> Result:
    """The scenario on its own: the reference solver, failures as failed Results."""
    try:
        with np.errstate(all="ignore"):
            return simulate_structure(st, p, tb, s, outputs)
    except SimulationError as err:
        if err.partial is not None:
            return err.partial
        return Result(np.zeros(0), {}, status="failed", message=str(err))
    except (ArithmeticError, ValueError) as err:  # non-finite values reaching the solver's LU
        return Result(np.zeros(0), {}, status="failed", message=f"solver failed: {err}")


def _run_chunk(st, P: np.ndarray, tb: dict, s: Settings, outputs) -> list[Result]:
    if s.init != "steady" and len(st.states) and not st.reinit_relations and "latch" not in st.rel_ops:
        try:
            with np.errstate(all="ignore"):
                batch = _Batch(st, P, tb, s)
                batch.integrate()
            failed = batch.failed
        except BlockFailure:
            batch, failed = None, np.ones(P.shape[1], dtype=bool)
    else:  # steady-state initialisation, state-free models, event actions (reinit) and latches (exact
        # friction: its event iteration needs the single run's, which keeps a mode whose crossing
        # function did not move; the lock-step one re-decides every relation): the single-run path
        batch, failed = None, np.ones(P.shape[1], dtype=bool)
    out = []
    for b in range(P.shape[1]):
        out.append(_single(st, P[:, b], tb, s, outputs) if failed[b] else batch.result(b, outputs))
    return out


@dataclass
class _Event:
    t: float
    x: np.ndarray
    before: np.ndarray
    after: np.ndarray
    logged: np.ndarray  # the relations that the event flipped (settled ones are not logged)


class _Batch:
    """The lock-step integration of B scenarios; arrays carry the scenario as last axis."""

    def __init__(self, st, P: np.ndarray, tb: dict, s: Settings) -> None:
        # each scenario's own inverses of the constant linear blocks; a singular one fails
        # here and is re-run singly, which reports it
        P, singular = bind_parameters(st, P, tb)
        self.st, self.P, self.tb, self.s = st, P, tb, s
        f = st.fns
        self.n, self.B = len(st.states), P.shape[1]
        flat_g = f["guesses"](P, tb)
        self.g, k = [], 0
        for row in st.newton_start_params:
            self.g.append(np.stack([np.broadcast_to(np.asarray(v, float), (self.B,)) for v in flat_g[k:k + len(row)]]))
            k += len(row)
        self.grid = _grid(s)
        self.t = np.full(self.B, s.t_start)
        self.x = self._rows(f["initial"](P, tb), self.n, (self.B,))
        self.m = np.zeros((len(st.relations), self.B), dtype=bool)
        self.ops_gt = np.array([st.rel_ops[k] == ">" for k in st.state_relations], dtype=bool)
        self._time_events()
        # a scenario whose start states miss a given init that sets no state (a mass's speed when
        # the wheel's angle is the state) needs the single run's consistent start, or its refusal
        self.failed = singular.any(axis=0) | ~self._inits_hold()
        self.done = np.zeros(self.B, dtype=bool)
        self.steps = np.zeros(self.B, dtype=int)
        self.J = np.zeros((self.B, self.n, self.n))
        self.j_age = np.full(self.B, JAC_AGE)
        self.nfev = np.zeros(self.B)
        self.events: list[list[_Event]] = [[] for _ in range(self.B)]
        self.XG = np.full((self.n, self.B, self.grid.size), np.nan)
        self.MG = np.zeros((len(st.relations), self.B, self.grid.size), dtype=bool)

    def _inits_hold(self) -> np.ndarray:
        """(B,) whether each scenario's start states satisfy its initial equations var = var.start."""
        st = self.st
        if not st.init_names:
            return np.ones(self.B, dtype=bool)
        r = self._rows(st.fns["init_residuals"](self.s.t_start, self.x, self.P, self.tb, self.m, self.g),
                       len(st.init_names), (self.B,))
        starts = self.P[[st.param_names.index(f"{n}.start") for n in st.init_names]]
        return np.all(np.abs(r) <= INIT_TOL * (1.0 + np.abs(starts)), axis=0)

    # --- calls of the generated code for a subset of scenarios ---------------------------------

    @staticmethod
    def _rows(vals, n: int, shape) -> np.ndarray:
        if n == 0:
            return np.zeros((0,) + tuple(shape))
        return np.stack([np.broadcast_to(np.asarray(v, dtype=float), shape) for v in vals])

    def _g(self, idx, extra: int = 0):
        return [gk[(slice(None),) + (None,) * extra + (idx,)] for gk in self.g]

    def rhs(self, idx, t, x, m) -> np.ndarray:
        self.nfev[idx] += 1
        return self._rows(self.st.fns["derivatives"](t, x, self.P[:, idx], self.tb, m, self._g(idx)),
                          self.n, (idx.size,))

    def crossings(self, idx, t, x, m) -> np.ndarray:
        return self._rows(self.st.fns["crossings"](t, x, self.P[:, idx], self.tb, m, self._g(idx)),
                          len(self.st.state_relations), (idx.size,))

    def jacobian(self, idx, t, x, f0) -> np.ndarray:
        """(B, n, n) finite-difference Jacobian from one broadcast call on (n, n, B) states."""
        n = self.n
        d = _SQRT_EPS * np.maximum(np.abs(x), 1.0)
        X = np.repeat(x[:, None, :], n, axis=1)
        X[np.arange(n), np.arange(n), :] += d
        F = self._rows(self.st.fns["derivatives"](t, X, self.P[:, None, idx], self.tb, self.m[:, None, idx],
                                                  self._g(idx, 1)), n, (n, idx.size))
        self.nfev[idx] += 1
        J = (F - f0[:, None, :]) / d[None, :, :]
        return np.moveaxis(J, 2, 0)

    # --- set-up of events ------------------------------------------------------------------------

    def _time_events(self) -> None:
        st, s = self.st, self.s
        coef = self._rows(st.fns["time_events"](self.P, self.tb), 2 * len(st.time_relations), (self.B,))
        self.te = np.full((len(st.time_relations), self.B), np.inf)
        self.rising = np.zeros((len(st.time_relations), self.B), dtype=bool)
        for j, k in enumerate(st.time_relations):
            a, b = coef[2 * j], coef[2 * j + 1]
            g0 = a * s.t_start + b
            self.m[k] = g0 > 0 if st.rel_ops[k] == ">" else g0 >= 0
            with np.errstate(divide="ignore", invalid="ignore"):
                te = np.where(a != 0.0, -b / np.where(a != 0.0, a, 1.0), np.inf)
            inside = (te > s.t_start) & (te < s.t_end)
            self.te[j] = np.where(inside, te, np.inf)
            self.rising[j] = a > 0

    def settle(self, idx, skip=None) -> None:
        """Event iteration per scenario, as the single run's (``settle_modes``: all relations at
        once for SIMULTANEOUS_ROUNDS, then one at a time); scenarios whose modes keep switching
        are marked failed."""
        st = self.st
        sr = np.array(st.state_relations, dtype=int)
        if not sr.size or not idx.size:
            return
        for round_ in range(EVENT_ROUNDS):
            g = self.crossings(idx, self.t[idx], self.x[:, idx], self.m[:, idx])
            want = np.where(self.ops_gt[:, None], g > 0, g >= 0)
            change = want != self.m[sr][:, idx]
            if skip is not None:
                change &= ~skip
            if not change.any():
                return
            if round_ >= SIMULTANEOUS_ROUNDS:
                change &= np.cumsum(change, axis=0) == 1
            sub = self.m[sr][:, idx]
            sub[change] = want[change]
            self.m[np.ix_(sr, idx)] = sub
            keep = change.any(axis=0)
            idx = idx[keep]
            skip = None if skip is None else skip[:, keep]
        self.failed[idx] = True

    # --- the integration -------------------------------------------------------------------------

    def _ros2(self, idx, t, x, f0, J, h):
        """One ROS2 step of size h (per scenario) from (t, x) with derivative f0."""
        M = np.eye(self.n)[None] - (GAMMA * h)[:, None, None] * J
        k1 = np.linalg.solve(M, f0.T[..., None])[..., 0].T
        f1 = self.rhs(idx, t + h, x + h * k1, self.m[:, idx])
        k2 = np.linalg.solve(M, (f1 - 2.0 * k1).T[..., None])[..., 0].T
        return x + h * (1.5 * k1 + 0.5 * k2)

    def integrate(self) -> None:
        s = self.s
        t1 = s.t_end
        all_idx = np.arange(self.B)
        self.settle(all_idx)
        self.f = self.rhs(all_idx, self.t, self.x, self.m)
        self.h = self._first_step(self.x, self.f, t1 - s.t_start)
        self._record_start()
        while True:
            idx = np.flatnonzero(~self.done & ~self.failed)
            if not idx.size:
                return
            self._step(idx)

    def _first_step(self, x, f, span):
        """A starting step per scenario from the sizes of state and derivative (as solve_ivp
        starts, and restarts after an event, so that a fast transient is resolved)."""
        s = self.s
        sc = s.atol + s.rtol * np.abs(x)
        d0 = np.sqrt(np.mean((x / sc) ** 2, axis=0))
        d1 = np.sqrt(np.mean((f / sc) ** 2, axis=0))
        h = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / np.where(d1 > 0, d1, 1.0))
        h = np.minimum(h, span)
        return np.minimum(h, s.max_step) if s.max_step else h

    def _record_start(self) -> None:
        self.XG[:, :, 0] = self.x
        self.MG[:, :, 0] = self.m

    def _step(self, idx) -> None:
        s = self.s
        t, x, f0 = self.t[idx], self.x[:, idx], self.f[:, idx]
        stop = np.minimum(self.te[:, idx].min(axis=0, initial=np.inf), s.t_end)
        h = np.minimum(self.h[idx], stop - t)
        if s.max_step:
            h = np.minimum(h, s.max_step)
        hits = t + h * (1.0 + 1e-12) >= stop
        h = np.where(hits, stop - t, h)
        stale = self.j_age[idx] >= JAC_AGE
        if stale.any():
            fresh = np.flatnonzero(stale)
            self.J[idx[fresh]] = self.jacobian(idx[fresh], t[fresh], x[:, fresh], f0[:, fresh])
            self.j_age[idx[fresh]] = 0
        self.j_age[idx] += 1
        J = self.J[idx]
        big = self._ros2(idx, t, x, f0, J, h)
        half = self._ros2(idx, t, x, f0, J, 0.5 * h)
        fh = self.rhs(idx, t + 0.5 * h, half, self.m[:, idx])
        # the same matrix for the full and both half steps: their difference is then the
        # pure h^2 error term that Richardson extrapolation cancels
        small = self._ros2(idx, t + 0.5 * h, half, fh, J, 0.5 * h)
        # Richardson: the two half steps' error is (small - big)/3; adding it gives order 3 and
        # keeps L-stability (R(-inf) = 0 for both step sizes)
        delta = (small - big) / 3.0
        xn = small + delta
        sc = s.atol + s.rtol * np.maximum(np.abs(x), np.abs(xn))
        err = np.sqrt(np.mean((delta / sc) ** 2, axis=0))
        finite = np.all(np.isfinite(xn), axis=0) & np.isfinite(err)
        ok = finite & (err <= 1.0)
        fac = np.where(err > 0, _SAFETY * np.where(finite, err, 1e6) ** (-1.0 / 3.0), 5.0)
        fac = np.clip(fac, 0.2, 5.0)
        self.h[idx] = np.where(ok, h * fac, h * np.minimum(fac, 0.5))
        self.j_age[idx[~ok]] = JAC_AGE  # a rejected step retries with a fresh Jacobian
        self.steps[idx] += 1
        tiny = self.h[idx] < 1e-14 * np.maximum(1.0, np.abs(t))
        self.failed[idx[(tiny & ~ok) | (self.steps[idx] > MAX_STEPS)]] = True
        acc = np.flatnonzero(ok)
        if not acc.size:
            return
        ia, ta, ha = idx[acc], t[acc], h[acc]
        xa, xm, xb = x[:, acc], half[:, acc], xn[:, acc]
        tb_ = ta + ha
        fb = self.rhs(ia, tb_, xb, self.m[:, ia])
        theta_e = self._locate(ia, ta, ha, xa, xm, xb)
        crossed = theta_e < 1.0
        # the accepted part of each step: to its end, or to the scenario's event
        t_end_step = np.where(crossed, ta + theta_e * ha, tb_)
        self._record(ia, ta, ha, xa, xm, xb, t_end_step, closed=~crossed & (tb_ >= s.t_end))
        if crossed.any():
            c = crossed
            self._state_event(ia[c], ta[c], ha[c], xa[:, c], xm[:, c], xb[:, c], theta_e[c])
        rest = ~crossed
        ir = ia[rest]
        self.t[ir], self.x[:, ir], self.f[:, ir] = tb_[rest], xb[:, rest], fb[:, rest]
        at_stop = hits[acc][rest]
        self.done[ir[at_stop & (tb_[rest] >= s.t_end)]] = True
        self._time_event(ir[at_stop & (tb_[rest] < s.t_end)])

    @staticmethod
    def _interp(theta, xa, xm, xb):
        """Quadratic through the step's start, half-step and end solutions (theta in [0, 1]).

        Solution values only: a derivative at the start of a stiff step (just after a brake
        locks) would swing a Hermite interpolant far off the decayed solution."""
        return (2 * theta - 1) * (theta - 1) * xa + 4 * theta * (1 - theta) * xm + theta * (2 * theta - 1) * xb

    def _locate(self, ia, ta, ha, xa, xm, xb) -> np.ndarray:
        """Per scenario, the step fraction of its first zero crossing (1.0 where none), bisected
        on the step's interpolant to 1e-13 of the time scale."""
        theta = np.ones(ia.size)
        if not self.st.state_relations:
            return theta
        sr = np.array(self.st.state_relations, dtype=int)
        g = self.crossings(ia, ta + ha, xb, self.m[:, ia])
        cross = np.where(self.m[sr][:, ia], g < 0, g > 0).any(axis=0)
        if not cross.any():
            return theta
        c = np.flatnonzero(cross)
        ic = ia[c]
        lo, hi = np.zeros(c.size), np.ones(c.size)
        width = 1e-13 * np.maximum(1.0, np.abs(ta[c] + ha[c])) / ha[c]
        for _ in range(60):
            if np.all(hi - lo <= width):
                break
            mid = 0.5 * (lo + hi)
            xi = self._interp(mid, xa[:, c], xm[:, c], xb[:, c])
            gm = self.crossings(ic, ta[c] + mid * ha[c], xi, self.m[:, ic])
            now = np.where(self.m[sr][:, ic], gm < 0, gm > 0).any(axis=0)
            hi, lo = np.where(now, mid, hi), np.where(now, lo, mid)
        theta[c] = hi
        return theta

    def _record(self, ia, ta, ha, xa, xm, xb, t_stop, closed) -> None:
        """Store the grid points of [ta, t_stop) (and t_end itself where the run ends here)."""
        grid = self.grid
        lo = np.searchsorted(grid, ta, side="left")
        hi = np.where(closed, np.searchsorted(grid, t_stop, side="right"), np.searchsorted(grid, t_stop, side="left"))
        counts = np.maximum(hi - lo, 0)
        total = int(counts.sum())
        if not total:
            return
        who = np.repeat(np.arange(ia.size), counts)
        start = np.repeat(np.cumsum(counts) - counts, counts)
        gi = np.arange(total) - start + np.repeat(lo, counts)
        theta = np.clip((grid[gi] - ta[who]) / ha[who], 0.0, 1.0)
        vals = self._interp(theta, xa[:, who], xm[:, who], xb[:, who])
        self.XG[:, ia[who], gi] = vals
        self.MG[:, ia[who], gi] = self.m[:, ia[who]]

    def _state_event(self, ic, ta, ha, xa, xm, xb, theta) -> None:
        sr = np.array(self.st.state_relations, dtype=int)
        te = ta + theta * ha
        xe = self._interp(theta, xa, xm, xb)
        g = self.crossings(ic, te, xe, self.m[:, ic])
        flip = np.where(self.m[sr][:, ic], g < 0, g > 0)
        before = self.m[:, ic].copy()
        sub = self.m[sr][:, ic]
        sub[flip] = ~sub[flip]
        self.m[np.ix_(sr, ic)] = sub
        self.t[ic], self.x[:, ic] = te, xe
        self.settle(ic, skip=flip)
        logged = np.zeros_like(before)
        logged[sr] = flip
        self._after_event(ic, before, logged)

    def _time_event(self, ir) -> None:
        if not ir.size:
            return
        before = self.m[:, ir].copy()
        logged = np.zeros_like(before)
        for j, k in enumerate(self.st.time_relations):
            now = self.te[j, ir] <= self.t[ir]
            if now.any():
                self.m[k, ir[now]] = self.rising[j, ir[now]]
                self.te[j, ir[now]] = np.inf
                logged[k] = now
        self.settle(ir)
        self._after_event(ir, before, logged)

    def _after_event(self, ic, before, logged) -> None:
        """Log the event of each scenario, and restart its derivative and step in the new modes."""
        for col, b in enumerate(ic):
            self.events[b].append(_Event(float(self.t[b]), self.x[:, b].copy(), before[:, col], self.m[:, b].copy(),
                                         logged[:, col]))
            if len(self.events[b]) > MAX_EVENTS:
                self.failed[b] = True
        self.f[:, ic] = self.rhs(ic, self.t[ic], self.x[:, ic], self.m[:, ic])
        self.h[ic] = self._first_step(self.x[:, ic], self.f[:, ic], self.s.t_end - self.t[ic])
        self.j_age[ic] = JAC_AGE

    # --- results ---------------------------------------------------------------------------------

    def result(self, b: int, outputs) -> Result:
        """Scenario b's Result: the output grid plus both sides of every event, as a single run."""
        st = self.st
        evs = self.events[b]
        ev_t = np.array([e.t for e in evs])
        keep = ~np.isin(np.round(self.grid, 15), np.round(ev_t, 15))
        times = list(self.grid[keep])
        cols = [self.XG[:, b, keep]]
        modes = [self.MG[:, b, keep]]
        for e in evs:
            times += [e.t, e.t]
            cols.append(np.stack([e.x, e.x], axis=1))
            modes.append(np.stack([e.before, e.after], axis=1))
        tt = np.array(times)
        X, M = np.concatenate(cols, axis=1), np.concatenate(modes, axis=1)
        order = np.argsort(tt, kind="stable")
        tt, X, M = tt[order], X[:, order], M[:, order]
        g = [gk[:, b] for gk in self.g]
        vals = st.fns["outputs"](tt, X, self.P[:, b], self.tb, M, g)
        values = {name: np.array(np.broadcast_to(np.asarray(v, dtype=float), tt.shape))
                  for name, v in zip(st.output_names, vals)}
        messages = []
        for e in evs:
            for k in np.flatnonzero(e.logged):
                messages.append((e.t, f"{st.relations[k]} became {bool(e.after[k])}"))
        res = Result(tt, values, status="ok", events=messages,
                     stats={"nfev": float(self.nfev[b]), "n_events": float(len(messages)),
                            "n_states": float(self.n), "steps": float(self.steps[b]), "batched": 1.0})
        return res.select(outputs) if outputs else res
