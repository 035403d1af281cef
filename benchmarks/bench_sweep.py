"""Sweep throughput: scenarios per second of a 200-scenario sweep of the drivetrain example.

The drivetrain (examples/models/drivetrain_brake.yaml) is augmented with the brake pad friction
loss, and the fault's intensity is swept over 200 values (one-at-a-time). Measured in one run:

- a plain loop in this process (``LocalRunner(1)``: prepare once, then one scenario after another),
- the local process pool with 2 workers (bar: >= 1.7x the loop on 2 cores),
- the Dask runner on a 2-worker ``LocalCluster`` (bar: within 25% of the pool);
- a pure-CPU control on the same pool, which shows what parallel speedup the machine grants at
  the time (on a machine shared with other jobs it can be far below 2).

Each runner's timing includes its start-up (pool processes, preparing and compiling the model in
each worker), as a user's sweep does; the Dask workers have imported sra before timing, as those of
a standing cluster have. Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_sweep.py [--scenarios N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
import types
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


def _import_stack() -> None:
    import scipy.integrate  # noqa: F401

    import sra_aug.scenario  # noqa: F401
    import sra_aug.sweep.evaluate  # noqa: F401


def _first_difference(a: bytes, b: bytes) -> str:
    for la, lb in zip(a.decode().splitlines(), b.decode().splitlines()):
        if la != lb:
            return f"{la} | {lb}"
    return "tables differ in length"


def busy(values: dict) -> list:
    """Control workload: ~10 ms of pure-Python arithmetic, no I/O, no shared state."""
    acc = 0.0
    for i in range(100_000):
        acc += i * 1e-9
    return [("control", 1, acc)]


if __name__ not in sys.modules:
    # loaded from its file by benchmarks/run.py: make `busy` picklable by reference for the
    # (forked) pool workers
    _self = types.ModuleType(__name__)
    _self.busy = busy
    sys.modules[__name__] = _self


def control_ratio(n: int) -> float:
    """Pool-over-loop speedup of the pure-CPU control: what the machine grants right now.

    On a loaded machine two workers cannot beat one; this ratio says whether the sweep's ratio
    is limited by the sweep or by the machine.
    """
    from sra_aug.sweep.evaluate import FunctionModel
    from sra_aug.sweep.plan import Axis, make_plan
    from sra_aug.sweep.runner_local import LocalRunner

    model = FunctionModel(busy, ("control",))
    plan = make_plan([Axis("control", "intensity", tuple(k / (n - 1) for k in range(n)))], "one-at-a-time")
    times = []
    for workers in (1, 2):
        t0 = time.perf_counter()
        with LocalRunner(workers) as runner:
            runner.run(model, plan.scenarios, lambda rows: None)
        times.append(time.perf_counter() - t0)
    return times[0] / times[1]


def run(scenarios: int = 200, dask: bool = True) -> list[dict]:
    """Measure the three runners on the same plan; one row of scenarios/s and ratios."""
    from sra_aug.sweep.plan import Axis, make_plan
    from sra_aug.sweep.runner_local import LocalRunner

    model, fault = drivetrain_model()
    values = tuple(k / (scenarios - 1) for k in range(scenarios - 1)) + (1.0,)
    plan = make_plan([Axis(fault, "intensity", values)], "one-at-a-time")
    n = len(plan.scenarios)
    out: dict = {"benchmark": "sweep", "model": MODEL.name, "fault": fault, "scenarios": n, "cores": os.cpu_count()}
    out["control_pool_vs_loop"] = control_ratio(n)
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

            with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40) as cluster:
                with Client(cluster) as client:
                    client.run(_import_stack)  # a standing cluster's workers have sra imported
                    t_dask, table = _timed(model, plan, DaskRunner(client, chunk_size=20), folder, "dask")
            out["dask_per_s"] = n / t_dask
            out["dask_vs_pool"] = t_pool / t_dask
            out["dask_table_identical"] = table == ref
            if table != ref:
                out["dask_first_difference"] = _first_difference(ref, table)
    return [out]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", type=int, default=200)
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    args = ap.parse_args()
    (res,) = run(args.scenarios, dask=not args.no_dask)
    for key, value in res.items():
        print(f"{key:24s} {value:.3f}" if isinstance(value, float) else f"{key:24s} {value}")
    if args.json:
        args.json.write_text(json.dumps(res, indent=2) + "\n")
    ok = res["pool_vs_loop"] >= 1.7 and res.get("dask_vs_pool", 1.0) >= 0.75
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
