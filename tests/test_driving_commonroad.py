"""sra's CommonRoad reference case against CommonRoad's multi-body model at one entry speed.

The full comparison (pass speeds in 5 km/h steps, nominal and with LMUX = LMUY = 0.6) is
``python benchmarks/commonroad_reference.py`` (docs/driving.md); this repeats its 60 km/h nominal
point: both pass, and the peaks of lateral acceleration and path deviation agree within 10 %.
Skipped where ``commonroad-vehicle-models`` (not a dependency of sra) is not installed.
"""

import sys
from pathlib import Path

import pytest

pytest.importorskip("vehiclemodels")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import commonroad_reference as reference  # noqa: E402


def test_the_lane_change_at_60_kmh_agrees_with_the_multi_body_model():
    ref = reference.reference_run(60.0)
    own = reference.sra_run(60.0)
    assert ref["pass"] and own["pass"]
    assert own["ay_peak"] == pytest.approx(ref["ay_peak"], rel=0.10)
    assert own["dev_peak"] == pytest.approx(ref["dev_peak"], rel=0.10)
    assert 4.0 < ref["ay_peak"] < 5.5  # a lane change, not a creep: about half the grip
