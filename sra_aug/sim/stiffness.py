"""Automatic solver choice (``solver: auto``): a stiffness probe at the start of the run.

An explicit Runge-Kutta method is stable only for steps h with h*|lambda| inside its stability
region (about 3.3 for RK45 and 6 for DOP853 on the negative real axis) for every eigenvalue
lambda of the Jacobian. Over a horizon T it therefore needs at least about rho*T/6 steps, where
rho is the spectral radius, whether or not the accuracy needs them; an implicit method (BDF)
does not, but pays a Newton iteration and sparse LU factorisations for every step. The probe
estimates ``rho*T`` (the *stiffness index*) at the start values and picks:

- explicit (DOP853 for tight tolerances, RK45 for loose ones) when ``rho*T <= STIFFNESS_LIMIT``:
  the stability bound then allows steps the accuracy needs anyway;
- BDF otherwise.

A model of at least :data:`CVODE_MIN_STATES` states without nonlinear loops gets CVODE where
scikit-sundae is installed (:mod:`sra_aug.sim.sundials`: multistep methods in C with a band or
sparse LU, faster than every scipy method on the larger examples and the chains), with the same
probe picking its method: Adams (orders 1-12, Newton on the same LU) where ``rho*T <=``
:data:`ADAMS_LIMIT`, BDF (orders 1-4) above. Non-stiff, Adams's higher orders take fewer steps
(the chains of 10/100/1000 masses at rho*T = 200: 0.42-0.48x BDF's evaluations at the same
tolerances, and a fifth to a tenth of its error; the oscillators at 612: 0.63x); stiff, the
accuracy asks for fewer steps than Adams's stability allows (the vehicles at 2100-2400:
1.35-1.6x BDF's evaluations). A CVODE Adams segment past the explicit methods' evaluation
budget is redone with CVODE BDF. Otherwise, a model of at most
:data:`SWITCHING_LIMIT` states gets LSODA instead, which makes this choice
itself at every step (Adams while non-stiff, BDF once stiffness is detected) with a dense
Jacobian, cheap at that size; measured on the bundled examples and the 10-mass chain it is the
fastest of scipy's methods on every one (benchmarks/bench_solvers.py). Above that size its dense
LU loses: the 200-state chain takes 0.12 s with LSODA and 0.05 s with DOP853.

The probe looks at t0 only; a model that becomes stiff later (a brake engaging) is caught by the
evaluation budget of an explicit run (:data:`EXPLICIT_BUDGET`): the integration of that segment
is repeated with BDF and the run stays implicit (see :mod:`sra_aug.sim.solve`).

rho comes from the eigenvalues of the dense Jacobian for small models (up to
:data:`DENSE_EIG_LIMIT` states, :data:`CVODE_DENSE_EIG_LIMIT` for CVODE's choice), and from
power iteration on Jacobian-vector products for large ones (the analytic sparse Jacobian where
the compiler has one, else finite-difference directional derivatives): an order of magnitude is all it needs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: models up to this many states are integrated by LSODA, whose own switching picks the method
SWITCHING_LIMIT = 64
#: models of at least this many states without nonlinear loops get CVODE where scikit-sundae is
#: installed (its BDF in C with a band or sparse LU, :mod:`sra_aug.sim.sundials`): measured, LSODA
#: is faster on the 1- and 2-state examples, CVODE from the 6-state oscillators up
CVODE_MIN_STATES = 6
#: rho*T up to which CVODE runs Adams rather than BDF (measured: Adams wins at 200 and 612, loses
#: at 2100-2400)
ADAMS_LIMIT = 1000.0
#: rho*T up to which an explicit method is chosen (about 2*rho*T evaluations for stability alone)
STIFFNESS_LIMIT = 2000.0
#: models with at most this many states get the exact eigenvalues of their dense Jacobian
DENSE_EIG_LIMIT = 200
#: the same for CVODE's choice between Adams and BDF, where the probe is part of a faster run (the
#: eigenvalues of the 200-state chain: 20-50 ms, longer than its CVODE run)
CVODE_DENSE_EIG_LIMIT = 64
POWER_ITERATIONS = 40
#: right-hand-side evaluations of one explicit segment beyond which it is redone with BDF:
#: at least this many, or 20 times the stability estimate of the segment
EXPLICIT_BUDGET = 20_000
#: tolerance (rtol) below which the 8th-order DOP853 is chosen over the 5th-order RK45
HIGH_ORDER_RTOL = 1e-4


@dataclass
class Choice:
    """The method the probe picked, what was asked for, and why (for --json and --emit)."""

    method: str
    requested: str
    reason: str
    spectral_radius: float | None = None
    stiffness: float | None = None
    #: CVODE's linear multistep method: "BDF" or "Adams"
    lmm: str = "BDF"

    def as_dict(self) -> dict:
        out = {"requested": self.requested, "method": self.method, "reason": self.reason,
               "spectral_radius": self.spectral_radius, "stiffness_index": self.stiffness}
        if self.method == "CVODE":
            out["cvode_method"] = self.lmm
        return out


def choose(rhs, jac, n: int, t: float, x: np.ndarray, span: float, rtol: float, loops: bool = False,
           cvode: bool = False) -> Choice:
    """The solver for a run of length ``span`` from (t, x). ``rhs(t, x)`` is the right-hand side,
    ``jac`` the Jacobian (a matrix, a callable ``jac(t, x)``, or None for finite differences);
    ``loops``: the model has nonlinear algebraic loops (solved by Newton inside the right-hand side).

    LSODA is not chosen for a model with loops: where a trial step leaves a loop's reach the
    right-hand side answers NaN, which scipy's own methods treat as a rejected step (they retry
    shorter) but LSODA's error test lets through.

    ``cvode``: CVODE may be chosen (installed, and the model has no nonlinear loops, whose NaN
    answers to out-of-reach trial states CVODE cannot take as a rejected step)."""
    if n == 0:
        return Choice(_explicit(rtol), "auto", "no states")
    if cvode and n >= CVODE_MIN_STATES:
        return _cvode(rhs, jac, n, t, x, span)
    if n <= SWITCHING_LIMIT and not loops:
        return Choice("LSODA", "auto", f"{n} states <= {SWITCHING_LIMIT}: LSODA, which switches between Adams "
                      "(non-stiff) and BDF (stiff) by itself, with a dense Jacobian")
    rho = spectral_radius(rhs, jac, n, t, x)
    if not np.isfinite(rho):
        return Choice("BDF", "auto", "the Jacobian at the start is not finite", None, None)
    index = rho * span
    explicit = _explicit(rtol)
    if index <= STIFFNESS_LIMIT:
        why = (f"not stiff: spectral radius {rho:.3g} 1/s times the horizon {span:.3g} s = {index:.3g} "
               f"<= {STIFFNESS_LIMIT:g}; {explicit} (explicit)")
        return Choice(explicit, "auto", why, rho, index)
    why = (f"stiff: spectral radius {rho:.3g} 1/s times the horizon {span:.3g} s = {index:.3g} "
           f"> {STIFFNESS_LIMIT:g}; BDF (implicit)")
    return Choice("BDF", "auto", why, rho, index)


def _cvode(rhs, jac, n: int, t: float, x: np.ndarray, span: float) -> Choice:
    """CVODE, with Adams where the probe finds the run non-stiff (``rho*T <= ADAMS_LIMIT``), else BDF."""
    rho = spectral_radius(rhs, jac, n, t, x, CVODE_DENSE_EIG_LIMIT)
    if not np.isfinite(rho):
        lmm, rho, index, probe = "BDF", None, None, "the Jacobian at the start is not finite"
    else:
        index = rho * span
        lmm = "Adams" if index <= ADAMS_LIMIT else "BDF"
        probe = (f"spectral radius {rho:.3g} 1/s times the horizon {span:.3g} s = {index:.3g} "
                 f"{'<=' if lmm == 'Adams' else '>'} {ADAMS_LIMIT:g}")
    why = (f"{n} states >= {CVODE_MIN_STATES}, no nonlinear loops: CVODE (SUNDIALS {lmm} in C, a band, sparse or "
           f"dense LU on the analytic Jacobian, a tenth of the tolerances; {probe})")
    return Choice("CVODE", "auto", why, rho, index, lmm)


def explicit_budget(choice: Choice, span: float) -> int:
    """Evaluations an explicit segment of length ``span`` may take before it is redone with BDF."""
    rho = choice.spectral_radius or 0.0
    return int(max(EXPLICIT_BUDGET, 20 * 2 * rho * span))


def _explicit(rtol: float) -> str:
    return "DOP853" if rtol < HIGH_ORDER_RTOL else "RK45"


def spectral_radius(rhs, jac, n: int, t: float, x: np.ndarray, dense_limit: int = DENSE_EIG_LIMIT) -> float:
    """An estimate of the largest |eigenvalue| of the Jacobian at (t, x): exact up to
    ``dense_limit`` states, else by power iteration."""
    j = jac(t, x) if callable(jac) else jac
    if n <= dense_limit:
        a = _dense_jacobian(rhs, j, n, t, x)
        if not np.all(np.isfinite(a)):
            return float("inf")
        return float(np.max(np.abs(np.linalg.eigvals(a)))) if n else 0.0
    if j is not None:
        matvec = lambda v: j @ v  # noqa: E731
    else:
        f0 = np.asarray(rhs(t, x), dtype=float)
        scale = np.sqrt(np.finfo(float).eps) * (1.0 + np.linalg.norm(x))

        def matvec(v):
            return (np.asarray(rhs(t, x + scale * v), dtype=float) - f0) / scale
    return _power(matvec, n)


def _dense_jacobian(rhs, j, n: int, t: float, x: np.ndarray) -> np.ndarray:
    if j is not None:
        return j.toarray() if hasattr(j, "toarray") else np.asarray(j, dtype=float)
    f0 = np.asarray(rhs(t, x), dtype=float)
    a = np.empty((n, n))
    for k in range(n):
        h = np.sqrt(np.finfo(float).eps) * max(1.0, abs(x[k]))
        xk = x.copy()
        xk[k] += h
        a[:, k] = (np.asarray(rhs(t, xk), dtype=float) - f0) / h
    return a


def _power(matvec, n: int) -> float:
    """Power iteration from a fixed pseudo-random start: the geometric mean growth per product
    over the second half of the iterations (a complex dominant pair makes the norm oscillate,
    the mean still has its modulus)."""
    v = np.random.default_rng(0).standard_normal(n)
    v /= np.linalg.norm(v)
    logs = []
    for _ in range(POWER_ITERATIONS):
        w = np.asarray(matvec(v), dtype=float)
        norm = float(np.linalg.norm(w))
        if not np.isfinite(norm):
            return float("inf")
        if norm == 0.0:
            return 0.0 if not logs else float(np.exp(np.mean(logs)))
        logs.append(np.log(norm))
        v = w / norm
    return float(np.exp(np.mean(logs[len(logs) // 2:])))
