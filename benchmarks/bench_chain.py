"""Chain of N masses with springs and dampers: sra against a hand-written numpy right-hand side.

The same equations, tolerances, start values and output grid on both sides. sra runs its
default (``solver: auto``; the method is in the row: CVODE Adams with a band LU where
scikit-sundae is installed) and, as a control, scipy BDF; the hand-written model runs scipy BDF with its
analytic sparse Jacobian (the baseline of ``sim_ratio``), and, where numbalsoda is installed,
a numba cfunc of the same equations under numbalsoda's LSODA (``vs_numbalsoda``). Simulation
times are medians of 5 (N <= 1000), the three sides run in turn (interleaved), as wall time and
as this process's CPU time (``*_cpu``: on a shared machine the steadier one); ``load`` is the
load average after them. ``max_abs_diff`` is the largest difference of the last
mass's position between sra's default and the baseline; ``err_*`` are each side's largest
error against the matrix exponential of the linear chain, relative to the 0.1 m displacement
(all at rtol 1e-6). Compile time (wall, and ``compile_cpu_s``: this process's CPU time) is measured
with an empty structure cache.
"""

from __future__ import annotations

import os
import sys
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


def hand_written(n: int, c0: float = C):
    """x = [s_0..s_{n-1}, v_0..v_{n-1}]; link i joins mass i-1 (the wall for i = 0) to mass i;
    ``c0`` the first link's spring constant (S0.c; C for the others)."""
    from scipy.sparse import diags, bmat, identity

    c = np.full(n, C)
    c[0] = c0

    def rhs(t, x):
        s, v = x[:n], x[n:]
        ds = np.diff(s, prepend=0.0)
        dv = np.diff(v, prepend=0.0)
        f = c * ds + D * dv                     # force in link i
        a = (f - np.append(f[1:], 0.0)) / M     # pulled back by link i, forward by link i+1
        return np.concatenate([v, -a])

    # d a_i / d s_j of the same tridiagonal shape for positions and speeds
    main = np.full(n, 2.0)
    main[-1] = 1.0
    k = diags([-np.ones(n - 1), main, -np.ones(n - 1)], [-1, 0, 1]) / M
    ks = diags([-c[1:], c + np.append(c[1:], 0.0), -c[1:]], [-1, 0, 1]) / M
    jac = bmat([[None, identity(n)], [-ks, -D * k]], format="csr")
    x0 = np.zeros(2 * n)
    x0[n - 1] = S0
    return rhs, jac, x0


def exact_last(n: int, grid: np.ndarray, c0: float = C) -> np.ndarray | None:
    """The last mass's position on the grid from the matrix exponential of the linear chain
    (x_{k+1} = e^{A dt} x_k on the uniform grid), the reference every side's error is taken
    against; None above 1000 masses (a dense 2N x 2N exponential)."""
    if n > 1000:
        return None
    from scipy.linalg import expm

    _, jac, x0 = hand_written(n, c0)
    step = expm(jac.toarray() * (grid[1] - grid[0]))
    out, x = np.empty(grid.size), x0.copy()
    for k in range(grid.size):
        out[k] = x[n - 1]
        x = step @ x
    return out


def numbalsoda_rhs(n: int):
    """The chain as a numba cfunc for numbalsoda (the first spring constant S0.c is its data
    p[0]), or None where numba or numbalsoda is not installed."""
    try:
        import numba
        from numbalsoda import lsoda_sig
    except ImportError:
        return None

    @numba.cfunc(lsoda_sig)
    def rhs(t, u, du, p):
        prev_s = 0.0
        prev_v = 0.0
        for i in range(n):
            c_i = p[0] if i == 0 else C
            f_i = c_i * (u[i] - prev_s) + D * (u[n + i] - prev_v)
            if i + 1 < n:
                f_next = C * (u[i + 1] - u[i]) + D * (u[n + i + 1] - u[n + i])
            else:
                f_next = 0.0
            du[i] = u[n + i]
            du[n + i] = (f_next - f_i) / M
            prev_s = u[i]
            prev_v = u[n + i]

    return rhs


def numbalsoda_peer(n: int, grid: np.ndarray):
    """A callable running the same chain as a numba cfunc under numbalsoda's LSODA (compiled
    right-hand side, LSODA in C) and returning the last mass on the grid, or None where
    numbalsoda is not installed. Its first call (numba's compilation) is made here."""
    rhs = numbalsoda_rhs(n)
    if rhs is None:
        return None
    from numbalsoda import lsoda

    _, _, x0 = hand_written(n)
    data = np.array([C])
    lsoda(rhs.address, x0, grid[:3], data=data, rtol=RTOL, atol=ATOL)

    def solve():
        usol, ok = lsoda(rhs.address, x0, grid, data=data, rtol=RTOL, atol=ATOL, mxstep=1_000_000)
        assert ok
        return usol[:, n - 1]
    return solve


def _side_by_side(fns: dict, repeat: int) -> dict:
    """{name: (median wall seconds, median CPU seconds of this process, the last output)}, the
    functions run in turn ``repeat`` times (interleaved: a shared machine's load falls on all)."""
    wall = {k: [] for k in fns}
    cpu = {k: [] for k in fns}
    out = {}
    for _ in range(repeat):
        for k, fn in fns.items():
            t0, c0 = time.perf_counter(), time.process_time()
            out[k] = fn()
            wall[k].append(time.perf_counter() - t0)
            cpu[k].append(time.process_time() - c0)
    return {k: (float(np.median(wall[k])), float(np.median(cpu[k])), out[k]) for k in fns}


def run(big: bool = False) -> list[dict]:
    from scipy.integrate import solve_ivp

    from sra_aug.sim.compile import clear_cache, compile_model

    rows = []
    for n in SIZES + (BIG if big else ()):
        model = chain_model(n)
        clear_cache()
        t0, c0 = time.perf_counter(), time.process_time()
        cm = compile_model(model)
        t_compile, c_compile = time.perf_counter() - t0, time.process_time() - c0
        row = {"benchmark": "chain", "N": n, "states": len(cm.state_names), "compile_s": t_compile,
               "compile_cpu_s": c_compile}
        grid = np.linspace(0.0, T_END, 501)
        repeat = 5 if n <= 1000 else 1
        rhs, jac, x0 = hand_written(n)

        def hand():
            sol = solve_ivp(rhs, (0.0, T_END), x0, method="BDF", rtol=RTOL, atol=ATOL, jac=jac, dense_output=True)
            assert sol.status == 0
            return sol, sol.sol(grid)[n - 1]

        cm.simulate()  # first-call costs (imports, the solver's set-up per structure) out of the timings
        peer = numbalsoda_peer(n, grid) if n <= 1000 else None
        sides = _side_by_side({"sra": cm.simulate, "hand": hand, **({"numbalsoda": peer} if peer else {})}, repeat)
        (t_sra, c_sra, res), (t_hand, c_hand, (sol, last)) = sides["sra"], sides["hand"]
        t_sra_bdf = _side_by_side({"bdf": lambda: cm.simulate(solver="BDF")}, 1)["bdf"][0]
        assert res.ok
        exact = exact_last(n, grid)
        row.update({"load": round(os.getloadavg()[0], 2),
                    "solver": " ".join(filter(None, (res.solver["method"], res.solver.get("cvode_method")))),
                    "sim_sra_s": t_sra, "sim_sra_bdf_s": t_sra_bdf, "sim_hand_s": t_hand, "sim_ratio": t_sra / t_hand,
                    "sim_sra_cpu_s": c_sra, "sim_hand_cpu_s": c_hand, "sim_ratio_cpu": c_sra / c_hand,
                    "max_abs_diff": float(np.max(np.abs(res[f"M{n - 1}.s"] - last))),
                    "nfev_sra": int(res.stats["nfev"]), "nfev_hand": int(sol.nfev)})
        if exact is not None:  # errors against the matrix exponential, relative to the 0.1 m displacement
            row["err_sra"] = float(np.max(np.abs(res[f"M{n - 1}.s"] - exact))) / S0
            row["err_hand"] = float(np.max(np.abs(last - exact))) / S0
        if peer is not None:
            t_peer, c_peer, peer_last = sides["numbalsoda"]
            row.update({"numbalsoda_s": t_peer, "vs_numbalsoda": t_sra / t_peer,
                        "numbalsoda_cpu_s": c_peer, "vs_numbalsoda_cpu": c_sra / c_peer})
            if exact is not None:
                row["err_numbalsoda"] = float(np.max(np.abs(peer_last - exact))) / S0
        rows.append(row)
    for small, large in zip(rows, rows[1:]):
        ratio = large["N"] / small["N"]
        large["compile_growth"] = large["compile_s"] / small["compile_s"]
        large["NlogN_growth"] = ratio * np.log(large["N"]) / np.log(small["N"])
    return rows


if __name__ == "__main__":
    for row in run(big="--big" in sys.argv[1:]):
        print(row)
