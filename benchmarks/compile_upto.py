"""The chain's compile run to just before or just after one phase, then exit: the difference of
two runs under an instruction counter is that phase's cost, free of the noise of a shared
machine (CPU times of one tree moved by up to 25 % between runs there).

    valgrind --tool=callgrind --callgrind-out-file=/dev/null \\
        python benchmarks/compile_upto.py 300 _affine_split before   # then: after

PHASE is a function of :mod:`sra_aug.sim.build` called once per compile (``flatten``,
``eliminate_aliases``, ``analyse``, ``sort_blocks``, ``_affine_split``).
"""

from __future__ import annotations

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
    original = getattr(compiler, phase)

    def stop(*args, **kwargs):
        if when == "after":
            original(*args, **kwargs)
        os._exit(0)

    setattr(compiler, phase, stop)
    compile_model(chain_model(n))
    raise SystemExit(f"{phase} was not called")


if __name__ == "__main__":
    main()
