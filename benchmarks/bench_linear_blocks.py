"""Constant linear blocks inverted once per parameter set against the same model solving them
at every right-hand-side evaluation (the compiler before the hoisting).

The drivetrain's 4x4 loop (vehicle, wheel, hub) has a matrix of parameters only. The baseline
is the same model compiled with the hoisting switched off (``stages.hoist_constant_linear`` leaving
every block as it is), in this same run: single runs (BDF, solve_ivp) and one batched sweep.
"""

from __future__ import annotations

import time
from pathlib import Path
from unittest import mock

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "examples" / "models" / "drivetrain_brake.yaml"
SINGLE_RUNS = 20
BATCH = 200
REPEATS = 3


def _compiled(hoist: bool):
    """The drivetrain compiled with or without the hoisting (a fresh structure either way)."""
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim import compile as cmod
    from sra_aug.sim import stages

    cmod.clear_cache()
    if hoist:
        cm = cmod.compile_model(resolve(load(MODEL)))
    else:
        with mock.patch.object(stages, "hoist_constant_linear", lambda blocks, *args: stages.Hoisted(blocks, [])):
            cm = cmod.compile_model(resolve(load(MODEL)))
    cmod.clear_cache()
    return cm


def _scenarios(n: int) -> list[dict]:
    """Pedal times and brake friction coefficients spread over the plausible range."""
    return [{"pedal.start_time": 0.5 + 1.5 * k / n, "brake.mu": 0.3 + 0.2 * k / n} for k in range(n)]


def _best(fn) -> tuple[float, object]:
    """(fastest of REPEATS wall times, the last result)."""
    best, out = np.inf, None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def _worst_relative(a_list, b_list) -> float:
    """Largest difference of any output of any run, relative to that output's range."""
    worst = 0.0
    for a, b in zip(a_list, b_list):
        worst = max(worst, float(np.max(np.abs(a.time - b.time))) / np.ptp(a.time))
        for name in a.names:
            worst = max(worst, float(np.max(np.abs(a[name] - b[name]))) / (np.ptp(a[name]) or 1.0))
    return worst


def run() -> list[dict]:
    from sra_aug.sim.batch import simulate_batch

    base, hoisted = _compiled(False), _compiled(True)
    assert not base.structure.linear_sizes and hoisted.structure.linear_sizes == [4]
    singles = _scenarios(SINGLE_RUNS)
    batch = _scenarios(BATCH)
    rows = []
    t_base, r_base = _best(lambda: [base.simulate(p) for p in singles])
    t_new, r_new = _best(lambda: [hoisted.simulate(p) for p in singles])
    rows.append({"benchmark": "linear_blocks", "model": MODEL.name, "mode": "single", "runs": SINGLE_RUNS,
                 "block": "4x4", "base_per_s": SINGLE_RUNS / t_base, "hoisted_per_s": SINGLE_RUNS / t_new,
                 "hoisted_vs_base": t_base / t_new, "max_rel_diff": _worst_relative(r_base, r_new)})
    t_base, r_base = _best(lambda: simulate_batch(base, batch))
    t_new, r_new = _best(lambda: simulate_batch(hoisted, batch))
    rows.append({"benchmark": "linear_blocks", "model": MODEL.name, "mode": "batched", "runs": BATCH,
                 "block": "4x4", "base_per_s": BATCH / t_base, "hoisted_per_s": BATCH / t_new,
                 "hoisted_vs_base": t_base / t_new, "max_rel_diff": _worst_relative(r_base, r_new)})
    return rows


if __name__ == "__main__":
    for row in run():
        print(row)
