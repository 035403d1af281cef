"""Chain of N masses with springs and dampers: sra against a hand-written numpy right-hand side.

The same equations, tolerances, start values and output grid on both sides. sra runs its
default (``solver: auto``: LSODA up to 64 states, else the stiffness probe's choice; the
method is in the row) and, as a control, scipy BDF; the hand-written model runs scipy BDF with
its analytic sparse Jacobian (the baseline of the ratios). ``max_abs_diff`` is the largest
difference of the last mass's position between sra's default and the baseline (both at
rtol 1e-6 on a 0.1 m displacement). Compile time is measured with an empty structure cache.
"""

from __future__ import annotations

import time

import numpy as np

M, C, D, T_END, S0 = 1.0, 100.0, 0.5, 10.0, 0.1
RTOL, ATOL = 1e-6, 1e-8
SIZES = (10, 100, 1000)
BIG = (10_000,)


def chain_model(n: int):
    """fixed -| spring || damper |- M0 -| spring || damper |- M1 ... M(n-1) (last one displaced by S0)."""
    from sra_aug.library import registry
    from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel

    reg = registry()

    def comp(name, t, params=None, init=None):
        return ResolvedComponent(name, reg[t], dict(params or {}), {}, dict(init or {}))

    cs = [comp("fixed", "translational.Fixed")]
    nodes = []
    prev = ("fixed", "flange")
    for i in range(n):
        cs += [comp(f"S{i}", "translational.Spring", {"c": C}), comp(f"D{i}", "translational.Damper", {"d": D}),
               comp(f"M{i}", "translational.Mass", {"m": M}, {"s": S0 if i == n - 1 else 0.0})]
        nodes.append([prev, (f"S{i}", "flange_a"), (f"D{i}", "flange_a")])
        nodes.append([(f"S{i}", "flange_b"), (f"D{i}", "flange_b"), (f"M{i}", "flange_a")])
        prev = (f"M{i}", "flange_b")
    return ResolvedModel(f"chain{n}", {c.name: c for c in cs}, nodes, [f"M{n - 1}.s"],
                         ResolvedExperiment(t_end=T_END, rtol=RTOL, atol=ATOL))


def hand_written(n: int):
    """x = [s_0..s_{n-1}, v_0..v_{n-1}]; link i joins mass i-1 (the wall for i = 0) to mass i."""
    from scipy.sparse import diags, bmat, identity

    def rhs(t, x):
        s, v = x[:n], x[n:]
        ds = np.diff(s, prepend=0.0)
        dv = np.diff(v, prepend=0.0)
        f = C * ds + D * dv                     # force in link i
        a = (f - np.append(f[1:], 0.0)) / M     # pulled back by link i, forward by link i+1
        return np.concatenate([v, -a])

    # d a_i / d s_j of the same tridiagonal shape for positions and speeds
    main = np.full(n, 2.0)
    main[-1] = 1.0
    k = diags([-np.ones(n - 1), main, -np.ones(n - 1)], [-1, 0, 1]) / M
    jac = bmat([[None, identity(n)], [-C * k, -D * k]], format="csr")
    x0 = np.zeros(2 * n)
    x0[n - 1] = S0
    return rhs, jac, x0


def run(big: bool = False) -> list[dict]:
    from scipy.integrate import solve_ivp

    from sra_aug.sim.compile import clear_cache, compile_model

    rows = []
    for n in SIZES + (BIG if big else ()):
        model = chain_model(n)
        clear_cache()
        t0 = time.perf_counter()
        cm = compile_model(model)
        t_compile = time.perf_counter() - t0
        row = {"benchmark": "chain", "N": n, "states": len(cm.state_names), "compile_s": t_compile}
        grid = np.linspace(0.0, T_END, 501)
        t0 = time.perf_counter()
        res = cm.simulate()
        t_sra = time.perf_counter() - t0
        t0 = time.perf_counter()
        cm.simulate(solver="BDF")
        t_sra_bdf = time.perf_counter() - t0
        rhs, jac, x0 = hand_written(n)
        t0 = time.perf_counter()
        sol = solve_ivp(rhs, (0.0, T_END), x0, method="BDF", rtol=RTOL, atol=ATOL, jac=jac, dense_output=True)
        last = sol.sol(grid)[n - 1]
        t_hand = time.perf_counter() - t0
        assert sol.status == 0 and res.ok
        row.update({"solver": res.solver["method"], "sim_sra_s": t_sra, "sim_sra_bdf_s": t_sra_bdf,
                    "sim_hand_s": t_hand, "sim_ratio": t_sra / t_hand,
                    "max_abs_diff": float(np.max(np.abs(res[f"M{n - 1}.s"] - last))),
                    "nfev_sra": int(res.stats["nfev"]), "nfev_hand": int(sol.nfev)})
        rows.append(row)
    for small, large in zip(rows, rows[1:]):
        ratio = large["N"] / small["N"]
        large["compile_growth"] = large["compile_s"] / small["compile_s"]
        large["NlogN_growth"] = ratio * np.log(large["N"]) / np.log(small["N"])
    return rows
