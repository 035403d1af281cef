"""Analysis: signal features and three-valued requirements (the paper's section 4).

:func:`evaluate_requirements` judges one simulation result; :func:`compile_requirements` builds a
:class:`RequirementSet` once for a sweep that judges many.
"""

from sra_aug.analysis.requirements import (
    FULFILLED,
    UNDECIDED,
    VIOLATED,
    AssertionOutcome,
    Outcome,
    RequirementSet,
    compile_requirements,
    evaluate_requirements,
)

__all__ = [
    "FULFILLED",
    "UNDECIDED",
    "VIOLATED",
    "AssertionOutcome",
    "Outcome",
    "RequirementSet",
    "compile_requirements",
    "evaluate_requirements",
]
