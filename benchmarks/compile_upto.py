"""The chain's compile run to just before or just after one phase, then exit: the difference of
two runs under an instruction counter is that phase's cost, free of the noise of a shared
machine (CPU times of one tree moved by up to 25 % between runs there).

    valgrind --tool=callgrind --callgrind-out-file=/dev/null \\
        python benchmarks/compile_upto.py 300 _affine_split before   # then: after

PHASE is a function of :mod:`sra_aug.sim.build` called once per compile (``flatten``,
``eliminate_aliases``, ``analyse``, ``sort_blocks``, ``_affine_split``), or ``MODULE.NAME`` a
function of another module of :mod:`sra_aug.sim` as the compiler calls it (``stages.naming``);
``NAME#K`` stops at its K-th call (``shapes.source#2``: the ``affine`` function's code by shape,
``#1`` is ``initial``'s, ``#3`` ``hoisted``'s).
"""

from __future__ import annotations

import importlib
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_chain import chain_model  # noqa: E402

import sra_aug.sim.build as compiler  # noqa: E402
from sra_aug.sim.compile import compile_model  # noqa: E402


def main() -> None:
    n, phase, when = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    if when not in ("before", "after"):
        raise SystemExit("usage: compile_upto.py N PHASE before|after")
    name, _, k = phase.partition("#")
    module = compiler
    if "." in name:
        module_name, name = name.rsplit(".", 1)
        module = importlib.import_module(f"sra_aug.sim.{module_name}")
    original = getattr(module, name)
    calls = [0]

    def stop(*args, **kwargs):
        calls[0] += 1
        if calls[0] < int(k or 1):
            return original(*args, **kwargs)
        if when == "after":
            original(*args, **kwargs)
        os._exit(0)

    setattr(module, name, stop)
    compile_model(chain_model(n))
    raise SystemExit(f"{phase} was not called")


if __name__ == "__main__":
    main()
