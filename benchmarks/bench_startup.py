"""Start-up, the on-disk compile cache and YAML loading, measured in fresh processes.

Rows:

- ``startup``: wall time of ``sra --help``, ``sra validate`` (the vehicle) and ``python -c pass``
  (the interpreter's own floor, measured in the same run), median and best of 7;
- ``compile_cache``: ``sra simulate --json`` of the vehicle with an empty cache directory and then
  with the entry the first run wrote (median and best of 7 of the warm run), the real-time factor
  of the warm whole-process run (10 s of simulated time) from the median, and the floor of any
  CVODE run: a process that only imports scikit-sundae (which imports ``scipy.optimize``);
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
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VEHICLE = ROOT / "examples" / "models" / "vehicle_dlc.yaml"
SRA = str(Path(sys.executable).parent / "sra")


def _walls(cmd: list[str], env: dict, repeat: int) -> list[float]:
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, env=env, check=True, capture_output=True, cwd=ROOT)
        out.append(time.perf_counter() - t0)
    return out


def _wall(cmd: list[str], env: dict, repeat: int) -> tuple[float, float]:
    """(median, best) wall time of ``cmd`` over ``repeat`` fresh processes."""
    times = _walls(cmd, env, repeat)
    return statistics.median(times), min(times)


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def startup_row(env: dict) -> dict:
    floor, floor_best = _wall([sys.executable, "-c", "pass"], env, 7)
    helped, helped_best = _wall([SRA, "--help"], env, 7)
    valid, valid_best = _wall([SRA, "validate", str(VEHICLE)], env, 7)
    return {"benchmark": "startup", "load": _load(), "python_floor_s": floor, "python_floor_best_s": floor_best,
            "help_s": helped, "help_best_s": helped_best, "validate_s": valid, "validate_best_s": valid_best}


def cache_row(env: dict) -> dict:
    with tempfile.TemporaryDirectory() as d:
        env = {**env, "SRA_CACHE_DIR": d}
        cmd = [SRA, "simulate", str(VEHICLE), "--json"]
        (cold,) = _walls(cmd, env, 1)
        warm, warm_best = _wall(cmd, env, 7)
        (off,) = _walls(cmd, {**env, "SRA_CACHE": "off"}, 1)
    cvode, _ = _wall([sys.executable, "-c", "import sksundae.cvode"], env, 7)
    return {"benchmark": "compile_cache", "model": VEHICLE.name, "load": _load(), "cold_s": cold, "warm_s": warm,
            "warm_best_s": warm_best, "off_s": off, "warm_vs_cold_speedup": cold / warm,
            "warm_realtime_factor": 10.0 / warm, "cvode_import_s": cvode}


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
