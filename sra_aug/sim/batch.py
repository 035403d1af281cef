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
(faults switching on at different times) end just that scenario's step. The right-hand side is
the compiler's affine split (:class:`sra_aug.sim.affine_rhs.AffineRhs`), the Jacobian its A(p)
plus the rest rows' analytic derivatives, or their finite differences in one broadcast call.

A scenario that fails in the batch (step size underflow, non-finite state, a diverging algebraic
loop, chattering) is re-run on its own by the single-run solver, so it cannot spoil the others
and its failure is reported exactly as a single run reports it.

A structure without events, loops or event actions that the stiffness probe finds not stiff takes
the explicit batch instead (Dormand-Prince 5(4), :mod:`sra_aug.sim.batch_explicit`): no Jacobian
and no factorisation, which is what a larger model (a chain of masses) needs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sra_aug.errors import SimulationError
from sra_aug.sim.result import Result
from sra_aug.sim.runtime import BlockFailure
from sra_aug.sim import batch_explicit, dopri
from sra_aug.sim.affine_rhs import AffineRhs, stack_rows
from sra_aug.sim.events import EventIteration
from sra_aug.sim.solve import MAX_EVENTS, Settings, _grid, bind_parameters, simulate_structure

#: ``mode="auto"`` integrates scenarios as a batch only for models of at most this many states and
#: groups of at least this many scenarios; otherwise scenario by scenario (the single-run solver,
#: LSODA or the stiffness probe's choice). Measured (docs/performance.md): the batched ROS2 is
#: 2-10x the loop for the 1-2-state examples at 200 scenarios, but 0.6-0.9x at 40 scenarios and
#: 0.4x for the 23-state vehicle (dense (B, n, n) factorisations and order 2 against LSODA's
#: variable order). Within these bounds a model can still lose (a diode's knee, where the batch's
#: steps shrink): ``auto`` then measures, see :func:`_auto`.
BATCH_MAX_STATES = 4
BATCH_MIN_SCENARIOS = 100
#: scenarios per batch; for the Rosenbrock batch of a model of at most BATCH_MAX_STATES states
#: (measured, the drivetrain: 1,024 scenarios per batch take 0.75x the time of four of 256)
CHUNK = 256
SMALL_CHUNK = 1024
#: ``auto``: scenarios run singly to time the loop, and the share of the loop's time for the
#: group at which the trial batch is judged (what a trial stopped there costs at most)
PILOT_LOOP = 2
TRIAL_SHARE = 0.03
GAMMA = 1.0 + 1.0 / np.sqrt(2.0)
MAX_STEPS = 200_000
JAC_AGE = 8  # steps a Jacobian is reused (ROS2 is a W-method: any matrix keeps its order)
RECORD_BLOCK = 8192  # grid points interpolated at once (_Batch._fill)
_SQRT_EPS = np.sqrt(np.finfo(float).eps)
_SAFETY = 0.9


def simulate_batch(compiled, params_list: list[dict | None], *, t_end: float | None = None,
                   outputs: list[str] | None = None, rtol: float | None = None, atol: float | None = None,
                   interval: float | None = None, chunk: int | None = None, mode: str = "batched") -> list[Result]:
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
                     chunk: int | None = None, mode: str = "auto", decisions: dict | None = None) -> list[Result]:
    """Batched runs of structure ``st`` for (p vector, tables) pairs; scenarios whose tables
    differ are batched separately (a table is one array shared by the batch).

    ``mode``: ``batched`` integrates every chunk as a batch, ``loop`` every scenario on its own,
    ``auto`` batches where the structure allows it (at most :data:`BATCH_MAX_STATES` states, or
    the explicit batch) and the group is large (:data:`BATCH_MIN_SCENARIOS`), if a trial batch
    beats the loop (:func:`_auto`). ``decisions`` (kept by the caller across calls, a sweep's
    chunks) remembers the trial's verdict per structure and settings, so it is paid once.
    ``chunk``: scenarios per batch, None for :data:`CHUNK` (:data:`SMALL_CHUNK` for the Rosenbrock
    batch of a model of at most BATCH_MAX_STATES states, whose per-step cost is all overhead)."""
    if mode not in ("auto", "batched", "loop"):
        raise ValueError(f"unknown batch mode {mode!r}")
    results: list[Result | None] = [None] * len(vectors)
    groups: dict[bytes, list[int]] = {}
    for i, (_, tb) in enumerate(vectors):
        key = b"".join(k.encode() + np.ascontiguousarray(tb[k]).tobytes() for k in sorted(tb))
        groups.setdefault(key, []).append(i)
    for idx in groups.values():
        tb = vectors[idx[0]][1]
        large = len(idx) >= BATCH_MIN_SCENARIOS
        # the explicit batch where the structure allows it and the probe finds the group's first
        # and last scenarios not stiff (once per group, not per chunk)
        explicit = (mode == "batched" or (mode == "auto" and large)) and batch_explicit.eligible(st, s) and \
            batch_explicit.not_stiff(st, np.stack([vectors[idx[0]][0], vectors[idx[-1]][0]], axis=1), tb, s)
        size = chunk or (SMALL_CHUNK if not explicit and len(st.states) <= BATCH_MAX_STATES else CHUNK)
        if mode == "auto" and large and (explicit or len(st.states) <= BATCH_MAX_STATES):
            verdict_key = (st.hash, explicit, tuple(sorted(vars(s).items())))
            if decisions is not None and verdict_key in decisions:
                _chunks(st, idx, vectors, tb, s, outputs, size, results, decisions[verdict_key], explicit)
                continue
            verdict = _auto(st, idx, vectors, tb, s, outputs, size, results, explicit)
            if decisions is not None:
                decisions[verdict_key] = verdict
        else:
            _chunks(st, idx, vectors, tb, s, outputs, size, results, mode == "batched", explicit)
    return results


def _chunks(st, idx: list[int], vectors, tb: dict, s: Settings, outputs, chunk: int, results: list,
            batched: bool, explicit: bool = False, checkpoint: "Checkpoint | None" = None) -> None:
    """Results of scenarios ``idx`` (sharing tables tb) into ``results``: batched in chunks (by
    the explicit batch where ``explicit``; ``checkpoint`` as for :func:`_run_chunk`), or singly."""
    if not batched:
        for i in idx:
            results[i] = _single(st, vectors[i][0], tb, s, outputs)
        return
    keep_freed_memory()
    for lo in range(0, len(idx), chunk):
        part = idx[lo:lo + chunk]
        P = np.stack([vectors[i][0] for i in part], axis=1)
        for i, res in zip(part, _run_chunk(st, P, tb, s, outputs, explicit, checkpoint)):
            results[i] = res


#: glibc's malloc: arrays up to this size from the heap, and this much freed memory kept at its top
HEAP_ARRAYS = 32 * 2**20
HEAP_KEEP = 128 * 2**20
_HEAP_SET: list[bool] = []


def keep_freed_memory() -> None:
    """Once per process, where the C library is glibc: arrays of up to HEAP_ARRAYS come from the
    heap and up to HEAP_KEEP of freed memory stays there (mallopt's mmap and trim thresholds).

    A batch allocates many temporaries of a few MB ((scenarios, grid points) outputs, features on
    (runs, samples)); by default glibc maps each one afresh and unmaps it when freed, so every
    one is page-faulted in again (13,000-15,000 faults per 1,000-scenario drivetrain chunk, about
    a tenth of its CPU time, and dearer on a loaded machine); kept in the heap, a later chunk or
    sweep reuses the pages (5 faults). A loop of single runs has small arrays only."""
    if _HEAP_SET:
        return
    _HEAP_SET.append(True)
    import ctypes
    import sys

    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None)
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # not glibc (musl has no mallopt): its defaults stay
        return
    m_trim_threshold, m_mmap_threshold = -1, -3  # glibc's malloc.h
    mallopt(m_mmap_threshold, HEAP_ARRAYS)
    mallopt(m_trim_threshold, HEAP_KEEP)


class Checkpoint:
    """When ``auto`` judges its trial batch: past ``at`` (a time.perf_counter() value) the batch's
    time so far over the share of the horizon it got through (mean over its scenarios) projects
    its total; above ``budget`` seconds (the loop's for its scenarios) it stops there, and its
    unfinished scenarios run singly; else it runs to the end (and is not asked again)."""

    def __init__(self, at: float, budget: float) -> None:
        import time

        self.start, self.at, self.budget = time.perf_counter(), at, budget
        self.stopped: bool | None = None  # the verdict once taken

    def stop(self, progress) -> bool:
        """Whether the batch stops now; ``progress()`` gives its share of the horizon."""
        import time

        if self.stopped is None and time.perf_counter() > self.at:
            self.stopped = (time.perf_counter() - self.start) > self.budget * max(progress(), 1e-9)
        return bool(self.stopped)


def _auto(st, idx: list[int], vectors, tb: dict, s: Settings, outputs, chunk: int, results: list,
          explicit: bool) -> bool:
    """Batched or loop, whichever is faster here, at a cost of at most about TRIAL_SHARE of the loop.

    PILOT_LOOP scenarios run singly give the loop's time c per scenario. The first chunk of the
    rest is the trial: batched under a :class:`Checkpoint` at TRIAL_SHARE of the loop's time for
    the whole group (a trial stopped there loses at most that: the margin that
    keeps auto within 10 % of the loop under timing noise), which lets it run on where its
    projected time is no more than the loop's for its scenarios. A trial that ran to the end
    in no more than that time has the rest of the group batched, else it runs as a loop (the
    trial is a whole chunk, the size the rest runs at, so its time per scenario is theirs).
    Returns whether it batched. Every result is a single run's or a batched one, equal within
    the solver tolerance, whichever way the choice goes (it depends on the machine's speed,
    never on the results)."""
    import time

    t0 = time.perf_counter()
    _chunks(st, idx[:PILOT_LOOP], vectors, tb, s, outputs, chunk, results, False)
    per_scenario = (time.perf_counter() - t0) / PILOT_LOOP
    trial = idx[PILOT_LOOP:PILOT_LOOP + chunk]
    t1 = time.perf_counter()
    checkpoint = Checkpoint(t1 + TRIAL_SHARE * per_scenario * len(idx), per_scenario * len(trial))
    _chunks(st, trial, vectors, tb, s, outputs, chunk, results, True, explicit, checkpoint)
    batched = not checkpoint.stopped and time.perf_counter() - t1 <= per_scenario * len(trial)
    _chunks(st, idx[PILOT_LOOP + len(trial):], vectors, tb, s, outputs, chunk, results, batched, explicit)
    return batched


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


def _run_chunk(st, P: np.ndarray, tb: dict, s: Settings, outputs, explicit: bool = False,
               checkpoint: Checkpoint | None = None) -> list[Result]:
    """The chunk's Results (P: (n_params, B)): batched (explicitly where ``explicit``), and singly
    those that fail in the batch or are not done where ``checkpoint`` stops it."""
    if explicit:
        batch = batch_explicit.ExplicitBatch(st, P, tb, s, outputs)
        batch.integrate(checkpoint)
        failed = batch.failed
    elif s.init != "steady" and len(st.states) and not st.reinit_relations and "latch" not in st.rel_ops:
        try:
            with np.errstate(all="ignore"):
                batch = _Batch(st, P, tb, s)
                batch.integrate(checkpoint)
            failed = batch.failed
        except (BlockFailure, np.linalg.LinAlgError):  # a loop or a step matrix fails: each runs singly
            batch, failed = None, np.ones(P.shape[1], dtype=bool)
    else:  # steady-state initialisation, state-free models, event actions (reinit) and latches (exact
        # friction: its event iteration needs the single run's, which keeps a mode whose crossing
        # function did not move; the lock-step one re-decides every relation): the single-run path
        batch, failed = None, np.ones(P.shape[1], dtype=bool)
    done = batch.results(np.flatnonzero(~failed), outputs) if batch is not None else {}
    return [done[b] if b in done else _single(st, P[:, b], tb, s, outputs) for b in range(P.shape[1])]


class _Rows:
    """P[:, idx] for the generated code, which reads single rows (``p[k]``), and only a few of
    them: a row with one value in every scenario of the chunk as that number (``fixed``: the
    generated code broadcasts numbers, and a product or branch of numbers is no array
    operation), any other gathered on its first read (P's own row where ``idx`` is None, every
    scenario); any other use gets the whole gather."""

    __slots__ = ("P", "idx", "rows")

    def __init__(self, P: np.ndarray, idx: np.ndarray | None, fixed: dict) -> None:
        self.P, self.idx, self.rows = P, idx, dict(fixed)

    @property
    def shape(self) -> tuple[int, int]:
        return self.P.shape[0], self.P.shape[1] if self.idx is None else self.idx.size

    def __array__(self, dtype=None, copy=None) -> np.ndarray:
        return np.asarray(self.P if self.idx is None else _cols(self.P, self.idx), dtype=dtype)

    def __getitem__(self, k):
        if not isinstance(k, (int, np.integer)):
            return np.asarray(self)[k]
        row = self.rows.get(k)
        if row is None:
            row = self.rows[k] = self.P[k] if self.idx is None else self.P[k][self.idx]
        return row


def _held(m: np.ndarray):
    """Modes (relations, scenarios) for the generated code: a relation in one mode in every
    scenario as that bool (its branch is then no array operation), the others as rows."""
    if not m.size:
        return m
    first = m[:, 0]
    same = (m == first[:, None]).all(axis=1)
    return [bool(f) if one else row for f, one, row in zip(first.tolist(), same.tolist(), m)]


def _row_sum(a: np.ndarray) -> np.ndarray:
    """a.sum(axis=0) of a few rows, as the row by row additions numpy's reduction over the first
    axis makes (the same bits), without its call overhead."""
    if a.shape[0] > 4:
        return a.sum(axis=0)
    out = a[0].copy()
    for row in a[1:]:
        out += row
    return out


def _cols(a: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """a[:, idx] for integer indices (np.take: numpy's fancy indexing behind a slice is several
    times slower on these (rows, scenarios) arrays)."""
    return np.take(a, idx, axis=1)


def _put_cols(a: np.ndarray, idx: np.ndarray, values: np.ndarray) -> None:
    """a[:, idx] = values, row by row (the same values; several times faster, as for _cols)."""
    for row, v in zip(a, values):
        row[idx] = v


def _step_inverses(J: np.ndarray, gh: np.ndarray) -> np.ndarray:
    """Inverses of the step matrices I - gh J (J: (B, n, n), gh: (B,)). For n <= 2 from the
    adjugate as a few array operations on contiguous (n, n, B) arrays, in the layout
    :func:`_apply` takes, C[j, i, b] = inverse[b, i, j] (LAPACK's call per matrix costs far more
    than the arithmetic of so small a matrix); a singular one gives non-finite entries, whose
    step is rejected. Else (B, n, n) by LU (numpy)."""
    n = J.shape[-1]
    if n > 2:
        return np.linalg.inv(np.eye(n)[None] - gh[:, None, None] * J)
    M = _EYE[n] - gh * J.T  # M[j, i, b] = (I - gh J)[b, i, j]
    if n == 1:
        return 1.0 / M
    a, b, c, d = M[0, 0], M[1, 0], M[0, 1], M[1, 1]
    det = a * d - b * c
    out = np.empty_like(M)
    np.divide(d, det, out=out[0, 0])
    np.divide(-b, det, out=out[1, 0])
    np.divide(-c, det, out=out[0, 1])
    np.divide(a, det, out=out[1, 1])
    return out


_EYE = {n: np.eye(n)[:, :, None] for n in (1, 2)}


def _apply(Mi: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Mi @ v per scenario on (n, B) vectors, Mi as :func:`_step_inverses` gives it: for n <= 2
    as the sum over j of column j times v[j] (the products and sums of np.einsum in its order,
    the same bits; a third of einsum's time, whose call overhead dominates so small a
    contraction), else by einsum."""
    if v.shape[0] > 2:
        return np.einsum("bij,jb->ib", Mi, v)
    out = Mi[0] * v[0]
    if v.shape[0] == 2:
        out += Mi[1] * v[1]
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
        self._p_for, self._p = None, None  # see _params
        same = np.flatnonzero(np.all(P == P[:, :1], axis=1)) if P.shape[1] else np.zeros(0, dtype=int)
        self._fixed = {int(k): P[k, 0] for k in same}  # rows with one value (np.float64) in every scenario
        f = st.fns
        self.n, self.B = len(st.states), P.shape[1]
        flat_g = f["guesses"](P, tb)
        self.g, k = [], 0
        for row in st.newton_start_params:
            self.g.append(np.stack([np.broadcast_to(np.asarray(v, float), (self.B,)) for v in flat_g[k:k + len(row)]]))
            k += len(row)
        self.grid = _grid(s)
        self.grid.flags.writeable = False  # shared by the Results of the chunk
        self.t = np.full(self.B, s.t_start)
        self.x = self._rows(f["initial"](P, tb), self.n, (self.B,))
        self.m = np.zeros((len(st.relations), self.B), dtype=bool)
        self.iteration = EventIteration(st.state_relations, [st.rel_ops[k] for k in st.state_relations])
        self._time_events()
        # a scenario whose start states miss a given init that sets no state (a mass's speed when
        # the wheel's angle is the state) needs the single run's consistent start, or its refusal
        self.failed = singular.any(axis=0) | ~batch_explicit.inits_hold(st, s, self.x, P, tb, self.m, self.g)
        self.done = np.zeros(self.B, dtype=bool)
        self.steps = np.zeros(self.B, dtype=int)
        self.J = np.zeros((self.B, self.n, self.n))
        self.affine = AffineRhs(st, P, tb)
        self.A = self.affine.matrices()  # the Jacobian's affine part, per scenario
        self.j_age = np.full(self.B, JAC_AGE)
        self.nfev = np.zeros(self.B)
        self.events: list[list[_Event]] = [[] for _ in range(self.B)]
        # the states the outputs read (None: all, as an array) are the only ones put on the grid
        self.used = batch_explicit.output_states(st)
        self.on_grid = np.arange(self.n) if self.used is None else self.used
        self.recorded: list[tuple] = []  # the accepted steps, for _fill

    # --- calls of the generated code for a subset of scenarios ---------------------------------

    _rows = staticmethod(stack_rows)

    def _g(self, idx, extra: int = 0):
        return [gk[(slice(None),) + (None,) * extra + (idx,)] for gk in self.g]

    def _params(self, idx) -> np.ndarray:
        """The parameters of scenarios idx for the generated code (:class:`_Rows`), kept while the
        same index array is asked for (the calls of one step)."""
        if idx is not self._p_for:
            self._p_for, self._p = idx, _Rows(self.P, None if idx.size == self.B else idx, self._fixed)
        return self._p

    def rhs(self, idx, t, x, m) -> np.ndarray:
        if idx.size == self.B:  # every scenario (idx is then arange(B)): no scatter
            self.nfev += 1
        else:
            self.nfev[idx] += 1
        return self.affine(idx, t, x, self._params(idx), m, self._g(idx))

    def crossings(self, idx, t, x, m) -> np.ndarray:
        return self._rows(self.st.fns["crossings"](t, x, self._params(idx), self.tb, m, self._g(idx)),
                          len(self.st.state_relations), (idx.size,))

    def jacobian(self, idx, t, x) -> np.ndarray:
        """(B, n, n) Jacobian: A(p) of the affine rows plus, for the rest's rows, the compiler's
        analytic derivatives where it has them, else finite differences of the rest alone from
        one broadcast call on (n, n, B) states."""
        st = self.st
        J = self.A[idx].copy()
        if st.analytic_jac:
            if st.jac_rows.size:
                vals = self._rows(st.fns["jac_rest"](t, x, self.P[:, idx], self.tb, self.m[:, idx], self._g(idx)),
                                  st.jac_rows.size, (idx.size,))
                for k, (r, c) in enumerate(zip(st.jac_rows, st.jac_cols)):
                    J[:, r, c] += vals[k]
            return J
        n = self.n
        d = _SQRT_EPS * np.maximum(np.abs(x), 1.0)
        X = np.repeat(x[:, None, :], n, axis=1)
        X[np.arange(n), np.arange(n), :] += d
        p, held = self._params(idx), _held(self.m[:, idx])
        # the parameters' and modes' rows (idx.size,) broadcast over the perturbations' axis
        F = self.affine.rest(t, X, p, held, self._g(idx, 1), (n, idx.size))
        F0 = self.affine.rest(t, x, p, held, self._g(idx), (idx.size,))
        self.nfev[idx] += 1
        J[:, st.rest_rows, :] += np.moveaxis((F - F0[:, None, :]) / d[None, :, :], 2, 0)
        return J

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

    def settle(self, idx, **known) -> None:
        """The event iteration of scenarios ``idx`` at their (t, x), the single run's
        (:class:`~sra_aug.sim.events.EventIteration`; ``known``: its skip, before, recheck);
        scenarios whose modes keep switching are marked failed."""
        if not self.st.state_relations or not idx.size:
            return
        m = self.m[:, idx]

        def crossings(cols):
            b = idx[cols]
            return self.crossings(b, self.t[b], self.x[:, b], m[:, cols])

        failed = self.iteration.settle(m, crossings, **known)
        self.m[:, idx] = m
        self.failed[idx[failed]] = True

    # --- the integration -------------------------------------------------------------------------

    def _inverse(self, J, h) -> np.ndarray:
        """Inverses of the step matrices I - gamma h J (:func:`_step_inverses`): once, then applied to
        both stages of every ROS2 step of that size (the full step and the two half steps share
        theirs)."""
        return _step_inverses(J, GAMMA * h)

    def _ros2(self, idx, t, x, f0, Mi, h, m):
        """One ROS2 step of size h (per scenario) from (t, x) with derivative f0 in modes m; Mi
        the inverse step matrices of that h."""
        k1 = _apply(Mi, f0)
        f1 = self.rhs(idx, t + h, x + h * k1, m)
        k2 = _apply(Mi, f1 - 2.0 * k1)
        return x + h * (1.5 * k1 + 0.5 * k2)

    def integrate(self, checkpoint: Checkpoint | None = None) -> None:
        """Integrate every scenario to t_end; those not done where ``checkpoint`` stops the batch
        are marked failed (the caller runs them singly)."""
        s = self.s
        t1 = s.t_end
        all_idx = np.arange(self.B)
        self.settle(all_idx)
        self.f = self.rhs(all_idx, self.t, self.x, self.m)
        self.h = self._first_step(self.x, self.f, t1 - s.t_start)
        while True:
            idx = np.flatnonzero(~self.done & ~self.failed)
            if not idx.size:
                return
            if checkpoint is not None and checkpoint.stop(lambda: np.mean((self.t - s.t_start) / (t1 - s.t_start))):
                self.failed[idx] = True
                return
            self._step(idx)

    def _first_step(self, x, f, span):
        """A starting step per scenario (as solve_ivp starts, and restarts after an event, so
        that a fast transient is resolved)."""
        s = self.s
        return dopri.first_step(x, f, span, s.rtol, s.atol, s.max_step)

    def _step(self, idx) -> None:
        s = self.s
        t, x, f0, m = self.t[idx], _cols(self.x, idx), _cols(self.f, idx), _cols(self.m, idx)
        stop = np.minimum(_cols(self.te, idx).min(axis=0, initial=np.inf), s.t_end)
        h = np.minimum(self.h[idx], stop - t)
        if s.max_step:
            h = np.minimum(h, s.max_step)
        hits = t + h * (1.0 + 1e-12) >= stop
        h = np.where(hits, stop - t, h)
        if self.st.analytic_jac and not self.st.jac_rows.size:  # J = A(p): no state enters it
            J = np.take(self.A, idx, axis=0)
        else:
            stale = self.j_age[idx] >= JAC_AGE
            if stale.any():
                fresh = np.flatnonzero(stale)
                self.J[idx[fresh]] = self.jacobian(idx[fresh], t[fresh], x[:, fresh])
                self.j_age[idx[fresh]] = 0
            self.j_age[idx] += 1
            J = np.take(self.J, idx, axis=0)
        full_inv, half_inv = self._inverse(J, h), self._inverse(J, 0.5 * h)
        held = _held(m)  # the modes for the generated code, the same for every call of the step
        big = self._ros2(idx, t, x, f0, full_inv, h, held)
        half = self._ros2(idx, t, x, f0, half_inv, 0.5 * h, held)
        fh = self.rhs(idx, t + 0.5 * h, half, held)
        # the same matrix for the full and both half steps: their difference is then the
        # pure h^2 error term that Richardson extrapolation cancels
        small = self._ros2(idx, t + 0.5 * h, half, fh, half_inv, 0.5 * h, held)
        # Richardson: the two half steps' error is (small - big)/3; adding it gives order 3 and
        # keeps L-stability (R(-inf) = 0 for both step sizes)
        delta = (small - big) / 3.0
        xn = small + delta
        sc = s.atol + s.rtol * np.maximum(np.abs(x), np.abs(xn))
        q = delta / sc
        q *= q
        err = np.sqrt(_row_sum(q) / self.n)  # the rms over the states, as np.mean's sum and division
        finite = np.isfinite(err)
        for row in np.isfinite(xn):
            finite &= row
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
        xa, xm, xb, ma = _cols(x, acc), _cols(half, acc), _cols(xn, acc), _cols(m, acc)
        tb_ = ta + ha
        held_a = held if acc.size == idx.size else _held(ma)
        fb = self.rhs(ia, tb_, xb, held_a)
        theta_e = self._locate(ia, ta, ha, xa, xm, xb, ma, held_a)
        crossed = theta_e < 1.0
        # the accepted part of each step: to its end, or to the scenario's event
        t_end_step = np.where(crossed, ta + theta_e * ha, tb_)
        u = self.used
        self._record(ia, ta, ha, *((xa, xm, xb) if u is None else (xa[u], xm[u], xb[u])), t_end_step,
                     ~crossed & (tb_ >= s.t_end), ma)
        if crossed.any():
            c = crossed
            self._state_event(ia[c], ta[c], ha[c], xa[:, c], xm[:, c], xb[:, c], theta_e[c])
        rest = ~crossed
        ir = ia[rest]
        kept = np.flatnonzero(rest)
        self.t[ir] = tb_[kept]
        _put_cols(self.x, ir, _cols(xb, kept))
        _put_cols(self.f, ir, _cols(fb, kept))
        at_stop = hits[acc][rest]
        self.done[ir[at_stop & (tb_[rest] >= s.t_end)]] = True
        self._time_event(ir[at_stop & (tb_[rest] < s.t_end)])

    @staticmethod
    def _interp(theta, xa, xm, xb):
        """Quadratic through the step's start, half-step and end solutions (theta in [0, 1]).

        Solution values only: a derivative at the start of a stiff step (just after a brake
        locks) would swing a Hermite interpolant far off the decayed solution."""
        u = 2 * theta - 1
        out = u * (theta - 1) * xa
        out += 4 * theta * (1 - theta) * xm
        out += theta * u * xb
        return out

    def _locate(self, ia, ta, ha, xa, xm, xb, ma, held) -> np.ndarray:
        """Per scenario, the step fraction of its first zero crossing (1.0 where none), bisected
        on the step's interpolant to 1e-13 of the time scale (ma: the step's modes, held: as
        :func:`_held` gives them)."""
        theta = np.ones(ia.size)
        if not self.st.state_relations:
            return theta
        sr = self.iteration.rows
        g = self.crossings(ia, ta + ha, xb, held)
        cross = np.where(ma[sr], g < 0, g > 0).any(axis=0)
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

    def _record(self, ia, ta, ha, xa, xm, xb, t_stop, closed, ma) -> None:
        """Keep an accepted step for the grid points of [ta, t_stop) (and t_end itself where the
        run ends here), with the modes it ran in (ma) and the states the outputs read (xa, xm, xb
        rows :attr:`on_grid`): :meth:`_fill` interpolates them all at once."""
        self.recorded.append((ia, ta, ha, xa, xm, xb, t_stop, closed, ma))

    def _fill(self) -> None:
        """XG (the states :attr:`on_grid`) and MG, (rows, B, grid points), at the grid points of
        every recorded step: the steps' quadratics, in blocks of RECORD_BLOCK points whose
        temporaries stay in the cache. The steps are taken scenario by scenario (a stable sort of
        the lock-step's order, which is each scenario's time order), so the points come in the
        order of the flat (scenario, grid point) axis; where every scenario covers the whole grid
        (no scenario failed; the steps of one scenario cover disjoint intervals), that order is
        the axis itself and each block is written as a slice, else scattered (NaN elsewhere)."""
        grid, B, G = self.grid, self.B, self.grid.size
        nr, nrel = self.on_grid.size, len(self.st.relations)
        if not self.recorded:
            self.XG, self.MG = np.full((nr, B, G), np.nan), np.zeros((nrel, B, G), dtype=bool)
            return
        ia, ta, ha, xa, xm, xb, t_stop, closed, m = (np.concatenate(part, axis=-1) for part in zip(*self.recorded))
        self.recorded = []
        order = np.argsort(ia, kind="stable")
        ia, ta, ha, t_stop, closed = ia[order], ta[order], ha[order], t_stop[order], closed[order]
        xa, xm, xb, m = _cols(xa, order), _cols(xm, order), _cols(xb, order), _cols(m, order)
        lo = np.searchsorted(grid, ta, side="left")
        hi = np.where(closed, np.searchsorted(grid, t_stop, side="right"), np.searchsorted(grid, t_stop, side="left"))
        counts = np.maximum(hi - lo, 0)
        total = int(counts.sum())
        steps = np.repeat(np.arange(ia.size), counts)
        points = np.arange(total) + np.repeat(lo - (np.cumsum(counts) - counts), counts)
        whole = total == B * G  # each (scenario, point) at most once: then each exactly once, in order
        XG = np.empty((nr, B * G)) if whole else np.full((nr, B * G), np.nan)
        MG = np.empty((nrel, B * G), dtype=bool) if whole else np.zeros((nrel, B * G), dtype=bool)
        for k in range(0, total, RECORD_BLOCK):
            who, gi = steps[k:k + RECORD_BLOCK], points[k:k + RECORD_BLOCK]
            theta = np.minimum(np.maximum((grid[gi] - ta[who]) / ha[who], 0.0), 1.0)
            values, modes = self._interp(theta, _cols(xa, who), _cols(xm, who), _cols(xb, who)), _cols(m, who)
            if whole:
                XG[:, k:k + who.size], MG[:, k:k + who.size] = values, modes
            else:
                at = ia[who] * G + gi  # (scenario, grid point) as one index of the flat axis
                _put_cols(XG, at, values)
                _put_cols(MG, at, modes)
        self.XG, self.MG = XG.reshape(nr, B, G), MG.reshape(nrel, B, G)

    def _state_event(self, ic, ta, ha, xa, xm, xb, theta) -> None:
        sr = self.iteration.rows
        te = ta + theta * ha
        xe = self._interp(theta, xa, xm, xb)
        g = self.crossings(ic, te, xe, self.m[:, ic])
        held = self.m[sr][:, ic]
        flip = np.where(held, g < 0, g > 0)
        # relations that crossed in the same step as the ones that fired, as the single run's
        prev = self.crossings(ic, ta, xa, self.m[:, ic])
        crossed = (self.iteration.wanted(prev, held) == held) & (self.iteration.wanted(g, held) != held)
        before = self.m[:, ic].copy()
        self.m[np.ix_(sr, ic)] = held ^ flip
        self.t[ic], self.x[:, ic] = te, xe
        self.settle(ic, skip=flip, before=g, recheck=crossed)
        logged = np.zeros_like(before)
        logged[sr] = flip
        self._after_event(ic, before, logged)

    def _time_event(self, ir) -> None:
        if not ir.size:
            return
        before = self.m[:, ir].copy()
        g = self.crossings(ir, self.t[ir], self.x[:, ir], before) if self.st.state_relations else None
        logged = np.zeros_like(before)
        for j, k in enumerate(self.st.time_relations):
            now = self.te[j, ir] <= self.t[ir]
            if now.any():
                self.m[k, ir[now]] = self.rising[j, ir[now]]
                self.te[j, ir[now]] = np.inf
                logged[k] = now
        self.settle(ir, before=g)
        self._after_event(ir, before, logged)

    def _after_event(self, ic, before, logged) -> None:
        """Log the event of each scenario, and restart its derivative and step in the new modes."""
        # one row per scenario of each (copied once for all of them)
        rows = zip(self.t[ic].tolist(), self.x[:, ic].T, before.T, self.m[:, ic].T, logged.T)
        for b, (t, x, was, now, flipped) in zip(ic.tolist(), rows):
            self.events[b].append(_Event(t, x, was, now, flipped))
            if len(self.events[b]) > MAX_EVENTS:
                self.failed[b] = True
        self.f[:, ic] = self.rhs(ic, self.t[ic], self.x[:, ic], self.m[:, ic])
        self.h[ic] = self._first_step(self.x[:, ic], self.f[:, ic], self.s.t_end - self.t[ic])
        self.j_age[ic] = JAC_AGE

    # --- results ---------------------------------------------------------------------------------

    def results(self, which: np.ndarray, outputs) -> dict[int, Result]:
        """The Results of scenarios ``which``: the output grid plus both sides of every event, as
        a single run's. The outputs are evaluated in two calls for all of them: on the common
        grid (n, scenarios, points), and at every scenario's events side by side; the scenarios
        with as many events, and as many grid points left beside them, are merged as one array
        (:func:`_merge`) whose rows the Results share."""
        st, grid = self.st, self.grid
        if not which.size:
            return {}
        names = list(outputs) if outputs else list(st.output_names)
        pick = [st.output_names.index(n) for n in names]
        self._fill()
        every = which.size == self.B  # the states themselves, not a copy of them all
        XG = self.XG if every else self.XG[:, which]
        if self.used is not None:  # the outputs read these states only, as x[i]
            rows: list = [0.0] * self.n
            for j, r in enumerate(self.used):
                rows[r] = XG[j]
            XG = rows
        on_grid = self._outputs(grid[None, :], XG, self.MG if every else self.MG[:, which], which[:, None], pick)
        counts = np.array([2 * len(self.events[b]) for b in which])
        first = np.cumsum(counts) - counts  # each scenario's first column of the events' outputs
        evs = [e for b in which for e in self.events[b]]
        te = np.array([e.t for e in evs for _ in (0, 1)])
        if evs:
            xe = np.stack([e.x for e in evs for _ in (0, 1)], axis=1)
            me = np.stack([m for e in evs for m in (e.before, e.after)], axis=1)
            at_events = self._outputs(te, xe, me, np.repeat(which, counts), pick)
        rounded = np.round(grid, 15)
        merged: dict[int, tuple[np.ndarray, list[np.ndarray]]] = {}
        for ne in np.unique(counts):
            cols = np.flatnonzero(counts == ne)
            if not ne:
                for c in cols:
                    merged[c] = (grid, [v[c] for v in on_grid])
                continue
            at = first[cols][:, None] + np.arange(ne)[None, :]
            keep = _off_events(rounded, np.round(te[at], 15))
            n_kept = keep.sum(axis=1)
            for kept in np.unique(n_kept):
                rows = np.flatnonzero(n_kept == kept)
                tt, values = _merge(grid, keep[rows], te[at[rows]], [v[cols[rows]] for v in on_grid],
                                    [v[at[rows]] for v in at_events])
                for r, c in enumerate(cols[rows]):
                    merged[c] = (tt[r], [v[r] for v in values])
        out = {}
        texts: dict[bytes, list[str]] = {}  # an event's messages, by what it flipped to what

        def said(e: _Event) -> list[str]:
            key = e.logged.tobytes() + e.after.tobytes()
            if key not in texts:
                texts[key] = [f"{st.relations[r]} became {bool(e.after[r])}" for r in np.flatnonzero(e.logged)]
            return texts[key]

        for col, b in enumerate(which):
            tt, values = merged[col]
            messages = [(e.t, text) for e in self.events[b] for text in said(e)]
            out[int(b)] = Result(tt, dict(zip(names, values)), status="ok", events=messages,
                                 stats={"nfev": float(self.nfev[b]), "n_events": float(len(messages)),
                                        "n_states": float(self.n), "steps": float(self.steps[b]), "batched": 1.0})
        return out

    def _outputs(self, t, X, M, cols, pick) -> list[np.ndarray]:
        """The outputs ``pick`` at times t for states X and modes M whose trailing axes are those of
        ``cols`` (the scenarios' indices, broadcast against t)."""
        shape = np.broadcast_shapes(np.shape(t), np.shape(cols))
        g = [gk[(slice(None),) + (cols,)] for gk in self.g]
        vals = self.st.fns["outputs"](t, X, self.P[:, cols], self.tb, M, g)
        return [np.array(np.broadcast_to(np.asarray(vals[i], dtype=float), shape)) for i in pick]


def _off_events(rounded: np.ndarray, at: np.ndarray) -> np.ndarray:
    """(rows, grid points) whether each (rounded, sorted) grid point is at none of its row's
    (rounded) event times ``at`` (rows, events): the grid points equal to each, found by search."""
    keep = np.ones((at.shape[0], rounded.size), dtype=bool)
    lo, hi = np.searchsorted(rounded, at, side="left"), np.searchsorted(rounded, at, side="right")
    rows = np.broadcast_to(np.arange(at.shape[0])[:, None], at.shape)
    for d in range(int((hi - lo).max(initial=0))):  # grid points equal to an event: 0 or 1 each
        hit = lo + d < hi
        keep[rows[hit], (lo + d)[hit]] = False
    return keep


def _merge(grid, keep, te, on_grid, at_events):
    """Time and outputs of scenarios with as many events and kept grid points (rows): the grid
    points ``keep`` (those not at an event) and both sides of every event, stably sorted by time.

    A row's events come in time order (each at its scenario's time, which only moves on), so the
    sort only puts each event after the kept grid points at or before it: the events' columns
    are known and the grid points fill the others in order, without sorting the rows."""
    rows, ne = te.shape
    kept = np.cumsum(keep, axis=1)  # kept grid points up to each point
    before = np.searchsorted(grid, te, side="right")  # grid points at or before each event
    column = np.where(before > 0, np.take_along_axis(kept, np.maximum(before - 1, 0), axis=1), 0) + np.arange(ne)
    is_grid = np.ones((rows, int(kept[0, -1]) + ne), dtype=bool)
    np.put_along_axis(is_grid, column, False, axis=1)
    is_event = ~is_grid

    def merged(on_grid_values, event_values):
        out = np.empty(is_grid.shape)
        out[is_grid] = on_grid_values[keep]
        out[is_event] = event_values.ravel()
        return out

    return merged(np.broadcast_to(grid, keep.shape), te), [merged(g, e) for g, e in zip(on_grid, at_events)]
