"""The laws shared by translational and rotational mechanics (library/components/mechanics.py).

Each shared law is written once over the domain record; these tests check that the two records are
consistent (units of derived quantities follow from the flange units) and that the rotational
type is exactly the translational one with s/phi, f/tau, v/w renamed.
"""

from __future__ import annotations

import pytest

from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.library.components import rotational, translational
from sra_aug.units import dimension_of

RENAME = {"s": "phi", "f": "tau", "v": "w", "s_rel": "phi_rel", "v_rel": "w_rel", "s_rel0": "phi_rel0",
          "s0": "phi0", "F": "tau", "s_support": "phi_support"}
PAIRS = [("Spring", "Spring"), ("Damper", "Damper"), ("SpringDamper", "SpringDamper"), ("Fixed", "Fixed"),
         ("Force", "Torque"), ("ConstantForce", "ConstantTorque"), ("StepForce", "StepTorque"),
         ("PositionSensor", "AngleSensor"), ("SpeedSensor", "SpeedSensor"), ("ForceSensor", "TorqueSensor")]


def _dim_ratio(num: str, den: str) -> tuple:
    return tuple(a - b for a, b in zip(dimension_of(num), dimension_of(den)))


@pytest.mark.parametrize("naming", [translational.NAMING, rotational.NAMING], ids=lambda n: n.name)
def test_derived_units_follow_from_the_flange_units(naming):
    assert dimension_of(naming.stiffness_unit) == _dim_ratio(naming.through_unit, naming.across_unit)
    assert dimension_of(naming.damping_unit) == _dim_ratio(naming.through_unit, naming.rate_unit)
    assert dimension_of(naming.rate_unit) == _dim_ratio(naming.across_unit, "s")


def _renamed(name: str) -> str:
    parts = name.split(".")
    return ".".join(RENAME.get(p, p) for p in parts)


@pytest.mark.parametrize("tr_name,rot_name", PAIRS)
def test_rotational_law_is_the_translational_law_renamed(tr_name, rot_name):
    reg = registry()
    tr, rot = reg[f"translational.{tr_name}"], reg[f"rotational.{rot_name}"]
    eqs = tr.equations("X")
    mapping = {}
    for e in eqs:
        for s in ex.free_symbols(e):
            name, order = s.args
            if name.startswith("X."):
                mapping[s] = ex.sym("X." + _renamed(name.removeprefix("X.")), order)
    assert [ex.to_str(e) for e in ex.substitute(eqs, mapping)] == [ex.to_str(e) for e in rot.equations("X")]
    assert [_renamed(p.name) for p in tr.parameters] == [p.name for p in rot.parameters]
    assert [(p.name, p.domain) for p in rot.ports] == [
        (p.name, "rotational" if p.domain == "translational" else p.domain) for p in tr.ports]
    assert tr.tags == rot.tags
