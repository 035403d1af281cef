"""Sweep throughput: scenarios per second of a 200-scenario sweep of the drivetrain example.

The drivetrain (examples/models/drivetrain_brake.yaml) is augmented with the brake pad friction
loss, and the fault's intensity is swept over 200 values (one-at-a-time). Measured in one run:

- a plain loop in this process (``LocalRunner(1)``: prepare once, then one scenario after another),
- the local process pool with 2 workers (bar: >= 1.7x the loop on 2 cores),
- the Dask runner on a 2-worker ``LocalCluster`` (bar: within 25% of the pool).

Each runner's first call includes its start-up (pool processes, compiling in each worker), as a
user's sweep does. Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_sweep.py [--scenarios N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "examples" / "models" / "drivetrain_brake.yaml"


def drivetrain_model():
    """The augmented drivetrain as a sweep model, and its pad-friction fault's name."""
    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection
    from sra_aug.sweep.evaluate import NetlistModel

    sel = Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",))
    aug = augment(load(MODEL), sel)
    (fault,) = [f.name for f in aug.netlist.faults]
    return NetlistModel(aug.netlist), fault


def _timed(model, plan, runner, folder: Path, name: str) -> tuple[float, bytes]:
    from sra_aug.sweep.execute import run_sweep

    t0 = time.perf_counter()
    with runner:
        run_sweep(model, plan, folder / f"{name}.csv", runner)
    dt = time.perf_counter() - t0
    return dt, (folder / f"{name}.csv").read_bytes()


def _first_difference(a: bytes, b: bytes) -> str:
    for la, lb in zip(a.decode().splitlines(), b.decode().splitlines()):
        if la != lb:
            return f"{la} | {lb}"
    return "tables differ in length"


def run(scenarios: int = 200, dask: bool = True) -> dict:
    """Measure the three runners on the same plan; returns scenarios/s and ratios."""
    from sra_aug.sweep.plan import Axis, make_plan
    from sra_aug.sweep.runner_local import LocalRunner

    model, fault = drivetrain_model()
    values = tuple(k / (scenarios - 1) for k in range(scenarios - 1)) + (1.0,)
    plan = make_plan([Axis(fault, "intensity", values)], "one-at-a-time")
    n = len(plan.scenarios)
    out: dict = {"benchmark": "sweep", "model": MODEL.name, "fault": fault, "scenarios": n, "cores": os.cpu_count()}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        t_loop, ref = _timed(model, plan, LocalRunner(1), folder, "loop")
        t_pool, pool = _timed(model, plan, LocalRunner(2), folder, "pool")
        out["loop_per_s"] = n / t_loop
        out["pool_per_s"] = n / t_pool
        out["pool_vs_loop"] = t_loop / t_pool
        out["pool_table_identical"] = pool == ref
        if pool != ref:
            out["pool_first_difference"] = _first_difference(ref, pool)
        if dask:
            from distributed import Client, LocalCluster

            from sra_aug.sweep.runner_dask import DaskRunner

            with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=40) as cluster:
                with Client(cluster) as client:
                    t_dask, table = _timed(model, plan, DaskRunner(client, chunk_size=20), folder, "dask")
            out["dask_per_s"] = n / t_dask
            out["dask_vs_pool"] = t_pool / t_dask
            out["dask_table_identical"] = table == ref
            if table != ref:
                out["dask_first_difference"] = _first_difference(ref, table)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", type=int, default=200)
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    args = ap.parse_args()
    res = run(args.scenarios, dask=not args.no_dask)
    for key, value in res.items():
        print(f"{key:24s} {value:.3f}" if isinstance(value, float) else f"{key:24s} {value}")
    if args.json:
        args.json.write_text(json.dumps(res, indent=2) + "\n")
    ok = res["pool_vs_loop"] >= 1.7 and res.get("dask_vs_pool", 1.0) >= 0.75
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
