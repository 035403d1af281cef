"""The paper's requirement on the drivetrain example: brake from 100 km/h to a stop within 7 s.

By hand (the model's description): brake torque mu * r_eff * nSurfaces * F = 0.4 * 0.1 * 2 * 28 kN
= 2240 N.m on a 0.3 m wheel, deceleration 2240 / 0.3 / (1200 + 1 / 0.3^2) = 6.165 m/s^2: stopped
4.5 s after the pedal, so 7 s after it the speed is 0 and the margin is the full 1 km/h. With
the pad friction reduced by 60 % (the fault library's pad_friction_loss, mu * (1 - scale *
intensity), at intensity 1 and scale 0.6) the deceleration is 2.466 m/s^2 and 7 s after the pedal
the vehicle still runs at 27.78 - 7 * 2.466 = 10.5 m/s: violated by about 10.2 m/s.
"""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app

EXAMPLE = "examples/models/drivetrain_brake.yaml"
V0 = 100 / 3.6
LIMIT = 1 / 3.6
J_EQ = 1200 + 1 / 0.3**2


def decel(mu: float) -> float:
    return mu * 0.1 * 2 * 28000 / 0.3 / J_EQ


runner = CliRunner()


@pytest.fixture(scope="module")
def augmented(tmp_path_factory):
    path = tmp_path_factory.mktemp("drivetrain") / "augmented.yaml"
    res = runner.invoke(app, ["augment", EXAMPLE, "--classes", "component", "--include", "brake", "-o", str(path)])
    assert res.exit_code == 0, res.stderr
    return path


def check(*args: str):
    res = runner.invoke(app, ["check", *args, "--json"])
    return res.exit_code, {r["name"]: r for r in json.loads(res.stdout)["requirements"]}, res.stderr


def test_nominal_drivetrain_stops_within_7_s_with_margin():
    from sra_aug.analysis import features as F
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run

    r = run(load(EXAMPLE))  # the margin below is only meaningful if the run is the one computed by hand
    assert F.initial(r.time, r["vehicle.v"]) == pytest.approx(V0, rel=1e-6)
    t_stop = F.crossing_time(r.time, r["vehicle.v"], LIMIT, "falling")
    assert t_stop - 1.0 == pytest.approx((V0 - LIMIT) / decel(0.4), abs=0.02)
    code, out, err = check(EXAMPLE)
    stop = out["stop_within_7s"]
    assert code == 0, err
    assert stop["result"] == "fulfilled"
    assert stop["margin"] == pytest.approx(LIMIT, abs=1e-3)  # standing still: the whole 1 km/h


def test_neutral_fault_keeps_the_nominal_outcome(augmented):
    code, out, _ = check(str(augmented))
    assert code == 0 and out["stop_within_7s"]["margin"] == pytest.approx(LIMIT, abs=1e-3)


def test_brake_friction_reduced_by_60_percent_violates(augmented):
    code, out, err = check(
        str(augmented), "--set", "brake.pad_friction_loss.intensity=1", "--set", "brake.pad_friction_loss.scale=0.6"
    )
    stop = out["stop_within_7s"]
    assert code == 1, err
    assert stop["result"] == "violated"
    v7 = V0 - 7 * decel(0.4 * 0.4)
    assert stop["margin"] == pytest.approx(LIMIT - v7, abs=0.05)


def test_same_violation_via_the_friction_parameter():
    code, out, _ = check(EXAMPLE, "--set", "brake.mu=0.16")
    assert code == 1
    assert out["stop_within_7s"]["margin"] == pytest.approx(LIMIT - (V0 - 7 * decel(0.16)), abs=0.05)


@pytest.mark.parametrize("rtol", [1e-4, 1e-8])
@pytest.mark.parametrize("interval", [None, 0.05])
def test_stopping_time_does_not_depend_on_tolerance_or_grid(rtol, interval):
    """Speed falls linearly (|v''| = 0 between events), so only the solver's error remains: the
    stopping time to 1 km/h must match the closed form within 10 rtol * V0 / deceleration."""
    from sra_aug.analysis import features as F
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run

    r = run(load(EXAMPLE), rtol=rtol, interval=interval)
    t_pedal = F.crossing_time(r.time, r["pedal.y"], 14000.0)
    t_stop = F.crossing_time(r.time, r["vehicle.v"], LIMIT, "falling")
    assert t_pedal == pytest.approx(1.0, abs=1e-9)
    assert abs((t_stop - t_pedal) - (V0 - LIMIT) / decel(0.4)) <= 10 * rtol * V0 / decel(0.4) + 1e-6
