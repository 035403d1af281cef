"""MSL v4.0.0 examples (electrical, thermal, blocks), rebuilt from the library as netlists, land
inside the 2e-3 tube of the official reference results on every signal of their
comparisonSignals.txt (tests/data/msl/README.md)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sra_aug.netlist.io import load
from sra_aug.scenario import run
from sra_aug.sim.compare import compare
from sra_aug.sim.result import read_result

DATA = Path(__file__).parent / "data" / "msl"

EXAMPLES = ["TwoMasses", "ControlledTemperature", "CauerLowPassAnalog", "CharacteristicIdealDiodes",
            "HeatingRectifier", "Rectifier", "PID_Controller"]


@pytest.mark.parametrize("name", EXAMPLES)
def test_example_inside_the_reference_tube(name):
    reference = read_result(DATA / f"{name}.csv")
    result = run(load(DATA / f"{name}.yaml"), {})
    assert result.status == "ok"
    deviations = compare(reference, result, tol=2e-3)
    assert len(deviations) == len(reference.names) - ("time" in reference.names)
    outside = [(d.name, d.deviation, d.time) for d in deviations if not d.inside]
    assert not outside, outside
