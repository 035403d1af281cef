"""Batched explicit integration of a non-stiff, event-free structure (:mod:`sra_aug.sim.dopri`).

A sweep of a structure without relations, loops or event actions (a chain of masses, a linear
filter) whose stiffness index at the start is below the explicit limit
(:data:`sra_aug.sim.stiffness.STIFFNESS_LIMIT`) integrates its chunk with Dormand-Prince 5(4):
no Jacobian, no factorisation, six right-hand-side evaluations per step for the whole chunk.

The right-hand side is the compiler's affine split ``A(p) x + b0(p) + rest(t, x, p)`` on the
(n, B) states (:class:`sra_aug.sim.affine_rhs.AffineRhs`). Outputs are evaluated at the grid
points from the steps that contain them, gathered and evaluated in bulk (only the states the
outputs read are interpolated), so the chunk never stores its states on the grid.
"""

from __future__ import annotations

import re

import numpy as np

from sra_aug.sim import dopri, stiffness
from sra_aug.sim.affine_rhs import AffineRhs, stack_rows
from sra_aug.sim.result import Result
from sra_aug.sim.solve import INIT_TOL, Settings, _grid, bind_parameters

#: right-hand-side evaluations per scenario before the explicit batch gives it up as stiff (it is
#: then re-run singly, where the stiffness probe and the budget of solve.py decide)
EVALUATION_BUDGET = stiffness.EXPLICIT_BUDGET
_STATE_REF = re.compile(r"(?<![\w.\]])x\[(\d+)\]")
_BARE_X = re.compile(r"(?<![\w.\]])x(?!\w)")


def inits_hold(st, s: Settings, x: np.ndarray, P: np.ndarray, tb: dict, m: np.ndarray, g: list) -> np.ndarray:
    """(B,) whether each scenario's start states satisfy its initial equations var = var.start
    (those that set no state; where they fail the scenario needs the single run's consistent start)."""
    B = x.shape[1]
    if not st.init_names:
        return np.ones(B, dtype=bool)
    r = stack_rows(st.fns["init_residuals"](s.t_start, x, P, tb, m, g), len(st.init_names), (B,))
    starts = P[[st.param_names.index(f"{n}.start") for n in st.init_names]]
    return np.all(np.abs(r) <= INIT_TOL * (1.0 + np.abs(starts)), axis=0)


def eligible(st, s: Settings) -> bool:
    """Whether the structure can take the explicit batch: states, no relations (events), no
    nonlinear loops, no event actions, a plain start, and no implicit method asked for."""
    return (bool(st.states) and not st.relations and not st.n_newton and not st.reinit_relations
            and s.init != "steady" and s.method in ("auto", "RK45"))


def not_stiff(st, P: np.ndarray, tb: dict, s: Settings) -> bool:
    """The stiffness probe of the single run (spectral radius times the horizon at the start
    values) for the chunk's first and last scenarios: explicit only where both are not stiff."""
    from sra_aug.sim.solve import _Run

    for b in {0, P.shape[1] - 1}:
        run = _Run(st, P[:, b], tb)
        x0 = np.array(st.fns["initial"](P[:, b], tb), dtype=float).reshape(run.n)
        with np.errstate(all="ignore"):
            rho = stiffness.spectral_radius(run.rhs, run.jac(), run.n, s.t_start, x0)
        if not np.isfinite(rho) or rho * (s.t_end - s.t_start) > stiffness.STIFFNESS_LIMIT:
            return False
    return True


def output_states(st) -> np.ndarray | None:
    """The states that the generated ``outputs`` function reads, where it reads them only as
    ``x[i]`` (the code generator's name of state i, sim.stages): only these are interpolated at
    the output points, and handed over as a list. None where it uses ``x`` otherwise."""
    src = st.source
    start = src.index("\n", src.index("def outputs("))
    end = src.find("\ndef ", start)
    body = src[start:end if end >= 0 else len(src)]
    if _BARE_X.search(_STATE_REF.sub("", body)):
        return None
    return np.array(sorted({int(i) for i in _STATE_REF.findall(body)}), dtype=int)


class ExplicitBatch:
    """The chunk's scenarios (P: (n_params, B)) integrated together by :func:`dopri.integrate`;
    the same interface as the Rosenbrock batch of :mod:`sra_aug.sim.batch` (``failed``,
    ``integrate``, ``results``, ``t`` the time each scenario reached)."""

    def __init__(self, st, P: np.ndarray, tb: dict, s: Settings, outputs) -> None:
        P, singular = bind_parameters(st, P, tb)
        self.st, self.P, self.tb, self.s = st, P, tb, s
        self.n, self.B = len(st.states), P.shape[1]
        self.grid = _grid(s)
        self.grid.flags.writeable = False  # shared by the Results of the chunk
        self.m0 = np.zeros((0, self.B), dtype=bool)
        self.x0 = stack_rows(st.fns["initial"](P, tb), self.n, (self.B,))
        self.failed = singular.any(axis=0) | ~inits_hold(st, s, self.x0, P, tb, self.m0, [])
        self.names = list(outputs) if outputs else list(st.output_names)
        self.pick = [st.output_names.index(n) for n in self.names]
        self.values = np.full((len(self.pick), self.B, self.grid.size), np.nan)
        used = output_states(st)
        self.as_list = used is not None
        self.rows = used if used is not None else np.arange(self.n)
        self.affine = AffineRhs(st, P, tb)
        self.outcome = None

    def rhs(self, cols: np.ndarray, t: np.ndarray, x: np.ndarray) -> np.ndarray:
        # the rest's parameters and modes are those of cols (none copied where every column runs
        # or no row is left to the rest)
        narrow = cols.size != self.B and self.st.rest_rows.size
        p, m = (self.P[:, cols], self.m0[:, cols]) if narrow else (self.P, self.m0)
        return self.affine(cols, t, x, p, m, [])

    def _record(self, cols: np.ndarray, t: np.ndarray, xr: np.ndarray) -> None:
        """Evaluate the outputs at the points (cols, t) with recorded states xr (the points of a
        column together): laid out as (scenario, slot) with the chunk's parameters broadcast, so
        that none are copied; the states the outputs read are a list of those arrays."""
        starts = np.flatnonzero(np.r_[True, cols[1:] != cols[:-1]])
        counts = np.diff(np.r_[starts, cols.size])
        slot = np.arange(cols.size) - np.repeat(starts, counts)
        shape = (self.B, int(counts.max()))
        tt = np.full(shape, self.s.t_start)
        tt[cols, slot] = t
        if self.as_list:
            x: list | np.ndarray = [0.0] * self.n
            for j, r in enumerate(self.rows):
                x[r] = np.zeros(shape)
                x[r][cols, slot] = xr[j]
        else:
            x = np.zeros((self.n,) + shape)
            x[:, cols, slot] = xr
        vals = self.st.fns["outputs"](tt, x, self.P[:, :, None], self.tb, self.m0[:, :, None], [])
        gi = np.searchsorted(self.grid, t)
        for row, i in enumerate(self.pick):
            self.values[row, cols, gi] = np.broadcast_to(np.asarray(vals[i], dtype=float), shape)[cols, slot]

    def integrate(self, checkpoint=None) -> None:
        """Integrate the scenarios that have not failed; those over the evaluation budget, or not
        done where ``checkpoint`` (:class:`sra_aug.sim.batch.Checkpoint`) stops the batch, are
        marked failed."""
        go = np.flatnonzero(~self.failed)
        s = self.s
        with np.errstate(all="ignore"):
            out = dopri.integrate(lambda c, t, x: self.rhs(go[c], t, x), self.x0[:, go], s.t_start, s.t_end,
                                  self.grid, lambda c, t, x: self._record(go[c], t, x), rtol=s.rtol, atol=s.atol,
                                  max_step=s.max_step, max_steps=EVALUATION_BUDGET // 6, rows=self.rows,
                                  stop=None if checkpoint is None else checkpoint.stop)
        self.failed[go[out.failed]] = True
        self.t = np.full(self.B, s.t_start)
        self.t[go] = out.t
        self.nfev, self.steps = np.zeros(self.B), np.zeros(self.B)
        self.nfev[go], self.steps[go] = out.nfev, out.steps

    def results(self, which: np.ndarray, outputs) -> dict[int, Result]:
        """The Results of scenarios ``which`` on the output grid."""
        out = {}
        for b in which:
            values = {name: self.values[i, b] for i, name in enumerate(self.names)}
            out[int(b)] = Result(self.grid, values, status="ok",
                                 stats={"nfev": float(self.nfev[b]), "n_events": 0.0, "n_states": float(self.n),
                                        "steps": float(self.steps[b]), "batched": 1.0},
                                 solver={"requested": self.s.method, "method": "RK45 (batched)",
                                         "reason": "no events, not stiff at the start: Dormand-Prince 5(4) on the batch"})
        return out
