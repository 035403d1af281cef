"""Evaluation of generated functions along a trajectory with continuation of the Newton starts.

The output grid of a segment is evaluated in one batched call, every nonlinear loop starting
from one start value (the runtime continues unconverged grid points from converged neighbours).
Where the solution moves too fast between grid points for that (a capacitor charged through a
diode in a tenth of the output interval: the diode's exponent changes by hundreds between two
points), the grid is walked point by point in time order, each point's loops starting from the
previous point's solution, and a point that fails from there is reached by bisecting the time
interval to it along the trajectory (the states' dense output), which the integrator resolved.
"""

from __future__ import annotations

import numpy as np

from sra_aug.sim.runtime import BlockFailure

#: bisections of one output interval before a loop counts as unsolvable there
MAX_DEPTH = 16


class Tracker:
    """Scalar evaluations of ``run.st.fns[name]`` at times in order, with the states from
    ``states(t)`` and the modes ``m``; each starts from the last point's loop solutions."""

    def __init__(self, run, name: str, m, states, g_start: list | None = None) -> None:
        self.run, self.fn, self.m, self.states = run, run.st.fns[name], m, states
        self.last: float | None = None
        self.g_start = g_start  # the loops' solutions where the walk starts (the initial point)

    def _call(self, t):
        run = self.run
        return self.fn(t, self.states(t), run.p, run.tb, self.m, run.g)

    def at(self, t: float) -> list:
        """The function's values at t; raises the BlockFailure of a loop that no bisection solves."""
        if self.last is None and self.g_start is not None:
            self.run.g[:] = [g.copy() for g in self.g_start]
        out = self._reach(float(t), self.last, 0)
        self.last = float(t)
        return out

    def _reach(self, t: float, prev: float | None, depth: int) -> list:
        try:
            return self._call(t)
        except BlockFailure:
            if prev is None or depth >= MAX_DEPTH or prev == t:
                raise
        mid = 0.5 * (prev + t)
        self._reach(mid, prev, depth + 1)
        return self._reach(t, mid, depth + 1)


def evaluate(run, name: str, tt: np.ndarray, states, m, tracker: Tracker | None = None) -> list:
    """``run.st.fns[name]`` on the times tt: batched, else point by point with continuation
    (``tracker`` carries the last solved point from an earlier call). Each value has tt's shape."""
    fn = run.st.fns[name]
    try:
        vals = fn(tt, states(tt), run.p, run.tb, m, run.g)
        return [np.broadcast_to(np.asarray(v, dtype=float), tt.shape) for v in vals]
    except BlockFailure:
        pass
    tr = tracker if tracker is not None else Tracker(run, name, m, states)
    tr.m, tr.states = m, states
    rows = [tr.at(t) for t in tt]
    return [np.array([float(np.asarray(r[i])) for r in rows]) for i in range(len(rows[0]))] if rows else []
