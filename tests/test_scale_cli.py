"""`sra scale`: stdout, stderr and exit codes checked separately; the written model re-read."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from scale_models import F_PUSH, PUSHED_MASS, augmented
from sra_aug.cli import app
from sra_aug.netlist.io import load, save
from sra_aug.scale.estimate import STICK_FACTOR

runner = CliRunner(mix_stderr=False) if "mix_stderr" in CliRunner.__init__.__code__.co_varnames else CliRunner()


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "aug.yaml"
    save(augmented(PUSHED_MASS, ("sticking",)), path)
    return path


def test_json_has_estimates_and_verification_only_on_stdout(model, tmp_path):
    out = tmp_path / "scaled.yaml"
    res = runner.invoke(app, ["scale", str(model), "-o", str(out), "--json"])
    assert res.exit_code == 0, res.stderr
    data = json.loads(res.stdout)
    est = {e["fault"]: e for e in data["estimates"]}
    assert est["sticking1"]["scale"] == pytest.approx(STICK_FACTOR * F_PUSH)
    row = data["verification"][0]
    assert row["fault"] == "sticking1" and row["maximal"] is True and row["sensitive"] is True
    assert "scales written" in res.stderr
    fault = next(f for f in load(out).faults if f.name == "sticking1")
    assert fault.scale == pytest.approx(STICK_FACTOR * F_PUSH)
    assert fault.scale_method["rule"].startswith(f"{STICK_FACTOR:g} x")


def test_table_without_output_writes_nothing(model, tmp_path):
    res = runner.invoke(app, ["scale", str(model), "--no-verify"])
    assert res.exit_code == 0, res.stderr
    assert "sticking1" in res.stdout and "fault" in res.stdout.splitlines()[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["aug.yaml"]


def test_bad_method_exits_2_and_writes_nothing(model, tmp_path):
    out = tmp_path / "scaled.yaml"
    res = runner.invoke(app, ["scale", str(model), "--method", "volts", "-o", str(out)])
    assert res.exit_code == 2
    assert "unknown scale method 'volts'" in res.stderr
    assert res.stdout == "" and not out.exists()
    assert "Traceback" not in res.stderr


def test_help_has_an_example():
    res = runner.invoke(app, ["scale", "--help"])
    assert res.exit_code == 0 and "Example: sra scale" in res.stdout


def test_json_is_strict_when_a_resistance_is_not_measurable(tmp_path):
    """A port without flow has an infinite resistance: JSON gets null, not Infinity."""
    from scale_models import DIVIDER

    path = tmp_path / "aug.yaml"
    save(augmented(DIVIDER, ("loose_contact",)), path)
    res = runner.invoke(app, ["scale", str(path), "--no-verify", "--json"])
    assert res.exit_code == 0, res.stderr
    data = json.loads(res.stdout, parse_constant=lambda c: pytest.fail(f"non-standard JSON constant {c}"))
    # the capacitor pin C1.p: charged to its steady state from the start, it carries no current
    kept = {e["fault"]: e for e in data["estimates"]}["looseContact7"]
    assert kept["scale"] is None and kept["nominal"]["component_resistance"] is None


def test_solvable_is_judged_by_solver_effort_so_the_output_is_the_same_everywhere(tmp_path):
    """The verdict compares right-hand-side evaluations (machine-independent), not CPU seconds:
    two runs print the same bytes, and each row's ratio is the counts' ratio."""
    from scale_models import DIVIDER

    from sra_aug.scale.nominal import counted_run, with_all_outputs
    from sra_aug.scale.verify import EVALUATION_FLOOR

    path = tmp_path / "aug.yaml"
    save(augmented(DIVIDER, ("short_to_ground",)), path)
    scaled = tmp_path / "scaled.yaml"
    first, second = (runner.invoke(app, ["scale", str(path), "--json", "-o", str(scaled)]) for _ in range(2))
    assert first.exit_code == 0 and first.stdout == second.stdout
    data = json.loads(first.stdout)
    full = with_all_outputs(load(scaled))  # the rows verify the estimated scales
    nominal = counted_run(full)[1]
    assert data["nominal_evaluations"] == nominal > 0
    row = data["verification"][0]
    at_1 = counted_run(full, {f"{row['fault']}.intensity": 1.0})[1]
    assert row["effort_ratio"] == pytest.approx(at_1 / max(nominal, EVALUATION_FLOOR), abs=5e-4)  # printed to 3 digits


def test_faults_the_drivetrain_does_not_have_are_named_with_what_it_has(tmp_path):
    """`sra scale aug.yaml --faults leakage1,sticking1` on the augmented drivetrain: there is no
    hydraulics, so no leakage1; a clear exit 2 that says which kinds there are, at once."""
    from pathlib import Path

    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    drivetrain = load(Path(__file__).resolve().parents[1] / "examples/models/drivetrain_brake.yaml")
    path = tmp_path / "aug.yaml"
    save(augment(drivetrain, Selection()).netlist, path)
    res = runner.invoke(app, ["scale", str(path), "--faults", "leakage1,sticking1", "--method", "power", "--json"])
    assert res.exit_code == 2 and res.stdout == ""
    assert "no fault named 'leakage1'" in res.stderr and "sticking" in res.stderr and "sra faults" in res.stderr
    res = runner.invoke(app, ["scale", str(path), "--faults", "sticking1", "--method", "power", "--no-verify", "--json"])
    assert res.exit_code == 0 and [e["fault"] for e in json.loads(res.stdout)["estimates"]] == ["sticking1"]
