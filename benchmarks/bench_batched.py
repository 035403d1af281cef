"""The batched path against the loop of single runs, on every bundled example and chain size.

For each model, S scenarios (default 100) vary one runtime parameter by +-10 % (the first real
parameter of the model, or the spring constant S0.c of the N-mass chain). Measured side by side
in one process, each a median of ``--repeat`` runs (default 3): ``loop`` (every scenario a single
run), ``auto`` (:func:`sra_aug.sim.batch.simulate_batch`'s default for sweeps: size rules, then a
timed trial batch) and ``batched`` (every chunk batched, the fallback re-runs included).
``auto_vs_loop`` is the loop's time over auto's (issue 18's bar: >= 0.9 everywhere);
``s_per_scenario`` is the best of the three per scenario. The structure is compiled before timing.

Run: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_batched.py [--scenarios S] [--repeat R]
[--models a,b] [--horizon F]``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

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


def _median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def run(scenarios: int = 100, repeat: int = 3, models: tuple[str, ...] = (), horizon: float = 1.0) -> list[dict]:
    """Rows per model (``models``: labels to run, all if empty; ``horizon``: the fraction of each
    model's t_end simulated). ``batched`` is left out above BATCH_MAX_STATES * 10 states (dense
    (B, n, n) matrices: the 100-mass chain would take minutes to show what auto never picks)."""
    from sra_aug.sim.batch import BATCH_MAX_STATES, simulate_batch

    rows = []
    for label, cm, name in _models():
        if models and label not in models:
            continue
        base = float(cm.values[name])
        cases = [{name: base * (0.9 + 0.2 * k / max(scenarios - 1, 1))} for k in range(scenarios)]
        t_end = cm.model.experiment.t_start + horizon * (cm.model.experiment.t_end - cm.model.experiment.t_start)
        modes = ("loop", "auto") + (("batched",) if len(cm.state_names) <= 10 * BATCH_MAX_STATES else ())
        for mode in modes:  # one-off costs (the scalar and CVODE bindings of the structure) before timing
            simulate_batch(cm, cases[:1], mode=mode, t_end=t_end)
        t = {mode: _median_time(lambda mode=mode: simulate_batch(cm, cases, mode=mode, t_end=t_end), repeat)
             for mode in modes}
        row = {"benchmark": "batched_vs_loop", "model": label, "states": len(cm.state_names), "varied": name,
               "scenarios": scenarios, "t_end": t_end, **{f"{k}_s": v for k, v in t.items()},
               "auto_vs_loop": t["loop"] / t["auto"], "s_per_scenario": min(t.values()) / scenarios}
        if "batched" in t:
            row["batched_vs_loop"] = t["loop"] / t["batched"]
        rows.append(row)
        print(row, file=sys.stderr, flush=True)
    return rows


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenarios", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--models", default="", help="comma-separated labels (circuit_fig2, chain100, ...); all if empty")
    ap.add_argument("--horizon", type=float, default=1.0, help="fraction of each model's t_end to simulate")
    args = ap.parse_args()
    for row in run(args.scenarios, args.repeat, tuple(m for m in args.models.split(",") if m), args.horizon):
        print(json.dumps(row), flush=True)
