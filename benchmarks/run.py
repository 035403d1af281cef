"""Run every benchmark (benchmarks/bench_*.py), print one table, write benchmarks/results.json.

Usage: python benchmarks/run.py [--big] [--only bench_chain,bench_solvers]
(--big adds the 10,000-mass chain; --only runs the named modules, and results.json then holds
their rows alone)

A benchmark module defines ``run()`` (optionally ``run(big=False)``) returning rows (dicts).

BLAS threads are pinned to one before numpy loads, and every ratio is measured within this one
run, so numbers from different machines or runs are never mixed.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import importlib.util  # noqa: E402
import inspect  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

HERE = Path(__file__).resolve().parent


def _modules(only: set[str] | None = None):
    for path in sorted(HERE.glob("bench_*.py")):
        if only is not None and path.stem not in only:
            continue
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        yield path.stem, mod


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.3g}"
    return str(v)


def main(argv: list[str]) -> int:
    big = "--big" in argv
    only = set(argv[argv.index("--only") + 1].split(",")) if "--only" in argv[:-1] else None
    rows = []
    for name, mod in _modules(only):
        print(f"running {name} ...", file=sys.stderr)
        takes_big = "big" in inspect.signature(mod.run).parameters
        rows.extend(mod.run(big=big) if takes_big else mod.run())
    cols = list(dict.fromkeys(k for r in rows for k in r))
    table = [[_fmt(r.get(c, "")) for c in cols] for r in rows]
    widths = [max(len(c), *(len(t[i]) for t in table)) for i, c in enumerate(cols)]
    print("  ".join(c.rjust(w) for c, w in zip(cols, widths)))
    for t in table:
        print("  ".join(v.rjust(w) for v, w in zip(t, widths)))
    from sra_aug.atomic import atomic_write_text

    meta = {"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
            "OPENBLAS_NUM_THREADS": os.environ["OPENBLAS_NUM_THREADS"], "modules": sorted(only) if only else "all"}
    atomic_write_text(HERE / "results.json", json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")
    print(f"wrote {HERE / 'results.json'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(HERE.parent))
    raise SystemExit(main(sys.argv[1:]))
