"""Source stepping (homotopy) for the algebraic loops at the start of a run.

Newton on a nonlinear loop starts from the start values. Where they are far from the solution
(an exponential diode behind a 50 V source, started at 0 A, has exp(1250) in its residual), the
damped Newton of :mod:`sra_aug.sim.runtime` fails. Then the sources are stepped, as Modelica
tools and SPICE do: the magnitude parameters of every source component (``Structure.source_params``,
chosen in compile.py) are scaled by lambda from 0 (a dead network, whose solution is at hand) to
1, each loop's solution at one lambda starting Newton at the next; a step that fails is halved,
one that succeeds doubles the next.
"""

from __future__ import annotations

import numpy as np

from sra_aug.sim.runtime import BlockFailure

FIRST_STEP = 0.25
SMALLEST_STEP = 1e-4


def evaluate_all(run, t: float, x: np.ndarray) -> None:
    """Solve every algebraic block once at the scalar point (t, x): each Newton block keeps its
    solution as its next start value."""
    st = run.st
    if run.n:
        run.rhs(t, x)
    st.fns["crossings"](t, x, run.p, run.tb, run.m, run.g)
    st.fns["outputs"](t, x, run.p, run.tb, run.m, run.g)


def prime(make_run, run, p: np.ndarray, tb: dict, t: float, x: np.ndarray) -> None:
    """Make run's Newton start values solve the loops at (t, x), by source stepping if plain
    Newton fails; ``make_run(p, tb)`` builds a run for scaled parameters. Raises the
    :class:`BlockFailure` of the loop that fails where even stepping finds no way."""
    try:
        evaluate_all(run, t, x)
        return
    except BlockFailure as err:
        failure = err
    idx = np.asarray(run.st.source_params, dtype=int)
    if not idx.size:
        raise failure
    g = [gi.copy() for gi in run.g]

    def solved(lam: float):
        q = np.array(p, dtype=float)
        q[idx] *= lam
        trial = make_run(q, tb)
        trial.m[:] = run.m
        trial.g[:] = [gi.copy() for gi in g]
        try:
            evaluate_all(trial, t, x)
        except BlockFailure:
            return None
        return trial.g

    first = solved(0.0)
    if first is None:
        raise failure
    g, lam, step = first, 0.0, FIRST_STEP
    while lam < 1.0:
        target = min(1.0, lam + step)
        found = solved(target)
        if found is None:
            step *= 0.5
            if step < SMALLEST_STEP:
                raise failure
            continue
        g, lam, step = found, target, 2.0 * step
    run.g[:] = g
