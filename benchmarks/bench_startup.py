"""Start-up, the on-disk compile cache and YAML loading, measured in fresh processes.

Rows:

- ``startup``: wall time of ``sra --help``, ``sra validate`` (the vehicle) and ``python -c pass``
  (the interpreter's own floor, measured in the same run), best of 5, with bytecode cached as
  in an installed package;
- ``compile_cache``: ``sra simulate --json`` of the vehicle with an empty cache directory and then
  with the entry the first run wrote (best of 3 of the warm run), the real-time factor of the warm
  whole-process run (10 s of simulated time);
- ``yaml_load``: reading the YAML of a generated N-mass chain (``sra_aug.netlist.io.loads``:
  parse, positions, schema validation) against composing the same text with ruamel.yaml's
  pure-Python parser (the reader it replaced) at N = 1000; N = 10,000 with --big (ours only).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "examples" / "models" / "vehicle_dlc.yaml"
SRA = str(Path(sys.executable).parent / "sra")


def _wall(cmd: list[str], env: dict, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, env=env, check=True, capture_output=True, cwd=ROOT)
        best = min(best, time.perf_counter() - t0)
    return best


def startup_row(env: dict) -> dict:
    # as installed: with the modules' bytecode cached (PYTHONDONTWRITEBYTECODE, where set, would
    # make every process compile the sources again); one untimed run writes the caches first
    env = {k: v for k, v in env.items() if k != "PYTHONDONTWRITEBYTECODE"}
    _wall([SRA, "validate", str(VEHICLE)], env, 1)
    floor = _wall([sys.executable, "-c", "pass"], env, 5)
    helped = _wall([SRA, "--help"], env, 5)
    valid = _wall([SRA, "validate", str(VEHICLE)], env, 5)
    return {"benchmark": "startup", "python_floor_s": floor, "help_s": helped, "validate_s": valid}


def cache_row(env: dict) -> dict:
    with tempfile.TemporaryDirectory() as d:
        env = {**env, "SRA_CACHE_DIR": d}
        cmd = [SRA, "simulate", str(VEHICLE), "--json"]
        cold = _wall(cmd, env, 1)
        warm = _wall(cmd, env, 3)
        off = _wall(cmd, {**env, "SRA_CACHE": "off"}, 1)
    return {"benchmark": "compile_cache", "model": VEHICLE.name, "cold_s": cold, "warm_s": warm, "off_s": off,
            "warm_vs_cold_speedup": cold / warm, "warm_realtime_factor": 10.0 / warm}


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
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return [startup_row(env), cache_row(env), *yaml_rows(big)]


if __name__ == "__main__":
    for row in run(big="--big" in sys.argv[1:]):
        print(row)
