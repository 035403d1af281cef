"""CLI: sra simulate, sra compile, sra compare (stdout, stderr and exit codes checked apart)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.sim.result import Result, read_result

RC = """sra: 1
model: rc
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10, t_start: 0.1}}
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: C1, type: electrical.Capacitor, params: {C: 100 uF}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, C1.p]
  - [C1.n, V1.n, G.p]
experiment: {t_end: 1.0}
"""


@pytest.fixture()
def runner():
    try:
        return CliRunner(mix_stderr=False)
    except TypeError:  # click >= 8.2 keeps stderr apart by default
        return CliRunner()


@pytest.fixture()
def rc(tmp_path):
    p = tmp_path / "rc.yaml"
    p.write_text(RC)
    return p


def test_simulate_writes_csv_with_set_and_vars(runner, rc, tmp_path):
    out = tmp_path / "res.csv"
    r = runner.invoke(app, ["simulate", str(rc), "--set", "R1.R=2k", "--vars", "C1.v,R1.i", "--out", str(out)])
    assert r.exit_code == 0, r.stderr
    assert "wrote" in r.stderr and "C1.v" in r.stdout
    res = read_result(out)
    assert res.names == ["C1.v", "R1.i"]
    t = res.time
    exact = np.where(t >= 0.1, 10 * (1 - np.exp(-(t - 0.1) / 0.2)), 0.0)  # tau = 2 kOhm * 100 uF
    assert np.max(np.abs(res["C1.v"] - exact)) < 1e-3


def test_simulate_json_is_only_json(runner, rc):
    r = runner.invoke(app, ["simulate", str(rc), "--vars", "C1.v", "--t-end", "0.5", "--json"])
    assert r.exit_code == 0
    data = json.loads(r.stdout)
    assert data["status"] == "ok" and data["t_end"] == pytest.approx(0.5)
    assert data["signals"]["C1.v"]["final"] == pytest.approx(10 * (1 - np.exp(-4.0)), rel=1e-4)


def test_simulate_bad_set_is_exit_2_without_traceback(runner, rc):
    r = runner.invoke(app, ["simulate", str(rc), "--set", "R1.r=5"])
    assert r.exit_code == 2
    assert "did you mean 'R'" in r.stderr and "Traceback" not in r.stderr
    assert r.stdout == ""


def test_compile_emits_each_stage(runner, rc):
    r = runner.invoke(app, ["compile", str(rc), "--emit", "blt"])
    assert r.exit_code == 0 and r.stdout.startswith("states: C1.v")
    code = runner.invoke(app, ["compile", str(rc), "--emit", "code"]).stdout
    assert "def rest(t, x, p, tb, m, g):" in code and "def affine(p, tb):" in code
    bad = runner.invoke(app, ["compile", str(rc), "--emit", "nope"])
    assert bad.exit_code == 2 and "flat, alias, blt or code" in bad.stderr


def _save(path, t, **signals):
    Result(np.asarray(t, float), {k: np.asarray(v, float) for k, v in signals.items()}).save(path)


def test_compare_inside_and_outside_the_tube(runner, tmp_path):
    t = np.linspace(0, 1, 201)
    _save(tmp_path / "a.csv", t, y=np.sin(2 * np.pi * t))
    _save(tmp_path / "b.csv", t, y=np.sin(2 * np.pi * t) + 1e-3)  # 0.05 % of the range 2
    _save(tmp_path / "c.csv", t, y=np.sin(2 * np.pi * t) + 0.05)
    inside = runner.invoke(app, ["compare", str(tmp_path / "a.csv"), str(tmp_path / "b.csv"), "--tol", "2e-3"])
    assert inside.exit_code == 0 and "inside" in inside.stdout
    outside = runner.invoke(app, ["compare", str(tmp_path / "a.csv"), str(tmp_path / "c.csv"), "--json"])
    assert outside.exit_code == 1
    data = json.loads(outside.stdout)
    assert not data["inside"]
    # the excess over the tube: 0.05 - 2e-3*2 = 0.046, relative to the range 2
    assert data["signals"][0]["deviation"] == pytest.approx(0.046 / 2, rel=1e-2)


def test_compare_tolerates_an_event_shifted_within_the_time_tube(runner, tmp_path):
    t = np.linspace(0, 1, 1001)
    _save(tmp_path / "a.csv", t, y=(t >= 0.5).astype(float))
    _save(tmp_path / "b.csv", t, y=(t >= 0.501).astype(float))  # 1 ms late, tube is 2 ms wide
    _save(tmp_path / "c.csv", t, y=(t >= 0.52).astype(float))
    assert runner.invoke(app, ["compare", str(tmp_path / "a.csv"), str(tmp_path / "b.csv")]).exit_code == 0
    assert runner.invoke(app, ["compare", str(tmp_path / "a.csv"), str(tmp_path / "c.csv")]).exit_code == 1


def test_failed_simulation_exits_3_and_writes_the_partial_result(runner, rc, tmp_path, monkeypatch):
    import sra_aug.scenario as scenario
    from sra_aug.errors import SimulationError

    def failing(netlist, overrides=None, **kw):
        partial = Result(np.array([0.0, 0.25]), {"C1.v": np.array([0.0, 1.0])}, status="failed",
                         message="solver failed at t = 0.25")
        raise SimulationError("solver failed at t = 0.25: step size too small", partial=partial, time=0.25)

    monkeypatch.setattr(scenario, "run", failing)
    out = tmp_path / "part.csv"
    r = runner.invoke(app, ["simulate", str(rc), "--out", str(out)])
    assert r.exit_code == 3 and "solver failed at t = 0.25" in r.stderr
    assert r.stdout == ""
    np.testing.assert_array_equal(read_result(out)["C1.v"], [0.0, 1.0])


def test_simulate_plots_the_kept_signals(runner, rc, tmp_path):
    png = tmp_path / "rc.png"
    r = runner.invoke(app, ["simulate", str(rc), "--vars", "C1.v", "--plot", str(png)])
    assert r.exit_code == 0, r.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


ROLLING = """sra: 1
model: rolling
components:
  - {name: vehicle, type: translational.Mass, params: {m: 1200 kg}, init: {v: 10}}
  - {name: wheel, type: rotational.IdealRollingWheel, params: {radius: 0.3 m}}
  - {name: hub, type: rotational.Inertia, params: {J: 1 kg.m2}, init: {w: 1}}
connections:
  - [vehicle.flange_a, wheel.flange_b]
  - [wheel.flange_a, hub.flange_a]
experiment: {t_end: 1.0}
"""


TWO_INERTIAS = """sra: 1
model: two_inertias
components:
  - {name: left, type: rotational.Inertia, params: {J: 1 kg.m2}, init: {w: 1}}
  - {name: right, type: rotational.Inertia, params: {J: 2 kg.m2}, init: {w: 2}}
connections:
  - [left.flange_b, right.flange_a]
experiment: {t_end: 1.0}
"""


def test_two_fixed_inits_on_rigidly_connected_inertias_name_both_at_their_lines(runner, tmp_path):
    p = tmp_path / "two.yaml"
    p.write_text(TWO_INERTIAS)
    r = runner.invoke(app, ["simulate", str(p), "--out", str(tmp_path / "res.csv")])
    assert r.exit_code == 2 and "Traceback" not in r.stderr
    # one speed for both, so one init is an initial equation that the other contradicts
    assert r.stderr.startswith(f"{p}:5:5: the initial values are over-specified: cannot satisfy right.w = 2 (it would be 1)")
    assert f"'right' at {p}:5:5, 'left' at {p}:4:5" in r.stderr


def test_over_specified_inits_exit_2_naming_the_variables(runner, tmp_path):
    p = tmp_path / "rolling.yaml"
    p.write_text(ROLLING)
    out = tmp_path / "res.csv"
    r = runner.invoke(app, ["simulate", str(p), "--out", str(out)])
    assert r.exit_code == 2
    assert r.stdout == ""
    assert "over-specified" in r.stderr and "vehicle.v" in r.stderr and "hub.w" in r.stderr
    # located like a structural error: at the first component, both listed at their lines (4 and 6)
    assert r.stderr.startswith(f"{p}:4:5: the initial values are over-specified")
    assert f"'vehicle' at {p}:4:5, 'hub' at {p}:6:5" in r.stderr
    assert "Traceback" not in r.stderr and not out.exists()
    # consistent once the hub's init matches v/r
    p.write_text(ROLLING.replace("init: {w: 1}", "init: {w: 33.333333333333336}"))
    r = runner.invoke(app, ["simulate", str(p), "--vars", "vehicle.v", "--json"])
    assert r.exit_code == 0, r.stderr
