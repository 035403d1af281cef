"""solver: auto against scipy BDF (the former default) on every bundled example, in one run.

Each example is compiled once and simulated with its own experiment, once with ``solver: auto``
and once with BDF (best of 3 each); the row gives the method auto chose, both
times, their ratio, and the largest difference of the outputs relative to each signal's range
at the shared output times (both runs at the example's tolerances, so the difference is of the
order of rtol).
Rows ``vehicle_realtime`` give the vehicle double lane change's real-time factor in process.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_linear_blocks import _best  # noqa: E402  best of 3 wall times

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples" / "models").glob("*.yaml"))


def _deviation(a, b) -> float:
    """Largest difference relative to the signal's range at the output times both results hold
    once (the two sides of an event share a time; they are left out)."""
    def once(r):
        t, counts = np.unique(r.time, return_counts=True)
        return t[counts == 1]

    common = np.intersect1d(once(a), once(b))
    ia, ib = np.searchsorted(a.time, common), np.searchsorted(b.time, common)
    worst = 0.0
    for name in a.names:
        span = float(np.ptp(a[name])) or 1.0
        worst = max(worst, float(np.max(np.abs(a[name][ia] - b[name][ib]))) / span)
    return worst


def run() -> list[dict]:
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.compile import compile_model

    rows = []
    for path in EXAMPLES:
        cm = compile_model(resolve(load(path)))
        cm.simulate(solver="auto")  # first-call costs (imports, caches) out of the timings
        t_auto, r_auto = _best(lambda: cm.simulate(solver="auto"))
        t_bdf, r_bdf = _best(lambda: cm.simulate(solver="BDF"))
        rows.append({"benchmark": "solvers", "model": path.name, "states": len(cm.state_names),
                     "auto_method": r_auto.solver["method"], "auto_s": t_auto, "bdf_s": t_bdf,
                     "auto_vs_bdf_speedup": t_bdf / t_auto, "max_rel_dev": _deviation(r_bdf, r_auto),
                     "nfev_auto": int(r_auto.stats["nfev"]), "nfev_bdf": int(r_bdf.stats["nfev"])})
        if path.stem == "vehicle_dlc":
            horizon = cm.model.experiment.t_end - cm.model.experiment.t_start
            rows.append({"benchmark": "vehicle_realtime", "model": path.name, "auto_s": t_auto,
                         "realtime_factor": horizon / t_auto, "bdf_realtime_factor": horizon / t_bdf})
    return rows


if __name__ == "__main__":
    for row in run():
        print(row)
