"""Start-up, the on-disk compile cache and YAML loading, measured in fresh processes.

Rows:

- ``startup``: ``sra --help``, ``sra validate`` (the vehicle) and ``python -c pass`` (the
  interpreter's own floor, measured in the same run): median and best wall time and median CPU
  time of 7;
- ``compile_cache``: ``sra simulate --json`` of the vehicle with an empty cache directory and then
  with the entry the first run wrote (7 warm runs, as above), the real-time factor of the warm
  whole-process run (10 s of simulated time) from its median wall and CPU time, and the floor of
  any CVODE run: a process that only imports scikit-sundae, plainly (``cvode_import``: its
  extension modules import ``scipy.optimize``) and as sra does (``cvode_import_sra``:
  :mod:`sra_aug.sim.sundae_import`, without ``scipy.optimize``);
- ``yaml_load``: reading the YAML of a generated N-mass chain (``sra_aug.netlist.io.loads``:
  parse, positions, schema validation) against composing the same text with ruamel.yaml's
  pure-Python parser (the reader it replaced) at N = 1000; N = 10,000 with --big (ours only).

Every process runs as in an installed package: the package's bytecode compiled beforehand
(``compileall``, as pip does), ``PYTHONDONTWRITEBYTECODE`` dropped where it is set (it would make
every process compile the sources again). The machine's load average is in every row (at its
start and end): on a shared machine compare figures within one run. ``--base DIR`` measures
another checkout (``git worktree add --detach /tmp/base main``) in the same run, its processes
alternating with this tree's (keys prefixed ``base_``).

    python benchmarks/bench_startup.py --base /tmp/base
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
VEHICLE = Path("examples") / "models" / "vehicle_dlc.yaml"  # relative to the tree a process runs in
SRA = str(Path(sys.executable).parent / "sra")


class Tree:
    """A checkout whose ``sra_aug`` a process runs (``PYTHONPATH``, working directory); ``label``
    prefixes its keys in a row ("" for this tree, "base_" for ``--base``)."""

    def __init__(self, label: str, root: Path, env: dict) -> None:
        self.label, self.root = label, root
        self.env = {**env, "PYTHONPATH": str(root)}


def _run(cmd: list[str], tree: Tree, env: dict | None = None) -> tuple[float, float]:
    """(wall time, CPU time: user + system) of one fresh process of ``cmd`` in ``tree``. On a
    shared machine the CPU time leaves out the waits for a core that the wall time counts."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, env=env or tree.env, check=True, capture_output=True, cwd=tree.root)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def _medians(prefix: str, cmd: list[str], trees: list[Tree], envs: dict | None = None, repeat: int = 7) -> dict:
    """``<label><prefix>_s`` (median wall), ``_best_s`` and ``_cpu_s`` (median CPU time) of each
    tree; the trees' processes alternate, so a change of the machine's load meets all alike.
    ``envs``: an environment per tree label instead of the tree's own."""
    walls = {t.label: [] for t in trees}
    cpus = {t.label: [] for t in trees}
    for _ in range(repeat):
        for t in trees:
            wall, cpu = _run(cmd, t, (envs or {}).get(t.label))
            walls[t.label].append(wall)
            cpus[t.label].append(cpu)
    out = {}
    for t in trees:
        out.update({f"{t.label}{prefix}_s": statistics.median(walls[t.label]),
                    f"{t.label}{prefix}_best_s": min(walls[t.label]),
                    f"{t.label}{prefix}_cpu_s": statistics.median(cpus[t.label])})
    return out


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def startup_row(trees: list[Tree]) -> dict:
    row = {"benchmark": "startup", "load": _load(), **_medians("python_floor", [sys.executable, "-c", "pass"], trees),
           **_medians("help", [SRA, "--help"], trees), **_medians("validate", [SRA, "validate", str(VEHICLE)], trees)}
    row["load_after"] = _load()
    return row


def cache_row(trees: list[Tree]) -> dict:
    cmd = [SRA, "simulate", str(VEHICLE), "--json"]
    row = {"benchmark": "compile_cache", "model": VEHICLE.name, "load": _load()}
    with tempfile.TemporaryDirectory() as d:
        envs = {t.label: {**t.env, "SRA_CACHE_DIR": str(Path(d) / (t.label or "tree"))} for t in trees}
        for t in trees:
            row[f"{t.label}cold_s"] = _run(cmd, t, envs[t.label])[0]
        row.update(_medians("warm", cmd, trees, envs))
        for t in trees:
            row[f"{t.label}off_s"] = _run(cmd, t, {**envs[t.label], "SRA_CACHE": "off"})[0]
    for t in trees:
        warm, cpu = row[f"{t.label}warm_s"], row[f"{t.label}warm_cpu_s"]
        row.update({f"{t.label}warm_vs_cold_speedup": row[f"{t.label}cold_s"] / warm,
                    f"{t.label}warm_realtime_factor": 10.0 / warm, f"{t.label}warm_realtime_factor_cpu": 10.0 / cpu})
    row.update(_medians("cvode_import", [sys.executable, "-c", "import sksundae.cvode"], trees[:1]))
    row.update(_medians("cvode_import_sra", [sys.executable, "-c", "from sra_aug.sim import sundae_import; "
                                             "sundae_import.cvode()"], trees[:1]))
    row["load_after"] = _load()
    return row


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


def run(big: bool = False, base: Path | None = None) -> list[dict]:
    """The rows; with ``base`` (another checkout, e.g. ``git worktree add --detach /tmp/base
    main``) the start-up and compile-cache rows measure it too, interleaved with this tree."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    trees = [Tree("", ROOT, env)] + ([Tree("base_", base.resolve(), env)] if base is not None else [])
    for t in trees:
        compileall.compile_dir(t.root / "sra_aug", quiet=1)
    return [startup_row(trees), cache_row(trees), *yaml_rows(big)]


if __name__ == "__main__":
    args = sys.argv[1:]
    base = Path(args[args.index("--base") + 1]) if "--base" in args else None
    for row in run(big="--big" in args, base=base):
        print(row)
