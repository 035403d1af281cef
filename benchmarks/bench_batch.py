"""Batched sweeps (sra_aug/sim/batch.py) against a plain loop of single runs, in one run.

Rows:

- ``compile``: the vehicle (examples/models/vehicle_dlc.yaml) compiled with an empty cache
  (the N-mass chains are in bench_chain);
- ``batch_drivetrain``: the drivetrain's brake-pad fault swept over 1,000 intensities: batched
  (chunks of 1,000) against the plain loop of single runs (``sra_aug.scenario.run``) on every
  10th scenario of the same plan; both evaluate the requirements and stream one CSV line per
  scenario to disk. Bar: batched >= 20x the loop's scenarios per second;
- ``batch_vehicle``: the vehicle study's one-at-a-time sweep, 5 faults x 11 intensities, as a
  loop and batched (bar: under 60 s);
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


def _line(ov: dict, outcomes) -> str:
    return json.dumps({"values": ov, "checks": {o.name: int(o.value) for o in outcomes}}) + "\n"


def sweep_loop(netlist, overrides: list[dict], out: Path) -> float:
    """Seconds for single runs one after another (requirements evaluated, rows streamed)."""
    from sra_aug.analysis.requirements import compile_requirements
    from sra_aug.scenario import run

    checks = compile_requirements(netlist.requirements, netlist.source)
    t0 = time.perf_counter()
    with open(out, "w") as fh:
        for ov in overrides:
            fh.write(_line(ov, checks.evaluate(run(netlist, ov))))
    return time.perf_counter() - t0


def sweep_batched(netlist, overrides: list[dict], out: Path, chunk: int = 1000) -> float:
    """Seconds for the same work batched: chunks of scenarios simulated together, each chunk's
    rows written before the next is simulated (memory stays bounded by one chunk)."""
    from sra_aug.analysis.requirements import compile_requirements
    from sra_aug.sim.batch import simulate_scenarios

    checks = compile_requirements(netlist.requirements, netlist.source)
    t0 = time.perf_counter()
    with open(out, "w") as fh:
        for lo in range(0, len(overrides), chunk):
            part = overrides[lo:lo + chunk]
            for ov, res in zip(part, simulate_scenarios(netlist, part, chunk=chunk)):
                fh.write(_line(ov, checks.evaluate(res)))
    return time.perf_counter() - t0


def _same_checks(a: Path, b: Path, every: int = 1) -> bool:
    la = [json.loads(x)["checks"] for x in a.read_text().splitlines()]
    lb = [json.loads(x)["checks"] for x in b.read_text().splitlines()][::every]
    return la == lb


def compile_row() -> dict:
    from sra_aug.netlist.io import load
    from sra_aug.sim.compile import clear_cache, compile_model

    clear_cache()
    t0 = time.perf_counter()
    cm = compile_model(load(VEHICLE))
    return {"benchmark": "compile", "model": VEHICLE.name, "states": len(cm.state_names),
            "compile_s": time.perf_counter() - t0}


def drivetrain_row(n: int = 1000, every: int = 10) -> dict:
    netlist, fault = drivetrain()
    plan = [{f"{fault}.intensity": k / (n - 1)} for k in range(n)]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        sweep_batched(netlist, plan[:8], folder / "warm.jsonl")  # compile both structures first
        t_loop = sweep_loop(netlist, plan[::every], folder / "loop.jsonl")
        t_batch = sweep_batched(netlist, plan, folder / "batch.jsonl")
        same = _same_checks(folder / "loop.jsonl", folder / "batch.jsonl", every)
    loop_rate, batch_rate = len(plan[::every]) / t_loop, n / t_batch
    return {"benchmark": "batch_drivetrain", "scenarios": n, "loop_scenarios": len(plan[::every]),
            "loop_per_s": loop_rate, "batched_per_s": batch_rate, "batched_vs_loop": batch_rate / loop_rate,
            "checks_identical": same}


def vehicle_row(intensities: int = 11) -> dict:
    netlist = vehicle()
    plan = [{f"{f}.intensity": k / (intensities - 1)} for f in VEHICLE_FAULTS for k in range(intensities)]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        t_loop = sweep_loop(netlist, plan, folder / "loop.jsonl")
        t_batch = sweep_batched(netlist, plan, folder / "batch.jsonl")
        same = _same_checks(folder / "loop.jsonl", folder / "batch.jsonl")
    return {"benchmark": "batch_vehicle", "scenarios": len(plan), "loop_s": t_loop, "batched_s": t_batch,
            "loop_per_s": len(plan) / t_loop, "batched_per_s": len(plan) / t_batch,
            "batched_vs_loop": t_loop / t_batch, "checks_identical": same}


def memory_row(n: int = 10_000) -> dict:
    """The 10,000-scenario sweep in a fresh interpreter; its peak RSS (ru_maxrss) and time."""
    proc = subprocess.run([sys.executable, __file__, "--memory", str(n)], capture_output=True, text=True,
                          env={**os.environ, "OPENBLAS_NUM_THREADS": "1"}, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _memory_child(n: int) -> None:
    import resource

    netlist, fault = drivetrain()
    plan = [{f"{fault}.intensity": k / (n - 1)} for k in range(n)]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "sweep.jsonl"
        dt = sweep_batched(netlist, plan, out)
        lines = sum(1 for _ in open(out))
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # kB on Linux
    print(json.dumps({"benchmark": "memory", "scenarios": n, "rows_written": lines, "peak_rss_MB": peak / 2**20,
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
