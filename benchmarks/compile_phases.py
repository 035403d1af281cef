"""CPU time of each phase of the N-mass chain's compile, in this process (the structure built
afresh: no cache), with ``--base DIR`` the same for another checkout in a child process run
right after, for ratios on a shared machine (run it twice, in both orders, to see the noise).

Each phase is a function of :mod:`sra_aug.sim.build` (of ``sim/compile.py`` in a checkout from
before it) or :mod:`sra_aug.sim.stages` timed where it is called (``_affine_split`` includes ``_linear_in`` and the ``affine`` function's code;
``code:NAME`` is the code generation of one function). The first row is the whole compile.

    python benchmarks/compile_phases.py 2000
    python benchmarks/compile_phases.py 2000 --base /tmp/base
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

HERE = Path(__file__).resolve().parent
BUILD_PHASES = ("flatten", "eliminate_aliases", "analyse", "sort_blocks", "_check_orphans", "_affine_split",
                "_linear_in")
STAGE_PHASES = ("naming", "relation_modes", "hoist_constant_linear", "start_values")


def measure(n: int) -> dict[str, float]:
    """{phase: CPU seconds} of one compile of the n-mass chain (``compile``: the whole of it)."""
    sys.path.insert(0, str(HERE))
    from bench_chain import chain_model

    from sra_aug.sim import stages
    from sra_aug.sim.compile import compile_model

    try:
        from sra_aug.sim import build
    except ImportError:  # a checkout from before sim/build.py: the passes were in sim/compile.py
        from sra_aug.sim import compile as build

    times: dict[str, float] = defaultdict(float)

    def timed(module, name: str, label_of=None) -> None:
        original = getattr(module, name)

        def run(*args, **kwargs):
            t0 = time.process_time()
            try:
                return original(*args, **kwargs)
            finally:
                times[label_of(args) if label_of else name] += time.process_time() - t0
        setattr(module, name, run)

    for name in BUILD_PHASES:
        timed(build, name)
    for name in STAGE_PHASES:
        timed(stages, name)
    for name in ("_function", "_parameter_function"):
        timed(build, name, lambda args: f"code:{args[0]}")
    model = chain_model(n)
    t0 = time.process_time()
    compile_model(model)
    return {"compile": time.process_time() - t0, **times}


def main(argv: list[str]) -> None:
    n = int(argv[0])
    if "--json" in argv:
        print(json.dumps(measure(n)))
        return
    ours = measure(n)
    base = None
    if "--base" in argv:
        tree = argv[argv.index("--base") + 1]
        out = subprocess.run([sys.executable, str(Path(__file__).resolve()), str(n), "--json"], check=True,
                             capture_output=True, text=True, env={**os.environ, "PYTHONPATH": tree, "SRA_CACHE": "off"})
        base = json.loads(out.stdout)
    print(f"chain of {n} masses, CPU s (load {os.getloadavg()[0]:.2f})" + ("   base   ratio" if base else ""))
    for phase, t in ours.items():
        row = f"  {phase:24s} {t:7.2f}"
        if base and phase in base:
            row += f"  {base[phase]:7.2f}  {t / base[phase]:5.2f}" if base[phase] else f"  {base[phase]:7.2f}"
        print(row)


if __name__ == "__main__":
    main(sys.argv[1:])
