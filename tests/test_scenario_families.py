"""A sweep's scenarios prepared per family (scenario.run._families): the parameter vectors built
as one array for scenarios that differ only in live fault intensities are, bit for bit, those
that preparing each scenario on its own gives; other overrides split the families."""

from pathlib import Path

import numpy as np

from sra_aug.netlist.io import load
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from sra_aug.scenario.prepare import ScenarioCache, family
from sra_aug.scenario.run import _families, compiled_scenario

EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "models"


def test_family_vectors_equal_the_scenarios_prepared_one_by_one():
    sel = Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",))
    netlist = augment(load(EXAMPLES / "drivetrain_brake.yaml"), sel).netlist
    (fault,) = [f.name for f in netlist.faults]
    overrides = [{f"{fault}.intensity": v} for v in (0.0, 0.25, 1.0, 0.6)]
    overrides += [{f"{fault}.intensity": v, "vehicle.m": 1500.0} for v in (0.3, 0.9)]
    assert family(netlist, overrides[1])[0] == family(netlist, overrides[2])[0] != family(netlist, overrides[4])[0]
    got, sizes = {}, []
    for compiled, members in _families(netlist, overrides, ScenarioCache()):
        sizes.append(len(members))
        for i, (p, tb) in members:
            got[i] = (compiled.structure.hash, p, tb)
    assert sorted(sizes) == [1, 2, 3]  # intensity 0 (elided), and two families built as arrays
    assert sorted(got) == list(range(len(overrides)))
    for i, ov in enumerate(overrides):
        compiled, params = compiled_scenario(netlist, ov)
        p, tb = compiled.parameter_vector(params)
        assert got[i][0] == compiled.structure.hash and got[i][1].tobytes() == p.tobytes()
        assert got[i][2].keys() == tb.keys() and all(np.array_equal(got[i][2][k], tb[k]) for k in tb)
