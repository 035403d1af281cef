"""Batched sweeps (sra_aug/sim/batch.py) against a plain loop of single runs, in one run.

Rows:

- ``compile``: the vehicle (examples/models/vehicle_dlc.yaml) compiled with an empty cache
  (the N-mass chains are in bench_chain);
- ``batch_drivetrain``: the drivetrain's brake-pad fault swept over 1,000 intensities with
  ``run_sweep`` (requirements evaluated, the table written): the plain loop (``LocalRunner(1)``)
  on every 10th scenario of the plan, and on all 1,000 batched in one process, batched on the
  2-worker pool and batched on a 2-worker Dask ``LocalCluster``. Bar: batched >= 40x the loop's
  scenarios per second (issue 18); ``batched_vs_loop_cpu`` is the same ratio of this process's CPU
  time (the loop and the in-process batch only; steadier on a shared machine);
- ``batch_vehicle``: the vehicle study's one-at-a-time sweep, 5 faults x 11 intensities, as a
  loop, on the pool and batched (bar: under 60 s);
- ``memory``: peak resident memory of a 10,000-scenario batched drivetrain sweep streamed to a
  CSV, measured in a fresh process (bar: under 2 GB).

Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_batch.py [--memory N]``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DRIVETRAIN = ROOT / "examples" / "models" / "drivetrain_brake.yaml"
VEHICLE = ROOT / "examples" / "models" / "vehicle_dlc.yaml"
VEHICLE_SELECTION = ROOT / "examples" / "selections" / "vehicle_dlc.yaml"
VEHICLE_FAULTS = ("brake_fl.pad_friction_loss", "brake_rr.pad_friction_loss", "leakage1", "sticking1", "gainError1")


def drivetrain():
    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    sel = Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",))
    aug = augment(load(DRIVETRAIN), sel).netlist
    (fault,) = [f.name for f in aug.faults]
    return aug, fault


def vehicle():
    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import load_selection

    return augment(load(VEHICLE), load_selection(VEHICLE_SELECTION)).netlist


def timed_sweep(model, plan, runner, table: Path, cpu: list | None = None) -> float:
    """Seconds of one ``run_sweep`` (start-up of the runner's processes included); ``cpu`` gets
    this process's CPU seconds appended."""
    from sra_aug.sweep.execute import run_sweep

    t0, c0 = time.perf_counter(), time.process_time()
    with runner:
        run_sweep(model, plan, table, runner)
    if cpu is not None:
        cpu.append(time.process_time() - c0)
    return time.perf_counter() - t0


def _checks(table: Path) -> dict:
    from sra_aug.sweep.table import read_table

    return {r.values: r.checks for r in read_table(table).rows}  # by fault values: plans' ids differ


def _same(a: Path, b: Path) -> bool:
    ca, cb = _checks(a), _checks(b)
    return all(cb.get(k) == v for k, v in ca.items())


def _plan(axes):
    from sra_aug.sweep.plan import make_plan

    return make_plan(axes, "one-at-a-time")


def compile_row() -> dict:
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import clear_cache, compile_model

    clear_cache()
    t0 = time.perf_counter()
    cm = compile_model(resolve(load(VEHICLE)))
    return {"benchmark": "compile", "model": VEHICLE.name, "states": len(cm.state_names),
            "compile_s": time.perf_counter() - t0}


def drivetrain_row(n: int = 1000, every: int = 10) -> dict:
    from sra_aug.sweep.evaluate import NetlistModel
    from sra_aug.sweep.plan import Axis
    from sra_aug.sweep.runner_local import LocalRunner

    netlist, fault = drivetrain()
    values = tuple(k / (n - 1) for k in range(n))
    full, sub = _plan([Axis(fault, "intensity", values)]), _plan([Axis(fault, "intensity", values[::every])])
    single, batched = NetlistModel(netlist), NetlistModel(netlist, batch=True)
    row = {"benchmark": "batch_drivetrain", "scenarios": n, "loop_scenarios": len(sub.scenarios)}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        timed_sweep(batched, sub, LocalRunner(1, chunk_size=n), folder / "warm.csv")  # compile both structures
        cpu: list[float] = []
        rate = {"loop": len(sub.scenarios) / timed_sweep(single, sub, LocalRunner(1), folder / "loop.csv", cpu),
                "batched": n / timed_sweep(batched, full, LocalRunner(1, chunk_size=n), folder / "batched.csv", cpu),
                "batched_pool": n / timed_sweep(batched, full, LocalRunner(2, chunk_size=n), folder / "pool.csv")}
        from distributed import Client, LocalCluster

        from sra_aug.sweep.runner_dask import DaskRunner

        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                          silence_logs=40) as cluster, Client(cluster) as client:
            rate["batched_dask"] = n / timed_sweep(batched, full, DaskRunner(client, chunk_size=n // 4),
                                                   folder / "dask.csv")
        row["checks_identical"] = all(_same(folder / "loop.csv", folder / f"{k}.csv") for k in ("batched", "pool", "dask"))
    for k, v in rate.items():
        row[f"{k}_per_s"] = v
    for k in ("batched", "batched_pool", "batched_dask"):
        row[f"{k}_vs_loop"] = rate[k] / rate["loop"]
    row["batched_vs_loop_cpu"] = (n / cpu[1]) / (len(sub.scenarios) / cpu[0])
    return row


def vehicle_row(intensities: int = 11) -> dict:
    from sra_aug.sweep.evaluate import NetlistModel
    from sra_aug.sweep.plan import Axis
    from sra_aug.sweep.runner_local import LocalRunner

    netlist = vehicle()
    plan = _plan([Axis(f, "intensity", tuple(k / (intensities - 1) for k in range(intensities))) for f in VEHICLE_FAULTS])
    n = len(plan.scenarios)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        t = {"loop": timed_sweep(NetlistModel(netlist), plan, LocalRunner(1), folder / "loop.csv"),
             "pool": timed_sweep(NetlistModel(netlist), plan, LocalRunner(2), folder / "pool.csv"),
             "batched": timed_sweep(NetlistModel(netlist, batch=True), plan, LocalRunner(1, chunk_size=n),
                                    folder / "batched.csv")}
        same = _same(folder / "loop.csv", folder / "batched.csv") and _same(folder / "loop.csv", folder / "pool.csv")
    row = {"benchmark": "batch_vehicle", "scenarios": n, "checks_identical": same}
    for k, v in t.items():
        row[f"{k}_s"] = v
    return row


def memory_row(n: int = 10_000) -> dict:
    """The 10,000-scenario sweep in a fresh interpreter; its peak RSS (ru_maxrss) and time."""
    proc = subprocess.run([sys.executable, __file__, "--memory", str(n)], capture_output=True, text=True,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1"}, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _memory_child(n: int) -> None:
    import resource

    from sra_aug.sweep.evaluate import NetlistModel
    from sra_aug.sweep.plan import Axis
    from sra_aug.sweep.runner_local import LocalRunner
    from sra_aug.sweep.table import read_table

    netlist, fault = drivetrain()
    plan = _plan([Axis(fault, "intensity", tuple(k / (n - 1) for k in range(n)))])
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "sweep.csv"
        dt = timed_sweep(NetlistModel(netlist, batch=True), plan, LocalRunner(1, chunk_size=1000), out)
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # kB on Linux
        rows = len(read_table(out).rows)
    print(json.dumps({"benchmark": "memory", "scenarios": n, "rows_written": rows, "peak_rss_MB": peak / 2**20,
                      "batched_per_s": n / dt}))


def run() -> list[dict]:
    return [compile_row(), drivetrain_row(), vehicle_row(), memory_row()]


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    if "--memory" in sys.argv:
        _memory_child(int(sys.argv[sys.argv.index("--memory") + 1]))
    else:
        for row in run():
            print(json.dumps(row))
