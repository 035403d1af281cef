"""The batched path against the loop of single runs, on every bundled example and chain size.

For each model, S scenarios (default 100) vary one runtime parameter by +-10 % (the first real
parameter of the model, or the spring constant S0.c of the N-mass chain). Measured side by side
in one process, each a median of ``--repeat`` runs (default 3): ``loop`` (every scenario a single
run), ``auto`` (:func:`sra_aug.sim.batch.simulate_batch`'s default for sweeps: size rules, then a
timed trial batch) and ``batched`` (every chunk batched, the fallback re-runs included).
``auto_vs_loop`` is the loop's time over auto's (issue 18's bar: >= 0.9 everywhere; ``_cpu``: of
this process's CPU time, steadier on a shared machine);
``s_per_scenario`` is the best of the three per scenario. The structure is compiled before timing.

The ``chain100_sweep`` row (``--sweep N``, default 1,000 scenarios; 0 leaves it out) is issue
18's sweep target: the 100-mass chain with S0.c varied by +-10 %, run by ``simulate_batch``'s
default (``auto``) at the chain's rtol 1e-6, in seconds per scenario of wall time and of this
process's CPU time (the machine is shared: CPU time is the one-core figure). Peers in the same
run, each on a subset of the scenarios (per scenario): the sra loop of single runs, the same
equations hand-written in numpy under scipy's RK45, and, where numbalsoda is installed, a numba
cfunc under numbalsoda's LSODA (its compilation left out). Accuracy: the largest difference of
the last mass's position between each batched scenario of the subset and its single run, and the
batched scenarios' largest error against the matrix exponential, both relative to the 0.1 m
displacement.

Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_batched.py [--scenarios S] [--repeat R]
[--models a,b] [--horizon F] [--sweep N]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples" / "models"
CHAINS = (10, 100)


def _models():
    """(label, CompiledModel, parameter varied) of every bundled example and chain size."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_chain import chain_model

    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    for path in sorted(EXAMPLES.glob("*.yaml")):
        cm = compile_model(resolve(load(path)))
        name = next(n for n in cm.structure.param_names if not n.endswith(".start") and cm.values[n] not in (0.0,))
        yield path.stem, cm, name
    for n in CHAINS:
        yield f"chain{n}", compile_model(chain_model(n)), "S0.c"


def _median_time(fn, repeat: int) -> tuple[float, float]:
    """Medians of wall time and of this process's CPU time (on a shared machine the steadier one)."""
    wall, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu)


def _numbalsoda_loop(n: int, springs, grid):
    """(seconds per scenario, last mass per scenario) of the chain as a numba cfunc under
    numbalsoda's LSODA, S0.c handed in as its data; None where numbalsoda is not installed."""
    from bench_chain import ATOL, C, RTOL, hand_written, numbalsoda_rhs

    rhs = numbalsoda_rhs(n)
    if rhs is None:
        return None
    from numbalsoda import lsoda

    x0 = hand_written(n)[2]
    lsoda(rhs.address, x0, grid[:3], data=np.array([C]), rtol=RTOL, atol=ATOL)
    t0 = time.perf_counter()
    out = []
    for c in springs:
        usol, ok = lsoda(rhs.address, x0, grid, data=np.array([c]), rtol=RTOL, atol=ATOL, mxstep=1_000_000)
        assert ok
        out.append(usol[:, n - 1])
    return (time.perf_counter() - t0) / len(springs), out


def sweep_row(scenarios: int = 1000, n: int = 100, subset: int = 10) -> dict:
    """The chain sweep of ``scenarios`` scenarios against its peers (see the module's docstring)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_chain import ATOL, RTOL, S0, T_END, chain_model, exact_last, hand_written
    from scipy.integrate import solve_ivp

    from sra_aug.sim.batch import simulate_batch
    from sra_aug.sim.compile import compile_model

    cm = compile_model(chain_model(n))
    base = float(cm.values["S0.c"])
    springs = [base * (0.9 + 0.2 * k / max(scenarios - 1, 1)) for k in range(scenarios)]
    cases = [{"S0.c": c} for c in springs]
    last = f"M{n - 1}.s"
    simulate_batch(cm, cases[:2], mode="loop")  # first-call costs (CVODE's binding) out of the timings
    t0, c0 = time.perf_counter(), time.process_time()
    batched = simulate_batch(cm, cases, mode="auto")
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    pick = np.linspace(0, scenarios - 1, subset).astype(int)
    t0 = time.perf_counter()
    singles = simulate_batch(cm, [cases[i] for i in pick], mode="loop")
    loop = (time.perf_counter() - t0) / subset
    grid = batched[0].time
    t0 = time.perf_counter()
    for i in pick:
        rhs, _, x0 = hand_written(n, springs[i])
        assert solve_ivp(rhs, (0.0, T_END), x0, method="RK45", rtol=RTOL, atol=ATOL, t_eval=grid).status == 0
    rk45 = (time.perf_counter() - t0) / subset
    row = {"benchmark": "chain100_sweep", "N": n, "scenarios": scenarios,
           "batched_share": float(np.mean([r.stats.get("batched", 0.0) for r in batched])),
           "method": batched[-1].solver.get("method", "single runs"),
           "s_per_scenario": wall / scenarios, "cpu_s_per_scenario": cpu / scenarios,
           "sra_loop_s_per_scenario": loop, "numpy_rk45_s_per_scenario": rk45,
           "vs_numpy_rk45": rk45 / (wall / scenarios),
           "max_diff_vs_single": max(float(np.max(np.abs(batched[i][last] - np.interp(grid, s.time, s[last])))) / S0
                                     for i, s in zip(pick, singles)),
           "err_vs_exact": max(float(np.max(np.abs(batched[i][last] - exact_last(n, grid, springs[i])))) / S0
                               for i in pick[:3])}
    peer = _numbalsoda_loop(n, [springs[i] for i in pick], grid)
    if peer is not None:
        row["numbalsoda_s_per_scenario"] = peer[0]
        row["vs_numbalsoda"] = (wall / scenarios) / peer[0]
        row["cpu_vs_numbalsoda"] = (cpu / scenarios) / peer[0]
    print(row, file=sys.stderr, flush=True)
    return row


def run(scenarios: int = 100, repeat: int = 3, models: tuple[str, ...] = (), horizon: float = 1.0,
        sweep: int = 1000) -> list[dict]:
    """Rows per model (``models``: labels to run, all if empty; ``horizon``: the fraction of each
    model's t_end simulated). ``batched`` is left out for models of more than BATCH_MAX_STATES * 5
    states that the explicit batch does not take (the Rosenbrock batch's dense (B, n, n) matrices:
    the vehicles take minutes to show what auto never picks)."""
    from sra_aug.sim import batch_explicit
    from sra_aug.sim.batch import BATCH_MAX_STATES, simulate_batch

    rows = []
    for label, cm, name in _models():
        if models and label not in models:
            continue
        base = float(cm.values[name])
        cases = [{name: base * (0.9 + 0.2 * k / max(scenarios - 1, 1))} for k in range(scenarios)]
        t_end = cm.model.experiment.t_start + horizon * (cm.model.experiment.t_end - cm.model.experiment.t_start)
        explicit = batch_explicit.eligible(cm.structure, cm.settings())
        modes = ("loop", "auto") + (("batched",) if explicit or len(cm.state_names) <= 5 * BATCH_MAX_STATES else ())
        for mode in modes:  # one-off costs (the scalar and CVODE bindings of the structure) before timing
            simulate_batch(cm, cases[:1], mode=mode, t_end=t_end)
        both = {mode: _median_time(lambda mode=mode: simulate_batch(cm, cases, mode=mode, t_end=t_end), repeat)
                for mode in modes}
        t = {k: v[0] for k, v in both.items()}
        row = {"benchmark": "batched_vs_loop", "model": label, "states": len(cm.state_names), "varied": name,
               "scenarios": scenarios, "t_end": t_end, **{f"{k}_s": v for k, v in t.items()},
               "auto_vs_loop": t["loop"] / t["auto"], "auto_vs_loop_cpu": both["loop"][1] / both["auto"][1],
               "s_per_scenario": min(t.values()) / scenarios}
        if "batched" in t:
            row["batched_vs_loop"] = t["loop"] / t["batched"]
        rows.append(row)
        print(row, file=sys.stderr, flush=True)
    if sweep:
        rows.append(sweep_row(sweep))
    return rows


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenarios", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--models", default="", help="comma-separated labels (circuit_fig2, chain100, ...); all if empty")
    ap.add_argument("--horizon", type=float, default=1.0, help="fraction of each model's t_end to simulate")
    ap.add_argument("--sweep", type=int, default=1000, help="scenarios of the chain100_sweep row (0: left out)")
    args = ap.parse_args()
    for row in run(args.scenarios, args.repeat, tuple(m for m in args.models.split(",") if m), args.horizon,
                   args.sweep):
        print(json.dumps(row), flush=True)
