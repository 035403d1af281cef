"""`sra check` with a stand-in simulator: exit codes, table, JSON, errors (stdout/stderr apart)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import SimulationError
from sra_aug.sim.result import Result

MODEL = """\
sra: 1
model: braking
components:
  - {name: vehicle, type: translational.Mass, params: {m: 1200 kg}}
requirements:
  - name: stop
    assert: ['at(vehicle.v, cross(pedal.y, 0.5) + 7) < q(1, "km/h")']
  - name: gentle
    assert: ['max(abs(vehicle.a)) < 8']
    validity: 'max(pedal.y) - 0.5'
"""


def braking(decel: float, pedal: bool = True) -> Result:
    """A vehicle at 100 km/h braking with constant deceleration from 1 s (pedal ramps 0.9..1.1 s)."""
    t = np.linspace(0.0, 8.0, 801)
    on = np.clip((t - 0.9) / 0.2, 0.0, 1.0) if pedal else np.zeros_like(t)
    v = np.maximum(100 / 3.6 - decel * np.clip(t - 1.0, 0.0, None), 0.0) if pedal else np.full_like(t, 100 / 3.6)
    return Result(t, {"vehicle.v": v, "vehicle.a": -np.gradient(v, t), "pedal.y": on})


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text(MODEL)
    return path


@pytest.fixture
def fake_run(monkeypatch):
    """Stand in for sra_aug.scenario.run: the deceleration comes from --set decel=..."""
    calls = []

    def run(netlist, overrides):
        calls.append(overrides)
        if overrides.get("crash"):
            raise SimulationError("Newton iteration did not converge at t = 3.2 s")
        if overrides.get("fail"):
            return Result(np.linspace(0, 3, 31), {"vehicle.v": np.zeros(31)}, status="failed", message="step too small")
        return braking(float(overrides.get("decel", 6.0)), pedal=not overrides.get("nopedal", False))

    monkeypatch.setattr("sra_aug.scenario.run", run)
    return calls


runner = CliRunner()  # click >= 8.2 keeps stdout and stderr apart


def test_fulfilled_exits_0_with_a_table(model, fake_run):
    res = runner.invoke(app, ["check", str(model)])
    assert res.exit_code == 0, res.stderr
    lines = res.stdout.splitlines()
    assert lines[0].split() == ["requirement", "result", "margin", "decided", "by"]
    stop = next(line for line in lines if line.startswith("stop"))
    assert stop.split()[1] == "fulfilled"
    assert float(stop.split()[2]) == pytest.approx(1 / 3.6, rel=1e-6)  # stopped: v = 0 < 1 km/h
    assert res.stderr == ""


def test_violated_exits_1_and_json_is_only_json(model, fake_run):
    res = runner.invoke(app, ["check", str(model), "--set", "decel=2.46", "--json"])
    assert res.exit_code == 1
    data = json.loads(res.stdout)
    stop = next(r for r in data["requirements"] if r["name"] == "stop")
    assert stop["result"] == "violated" and stop["value"] == 0
    assert stop["margin"] == pytest.approx(1 / 3.6 - (100 / 3.6 - 2.46 * 7), rel=1e-6)
    assert fake_run[-1] == {"decel": 2.46}
    assert data["settings"] == {"decel": 2.46}


def test_not_applicable_is_undecided_and_exits_0(model, fake_run):
    res = runner.invoke(app, ["check", str(model), "--set", "nopedal=true", "--json"])
    assert res.exit_code == 0
    out = {r["name"]: r for r in json.loads(res.stdout)["requirements"]}
    assert out["stop"]["result"] == "undecided" and "no rising crossing" in out["stop"]["reason"]
    assert out["gentle"]["result"] == "undecided" and out["gentle"]["decided_by"] == "validity"


@pytest.mark.parametrize("flag, message", [("fail=true", "step too small"), ("crash=true", "did not converge")])
def test_a_failed_simulation_is_undecided_and_exits_3(model, fake_run, flag, message):
    res = runner.invoke(app, ["check", str(model), "--set", flag])
    assert res.exit_code == 3
    assert message in res.stderr
    assert all("undecided" in line for line in res.stdout.splitlines()[1:])


def test_bad_expression_is_exit_2_before_simulating(tmp_path, fake_run):
    path = tmp_path / "bad.yaml"
    path.write_text(MODEL.replace("max(abs(vehicle.a)) < 8", "max(abs(vehicle.a)) < 8 +"))
    res = runner.invoke(app, ["check", str(path)])
    assert res.exit_code == 2
    assert res.stdout == ""
    assert res.stderr.startswith(f"{path}:9:") and "syntax error" in res.stderr
    assert fake_run == []  # nothing was simulated


def test_unknown_signal_is_exit_2_with_a_suggestion(tmp_path, fake_run):
    path = tmp_path / "bad.yaml"
    path.write_text(MODEL.replace("max(abs(vehicle.a))", "max(abs(vehicle.acc))"))
    res = runner.invoke(app, ["check", str(path)])
    assert res.exit_code == 2
    assert "unknown signal 'vehicle.acc' (did you mean 'vehicle.a'?)" in res.stderr
    assert res.stderr.startswith(f"{path}:9:")


def test_bad_set_and_missing_requirements(model, tmp_path, fake_run):
    res = runner.invoke(app, ["check", str(model), "--set", "decel"])
    assert res.exit_code == 2 and "expected NAME=VALUE" in res.stderr
    bare = tmp_path / "bare.yaml"
    bare.write_text(MODEL.split("requirements:")[0])
    res = runner.invoke(app, ["check", str(bare)])
    assert res.exit_code == 2 and "has no requirements" in res.stderr


@pytest.mark.parametrize("sets, message", [
    (["decel=1e400"], "--set decel: the value must be finite, got 1e400"),
    (["decel=" + "9" * 5000], "--set decel: the value must be finite, got 9999"),
    (["decel=nan"], "--set decel: the value must be finite, got nan"),
    (["decel=4", "decel=5"], "--set decel: given twice"),
])
def test_odd_set_values_are_refused_before_simulating(model, fake_run, sets, message):
    res = runner.invoke(app, ["check", str(model), *[a for s in sets for a in ("--set", s)]])
    assert res.exit_code == 2 and res.stdout == "" and fake_run == []
    assert res.stderr.startswith("<option --set>:1:") and message in res.stderr and len(res.stderr) < 200


def test_a_separate_requirements_file(model, tmp_path, fake_run):
    reqs = tmp_path / "reqs.yaml"
    reqs.write_text("requirements:\n  - name: late\n    assert: ['cross(pedal.y, 0.5) > 2']\n")
    res = runner.invoke(app, ["check", str(model), "-r", str(reqs), "--json"])
    assert res.exit_code == 1
    (only,) = json.loads(res.stdout)["requirements"]
    assert only["name"] == "late" and only["margin"] == pytest.approx(1.0 - 2.0, abs=1e-9)
    reqs.write_text("requirements:\n  - name: late\n    asert: ['1']\n")
    res = runner.invoke(app, ["check", str(model), "-r", str(reqs)])
    assert res.exit_code == 2 and res.stderr.startswith(f"{reqs}:3:5: unknown key 'asert'")


def test_rc_lowpass_end_to_end_with_the_real_simulator(tmp_path):
    """v(C1) reaches 9 V 0.1 s * ln(10) = 0.230 s after the step; with R = 2 kOhm it takes 0.461 s."""
    reqs = tmp_path / "reqs.yaml"
    reqs.write_text("requirements:\n  - name: charged\n    assert: ['cross(C1.v, 9) - 0.1 < 0.3']\n")
    res = runner.invoke(app, ["check", "examples/models/rc_lowpass.yaml", "-r", str(reqs), "--json"])
    assert res.exit_code == 0, res.stderr
    (out,) = json.loads(res.stdout)["requirements"]
    assert out["result"] == "fulfilled" and out["margin"] == pytest.approx(0.3 - 0.1 * np.log(10), abs=2e-4)
    res = runner.invoke(app, ["check", "examples/models/rc_lowpass.yaml", "-r", str(reqs), "--set", "R1.R=2k"])
    assert res.exit_code == 1
    (line,) = [row for row in res.stdout.splitlines() if row.startswith("charged")]
    assert line.split()[1] == "violated" and float(line.split()[2]) == pytest.approx(0.3 - 0.2 * np.log(10), abs=4e-4)
