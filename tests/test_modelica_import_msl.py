"""Original MSL v4.0.0 example sources, imported and simulated, land inside the reference tube.

The tube is the csv-compare one: every signal of the example's comparisonSignals.txt within
2e-3 of the signal's range of the official reference result, at every reference time point.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load
from sra_aug.scenario import run

DATA = Path(__file__).parent / "data" / "msl"
TUBE = 2e-3

EXAMPLES = [
    "Mechanics.Rotational.Examples.First",
    "Mechanics.Rotational.Examples.FirstGrounded",
    "Mechanics.Translational.Examples.Damper",
    "Mechanics.Translational.Examples.Oscillator",
    "Mechanics.Translational.Examples.SignConvention",
    "Mechanics.Translational.Examples.InitialConditions",
    "Electrical.Analog.Examples.CauerLowPassAnalog",
]


def _reference(folder: Path) -> tuple[list[str], np.ndarray]:
    name = folder.name.rsplit(".", 1)[1]
    with open(folder / f"{name}.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_inside_reference_tube(example: str) -> None:
    folder = DATA / example
    name = example.rsplit(".", 1)[1]
    netlist = load(folder / f"{name}.mo")
    header, ref = _reference(folder)
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    assert header == ["time", *signals]
    span = netlist.experiment.t_end - netlist.experiment.t_start
    result = run(netlist, outputs=signals, interval=span / 5000)  # output finer than the reference
    t = ref[:, 0]
    assert abs(result.time[-1] - t[-1]) < 1e-9
    for k, signal in enumerate(signals, start=1):
        expected = ref[:, k]
        width = TUBE * max(float(np.ptp(expected)), 1e-12)
        got = np.interp(t, result.time, result[signal])
        worst = float(np.max(np.abs(got - expected)))
        assert worst <= width, f"{example}: {signal} leaves the tube by {worst / width:.2f} x its width"


def test_names_and_values_follow_the_source() -> None:
    """Rotational.Examples.First: MSL names kept, parameter expressions and start values mapped."""
    netlist = load(DATA / "Mechanics.Rotational.Examples.First" / "First.mo", "Modelica.Mechanics.Rotational.Examples.First")
    comps = {c.name: c for c in netlist.components}
    assert comps["inertia1"].type == "rotational.Inertia" and comps["inertia1"].params == {"J": 0.1}  # J=Jmotor
    assert comps["inertia3"].params == {"J": 2.0} and comps["inertia3"].init == {"w": 0.0}  # J=Jload
    assert comps["inertia2"].init == {"phi": 0.0, "w": 0.0}
    assert comps["spring"].init == {"phi_rel": 0.0}  # phi_rel(fixed=true): the default start, fixed
    assert comps["sine"].params == {"amplitude": 10.0, "f": 5.0}
    assert ["sine.y", "torque.u"] in netlist.connections  # MSL torque.tau is the registry's input u
    # the supports (useSupport=true) sit on the fixed flange, which is what the types assume
    assert ["damper.flange_b", "fixed.flange"] in netlist.connections
    assert netlist.experiment.t_end == 1.0 and netlist.experiment.interval == 0.001
    assert netlist.source.lookup(("components", 2, "params", "J")).line == 16
