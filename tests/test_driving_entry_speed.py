"""A driver's entry speed starts the vehicle it drives (the driver type's StartLink, applied by
scenario.prepare): the body at v_entry, each wheel spinning at v_entry over its rolling radius,
unless the model or the overrides give those start values."""

from pathlib import Path

import pytest

from sra_aug.netlist.io import load
from sra_aug.scenario import run
from sra_aug.scenario.prepare import prepare

MODEL = Path(__file__).resolve().parents[1] / "examples" / "models" / "vehicle_commonroad_dlc.yaml"
WHEELS = ("fl", "fr", "rl", "rr")


def _starts(net, overrides):
    _, params = prepare(net, overrides)
    return params["car.vx.start"], [params[f"car.w_{w}.start"] for w in WHEELS]


def test_entry_speed_sets_body_and_wheel_starts_from_the_run_values():
    net = load(str(MODEL))
    vx, ws = _starts(net, {})
    assert vx == pytest.approx(60 / 3.6) and ws == pytest.approx([60 / 3.6 / 0.344] * 4)
    vx, ws = _starts(net, {"driver.v_entry": "72 km/h", "car.R_wheel": 0.32})
    assert vx == pytest.approx(20.0) and ws == pytest.approx([20.0 / 0.32] * 4)


def test_given_start_values_stay_the_users():
    net = load(str(MODEL))
    vx, ws = _starts(net, {"driver.v_entry": 20.0, "car.vx.start": 15.0})
    assert vx == 15.0 and ws == pytest.approx([20.0 / 0.344] * 4)
    comps = [c.model_copy(update={"init": {"vx": 10.0, "w_fl": 5.0}}) if c.name == "car" else c for c in net.components]
    written = net.model_copy(update={"components": comps})
    written._source = net.source
    _, params = prepare(written, {"driver.v_entry": 20.0})
    assert "car.vx.start" not in params and "car.w_fl.start" not in params  # the file's init holds
    assert params["car.w_rr.start"] == pytest.approx(20.0 / 0.344)


def test_the_car_starts_at_the_entry_speed_and_rolls():
    net = load(str(MODEL))
    r = run(net, {"driver.v_entry": "70 km/h"}, t_end=0.5)
    assert r.ok
    # car.v = sqrt(vx^2 + vy^2 + eps) less its regularisation; no wheel slip to brake the car at the start
    assert r["car.v"][0] == pytest.approx(70 / 3.6, abs=2e-3)
    assert abs(r["car.v"][-1] - 70 / 3.6) < 0.01


def test_the_link_passes_through_a_fault_element_on_the_speed_signal():
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    aug = augment(load(str(MODEL)), Selection(classes=("signal",))).netlist
    speed = [c for c in aug.connections if any(p == "driver.v" for p in c)]
    assert speed and not any(p == "car.v" for p in speed[0])  # an element sits between car and driver
    vx, ws = _starts(aug, {"driver.v_entry": 20.0})
    assert vx == pytest.approx(20.0) and ws == pytest.approx([20.0 / 0.344] * 4)
