"""Start-up, the on-disk compile cache and YAML loading, measured in fresh processes.

Rows:

- ``startup``: ``sra --help``, ``sra validate`` (the vehicle) and ``python -c pass`` (the
  interpreter's own floor, measured in the same run): median and best wall time and median CPU
  time of 7;
- ``compile_cache``: ``sra simulate --json`` of the vehicle with an empty cache directory and then
  with the entry the first run wrote (7 warm runs, as above), the real-time factor of the warm
  whole-process run (10 s of simulated time) from its median wall and CPU time, and the floor of
  any CVODE run: a process that only imports scikit-sundae (which imports ``scipy.optimize``);
- ``yaml_load``: reading the YAML of a generated N-mass chain (``sra_aug.netlist.io.loads``:
  parse, positions, schema validation) against composing the same text with ruamel.yaml's
  pure-Python parser (the reader it replaced) at N = 1000; N = 10,000 with --big (ours only).

Every process runs as in an installed package: the package's bytecode compiled beforehand
(``compileall``, as pip does), ``PYTHONDONTWRITEBYTECODE`` dropped where it is set (it would make
every process compile the sources again). The machine's load average is in every row: on a
shared machine compare figures within one run.
"""

from __future__ import annotations

import compileall
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "examples" / "models" / "vehicle_dlc.yaml"
SRA = str(Path(sys.executable).parent / "sra")


def _runs(cmd: list[str], env: dict, repeat: int) -> tuple[list[float], list[float]]:
    """(wall times, CPU times: user + system) of ``repeat`` fresh processes of ``cmd``. On a shared
    machine the CPU time leaves out the waits for a core that the wall time counts."""
    walls, cpus = [], []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, env=env, check=True, capture_output=True, cwd=ROOT)
        walls.append(time.perf_counter() - t0)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return walls, cpus


def _medians(prefix: str, cmd: list[str], env: dict, repeat: int = 7) -> dict:
    """``<prefix>_s`` (median wall), ``<prefix>_best_s`` and ``<prefix>_cpu_s`` (median CPU time)."""
    walls, cpus = _runs(cmd, env, repeat)
    return {f"{prefix}_s": statistics.median(walls), f"{prefix}_best_s": min(walls),
            f"{prefix}_cpu_s": statistics.median(cpus)}


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def startup_row(env: dict) -> dict:
    return {"benchmark": "startup", "load": _load(), **_medians("python_floor", [sys.executable, "-c", "pass"], env),
            **_medians("help", [SRA, "--help"], env), **_medians("validate", [SRA, "validate", str(VEHICLE)], env)}


def cache_row(env: dict) -> dict:
    with tempfile.TemporaryDirectory() as d:
        env = {**env, "SRA_CACHE_DIR": d}
        cmd = [SRA, "simulate", str(VEHICLE), "--json"]
        (cold,), _ = _runs(cmd, env, 1)
        warm = _medians("warm", cmd, env)
        (off,), _ = _runs(cmd, {**env, "SRA_CACHE": "off"}, 1)
    return {"benchmark": "compile_cache", "model": VEHICLE.name, "load": _load(), "cold_s": cold, **warm, "off_s": off,
            "warm_vs_cold_speedup": cold / warm["warm_s"], "warm_realtime_factor": 10.0 / warm["warm_s"],
            "warm_realtime_factor_cpu": 10.0 / warm["warm_cpu_s"],
            **_medians("cvode_import", [sys.executable, "-c", "import sksundae.cvode"], env)}


def chain_yaml(n: int) -> str:
    import sys as _sys

    _sys.path.insert(0, str(Path(__file__).parent))
    from bench_chain import chain_model

    from sra_aug.netlist.io import dumps
    from sra_aug.netlist.model import Netlist

    m = chain_model(n)
    comps = [{"name": c.name, "type": c.type.name, **({"params": c.params} if c.params else {}),
              **({"init": c.init} if c.init else {})} for c in m.components.values()]
    conns = [[f"{c}.{p}" for c, p in node] for node in m.nodes]
    net = Netlist.model_validate({"sra": 1, "model": m.name, "components": comps, "connections": conns,
                                  "outputs": list(m.outputs), "experiment": {"t_end": 10.0}})
    return dumps(net, "yaml")


def yaml_rows(big: bool) -> list[dict]:
    import io

    from ruamel.yaml import YAML

    from sra_aug.netlist.io import loads

    rows = []
    for n in (1000,) + ((10_000,) if big else ()):
        text = chain_yaml(n)
        t0 = time.perf_counter()
        loads(text, "yaml", f"chain{n}.yaml")
        ours = time.perf_counter() - t0
        row = {"benchmark": "yaml_load", "N": n, "bytes": len(text), "load_s": ours}
        if n <= 1000:
            t0 = time.perf_counter()
            YAML(typ="rt", pure=True).compose(io.StringIO(text))
            row["ruamel_compose_s"] = time.perf_counter() - t0
            row["speedup"] = row["ruamel_compose_s"] / ours
        rows.append(row)
    return rows


def run(big: bool = False) -> list[dict]:
    compileall.compile_dir(ROOT / "sra_aug", quiet=1)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(ROOT)
    return [startup_row(env), cache_row(env), *yaml_rows(big)]


if __name__ == "__main__":
    for row in run(big="--big" in sys.argv[1:]):
        print(row)
