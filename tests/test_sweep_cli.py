"""`sra sweep`, `sra plot`, `sra report`, `sra fmea` through the CLI: stdout, stderr, exit codes."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.sweep.evaluate import FunctionModel
from sra_aug.sweep.execute import run_sweep
from sra_aug.sweep.plan import make_plan, parse_fault_option
from sra_aug.sweep.runner_local import LocalRunner
from sweep_toy import toy

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]

FAULTS = """
faults:
  - {name: sticking1, class: connector, kind: sticking, domain: rotational, target: hub.flange_b, element: sticking1, intensity: 0}
  - {name: open1, class: connector, kind: broken, domain: rotational, target: hub.flange_b, element: open1, active: false}
"""


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text((ROOT / "examples/models/drivetrain_brake.yaml").read_text() + FAULTS)
    return path


@pytest.fixture
def toy_sweep(tmp_path):
    plan = make_plan([parse_fault_option("leak=0:1:0.25")], "one-at-a-time")
    table = tmp_path / "toy" / "sweep.csv"
    with LocalRunner(1) as r:
        run_sweep(FunctionModel(toy, ("pressure", "supply")), plan, table, r, threshold_tol=0.05,
                  model_info={"name": "toy", "faults": {"leak": {"kind": "leakage", "target": "node1"}}})
    return table


def _files(folder: Path) -> set:
    return {p.name for p in folder.rglob("*") if p.is_file()}


def test_unknown_fault_is_an_input_error_and_writes_nothing(model, tmp_path):
    before = _files(tmp_path)
    res = runner.invoke(app, ["sweep", str(model), "--fault", "stiking1=0:1:0.1", "-o", str(tmp_path / "s.csv")])
    assert res.exit_code == 2
    assert "did you mean 'sticking1'" in res.stderr and "Traceback" not in res.stderr
    assert res.stdout == ""
    assert _files(tmp_path) == before


def test_wrong_quantity_and_plan_over_the_limit(model, tmp_path):
    res = runner.invoke(app, ["sweep", str(model), "--fault", "open1=0,1", "-o", str(tmp_path / "s.csv")])
    assert res.exit_code == 2 and "discrete" in res.stderr
    res = runner.invoke(
        app,
        ["sweep", str(model), "-f", "sticking1=0:1:0.01", "-f", "open1.active", "--mode", "grid", "--limit", "100", "-o", str(tmp_path / "s.csv")],
    )
    assert res.exit_code == 2
    assert "plan: grid, 2 faults, 202 scenarios" in res.stderr and "--yes" in res.stderr
    assert not (tmp_path / "s.csv").exists() and not (tmp_path / "s.manifest.json").exists()


def test_fmea_json_is_only_json(toy_sweep, tmp_path):
    out = tmp_path / "fmea.csv"
    res = runner.invoke(app, ["fmea", str(toy_sweep), "-o", str(out), "--json"])
    assert res.exit_code == 0, res.stderr
    lines = {(d["fault"], d["requirement"]): d for d in json.loads(res.stdout)}
    # the threshold search's runs are rows too: the first violating value lies within tol above 5/12
    assert 5 / 12 < lines[("leak", "pressure")]["violated_from"] <= 5 / 12 + 0.05
    assert lines[("leak", "pressure")]["kind"] == "leakage"
    assert out.read_text().startswith("fault,swept,kind,target,requirement,violated_from")


def test_plot_writes_png_and_svg(toy_sweep, tmp_path):
    res = runner.invoke(app, ["plot", str(toy_sweep), "-o", str(tmp_path / "plots")])
    assert res.exit_code == 0, res.stderr
    written = res.stdout.split()
    assert {Path(p).suffix for p in written} == {".png", ".svg"}
    assert all(Path(p).exists() for p in written)
    res = runner.invoke(app, ["plot", str(toy_sweep), "--format", "pdf"])
    assert res.exit_code == 2 and "png" in res.stderr


def test_report_is_written_atomically_and_self_contained(toy_sweep, tmp_path):
    out = tmp_path / "r.html"
    res = runner.invoke(app, ["report", str(toy_sweep), "-o", str(out)])
    assert res.exit_code == 0, res.stderr
    page = out.read_text()
    assert "Critical intensities" in page and "FMEA draft" in page and "http" not in page
    assert res.stdout == ""


def test_missing_sweep_table(tmp_path):
    res = runner.invoke(app, ["report", str(tmp_path / "nope.csv"), "-o", str(tmp_path / "r.html")])
    assert res.exit_code == 2 and res.stderr.startswith(f"{tmp_path / 'nope.csv'}:1:1: cannot read: No such file")
    assert not (tmp_path / "r.html").exists()


def test_report_includes_the_model_diff(tmp_path):
    from sra_aug.netlist.io import load, save
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    nominal = ROOT / "examples/models/drivetrain_brake.yaml"
    aug = augment(load(nominal), Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",)))
    aug_path = tmp_path / "aug.yaml"
    save(aug.netlist, aug_path)
    plan = make_plan([parse_fault_option("leak=0:1:0.5")], "one-at-a-time")
    table = tmp_path / "sweep.csv"
    with LocalRunner(1) as r:
        run_sweep(FunctionModel(toy, ("pressure", "supply")), plan, table, r, model_info={"name": "aug", "path": str(aug_path)})
    out = tmp_path / "r.html"
    res = runner.invoke(app, ["report", str(table), "--nominal", str(nominal), "-o", str(out)])
    assert res.exit_code == 0, res.stderr
    page = out.read_text()
    assert "Model changes" in page and "brake.pad_friction_loss" in page and page.count("<svg") >= 2


def _fake_prepare(self):
    """Stand-in for simulate + check: stop_within_7s holds while sticking1 < 0.5 (margin 0.5 - x)."""
    from sra_aug.sweep.evaluate import ScenarioCheck

    def run(values):
        x = values["sticking1.intensity"]
        if values["open1.active"]:
            return [ScenarioCheck("stop_within_7s", -1, None, "no braking")]
        return [ScenarioCheck("stop_within_7s", 1 if x < 0.5 else 0, 0.5 - x)]

    return run


def test_sweep_command_end_to_end(model, tmp_path, monkeypatch):
    from sra_aug.sweep.evaluate import NetlistModel

    monkeypatch.setattr(NetlistModel, "prepare", _fake_prepare)
    monkeypatch.setattr(NetlistModel, "check_setup", lambda self, values: None)  # the records have no elements
    out = tmp_path / "s.csv"
    args = ["sweep", str(model), "-f", "sticking1=0:1:0.1", "-f", "open1.active", "--threshold", "--tol", "0.01", "-j", "1", "-o", str(out)]
    res = runner.invoke(app, [*args, "--json"])
    assert res.exit_code == 0, res.stderr
    summary = json.loads(res.stdout)
    assert "plan: one-at-a-time, 2 faults, 12 scenarios plus the threshold search" in res.stderr
    assert summary["failed"] == 0 and summary["rows"] == summary["computed"] > 12
    (t,) = summary["thresholds"]
    assert t["fault"] == "sticking1" and t["lower"] < 0.5 <= t["upper"] and t["upper"] - t["lower"] <= 0.01
    header = out.read_text().splitlines()[0]
    assert header == "scenario,sticking1.intensity,open1.active,stop_within_7s.check,stop_within_7s.margin,status,reason"
    manifest = json.loads((tmp_path / "s.manifest.json").read_text())
    assert manifest["model"]["faults"]["sticking1"]["kind"] == "sticking"
    # resuming a finished sweep computes nothing and writes the same bytes; --quiet keeps stderr empty
    before = out.read_bytes()
    res = runner.invoke(app, [*args, "--resume", "--quiet"])
    assert res.exit_code == 0 and res.stderr == "" and res.stdout == ""
    assert out.read_bytes() == before


def test_a_programming_error_in_a_scenario_is_exit_4_with_its_traceback_not_a_failed_row(model, tmp_path, monkeypatch):
    from sra_aug.sweep import evaluate
    from sra_aug.sweep.evaluate import NetlistModel

    def broken_prepare(self):
        def run(values):
            return [None + values["sticking1.intensity"]]  # a TypeError: a bug, not a scenario's outcome

        return run

    monkeypatch.setattr(NetlistModel, "prepare", broken_prepare)
    monkeypatch.setattr(evaluate, "_PREPARED", {})  # a model of the same digest prepared by an earlier test
    monkeypatch.setattr(NetlistModel, "check_setup", lambda self, values: None)
    monkeypatch.setattr(evaluate, "_PREPARED", {})  # not the function an earlier test prepared for this model
    monkeypatch.setenv("SRA_LOG_DIR", str(tmp_path))
    out = tmp_path / "s.csv"
    res = runner.invoke(app, ["sweep", str(model), "-f", "sticking1=0,0.5", "-j", "1", "-q", "-o", str(out)])
    assert res.exit_code == 4 and "internal error: TypeError" in res.stderr
    (log,) = tmp_path.glob("sra-crash-*.log")
    text = log.read_text()
    assert "Traceback" in text and "test_sweep_cli.py" in text and "TypeError" in text
    assert not out.exists() or "failed" not in out.read_text()
