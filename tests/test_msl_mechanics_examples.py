"""MSL v4.0.0 mechanics examples, translated by hand into netlists (tests/data/msl/), simulate
inside the csv-compare tube (2e-3 of the time span and of each signal's range) of the official
reference results (modelica/MAP-LIB_ReferenceResults) on every signal of their
comparisonSignals.txt, the friction elements' Integer/Boolean mode signals included.

The reference files are the compared columns of the MSL results, thinned where a straight line
between kept rows reproduces the dropped ones within 1e-5 of the range (README.md beside them)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sra_aug.netlist.io import load
from sra_aug.scenario import run
from sra_aug.sim.compare import compare
from sra_aug.sim.result import read_result

DATA = Path(__file__).parent / "data" / "msl"
EXAMPLES = sorted(p.stem for p in DATA.glob("*.yaml"))


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_inside_reference_tube(example):
    reference = read_result(DATA / f"{example}.csv")
    signals = [n for n in reference.names if n != "time"]
    result = run(load(DATA / f"{example}.yaml"), {}, outputs=signals)
    outside = [d for d in compare(reference, result, tol=2e-3, names=signals) if not d.inside]
    assert not outside, "; ".join(f"{d.name} {d.deviation:.3g} at t = {d.time:g}" for d in outside)


def test_every_example_has_its_reference():
    assert len(EXAMPLES) >= 11
    for example in EXAMPLES:
        assert (DATA / f"{example}.csv").exists()
    assert (DATA / "LICENSE").read_text().startswith("BSD 3-Clause License")
