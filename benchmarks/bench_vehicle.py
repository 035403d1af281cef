"""The vehicle's real-time factor in one in-process run: simulated time over CPU time.

Rows, one per model (the README's study and the CommonRoad reference case): CPU time
(``time.process_time``) of ``sra_aug.scenario.run`` once compiled, best and median of 5, the
simulated time, their ratios (the real-time factor; issue 19 asks for >= 50, issue 18 for >= 100),
the right-hand-side evaluations and the load average after the runs.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("vehicle_dlc", "vehicle_commonroad_dlc")


def _row(name: str) -> dict:
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run

    net = load(str(ROOT / "examples" / "models" / f"{name}.yaml"))
    result = run(net)  # compiles (and fills the cache)
    times = []
    for _ in range(5):
        t0 = time.process_time()
        result = run(net)
        times.append(time.process_time() - t0)
    t_sim = float(result.time[-1] - result.time[0])
    best, median = min(times), statistics.median(times)
    return {"bench": "vehicle", "model": name, "t_sim_s": t_sim, "cpu_s": best, "real_time_factor": t_sim / best,
            "cpu_median_s": median, "real_time_factor_median": t_sim / median,
            "nfev": int(result.stats["nfev"]), "states": int(result.stats["n_states"]),
            "load": round(os.getloadavg()[0], 2)}


def run() -> list[dict]:
    return [_row(name) for name in MODELS]


if __name__ == "__main__":
    for row in run():
        print(row)
