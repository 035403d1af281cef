"""Where a function of a generated source is: the compiled structure keeps one source of all its
functions (:mod:`sra_aug.sim.codegen` writes each as a top-level ``def`` standing alone), and
parts of it are compiled on their own (the scalar kernels of :mod:`sra_aug.sim.scalar`). A
module of its own so that reading a cached structure loads no code generator.
"""

from __future__ import annotations


def definition_span(source: str, name: str) -> tuple[int, int]:
    """Where the top-level ``def name`` of a generated source (functions of
    :func:`sra_aug.sim.codegen.function_source`, each standing alone) starts and ends."""
    start = 0 if source.startswith(f"def {name}(") else source.index(f"\ndef {name}(") + 1
    end = source.find("\ndef ", start)
    return start, len(source) if end < 0 else end + 1
