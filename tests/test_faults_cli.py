"""`sra faults` and `sra set`: stdout, stderr and exit codes checked separately."""

import json

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.io import load, save
from test_faults_values import faulty_rc

runner = CliRunner(mix_stderr=False) if "mix_stderr" in CliRunner.__init__.__code__.co_varnames else CliRunner()


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "aug.yaml"
    save(faulty_rc(), path)
    return path


def test_faults_json_lists_every_record(model):
    res = runner.invoke(app, ["faults", str(model), "--json"])
    assert res.exit_code == 0, res.stderr
    rows = json.loads(res.stdout)
    assert [r["name"] for r in rows] == ["looseContact1", "shortToGround1", "R1.R", "R1.open"]
    assert rows[2] == {"name": "R1.R", "class": "component", "kind": "parametric", "domain": "electrical",
                       "target": "R1", "element": "R1", "parameter": "R", "function": "multiplicative",
                       "scale": 1.0, "intensity": 0.0, "active": None, "profile": {"type": "constant"}}
    assert res.stderr == ""


def test_faults_table_has_one_line_per_fault(model):
    res = runner.invoke(app, ["faults", str(model)])
    assert res.exit_code == 0
    lines = res.stdout.strip().splitlines()
    assert lines[0].split()[:3] == ["name", "class", "kind"] and len(lines) == 5
    assert "active=false" in lines[4]


def test_set_edits_in_place_and_to_another_file(model, tmp_path):
    before = model.read_bytes()
    for refused in ([], ["-o", str(model)]):  # writing over the input needs --in-place
        res = runner.invoke(app, ["set", str(model), "shortToGround1.intensity=0.4", *refused])
        assert res.exit_code == 2 and res.stderr.startswith("<option --out>:1:1: ") and model.read_bytes() == before
    res = runner.invoke(app, ["set", str(model), "shortToGround1.intensity=0.4", "R1.open.active=true", "--in-place"])
    assert res.exit_code == 0, res.stderr
    assert res.stdout == "" and "wrote" in res.stderr
    faults = {f.name: f for f in load(model).faults}
    assert faults["shortToGround1"].intensity == 0.4 and faults["R1.open"].active is True
    out = tmp_path / "scenario.yaml"
    res = runner.invoke(app, ["set", str(model), "looseContact1.profile=step", "looseContact1.t_on=0.5", "-o", str(out)])
    assert res.exit_code == 0, res.stderr
    edited = {f.name: f for f in load(out).faults}["looseContact1"]
    assert edited.profile.type == "step" and edited.profile.t_on == 0.5
    assert {f.name: f for f in load(model).faults}["looseContact1"].profile.type == "constant"


@pytest.mark.parametrize("assignment,message", [
    ("stickin1.intensity=0.4", "unknown fault 'stickin1'"),
    ("shortToGround1.intensity=1.4", "intensity must lie in [0, 1]"),
    ("shortToGround1.colour=red", "has no field 'colour'"),
    ("shortToGround1.intensity", "expected FAULT.FIELD=VALUE"),
    ("R1.R.n=-1", "parameter 'R_n' must be > 0, got -1"),  # (scale*0)**n is not 0 for n <= 0
    ("R1.R.n=0", "parameter 'R_n' must be > 0, got 0"),
    ("shortToGround1.intensity=0.2 shortToGround1.intensity=0.3", "'shortToGround1.intensity' is assigned twice"),
])
def test_set_errors_are_located_exit_2_and_write_nothing(model, tmp_path, assignment, message):
    before = model.read_bytes()
    out = tmp_path / "out.yaml"
    res = runner.invoke(app, ["set", str(model), *assignment.split(), "-o", str(out)])
    assert res.exit_code == 2
    assert message in res.stderr and res.stdout == ""
    assert "Traceback" not in res.stderr
    assert model.read_bytes() == before and not out.exists()
    assert list(tmp_path.iterdir()) == [model]


def test_set_error_points_at_the_fault_record(model):
    res = runner.invoke(app, ["set", str(model), "shortToGround1.intensity=2", "--in-place"])
    line = next(i for i, text in enumerate(model.read_text().splitlines(), 1) if "shortToGround1" in text and "name" in text)
    assert res.stderr.startswith(f"{model}:")
    assert int(res.stderr.split(":")[1]) >= line


@pytest.mark.parametrize("record, message", [
    ("coefficients: {n: -2}, intensity: 0.0", "parameter 'R_n' must be > 0, got -2"),
    ("intensity: .nan", "parameter 'R_intensity' must be a finite number, got nan"),  # NaN passes every bound
    ("intensity: 1.5", "parameter 'R_intensity' must be <= 1, got 1.5"),
    ("scale: .inf, intensity: 0.0", "parameter 'R_scale' must be a finite number, got inf"),
    ('scale: "2 kg", intensity: 0.0', "scale: unit 'kg' has dimension kg"),
])
def test_validate_checks_the_values_of_fault_records_at_their_line(model, record, message):
    text = model.read_text()
    line = next(i for i, t in enumerate(text.splitlines(), 1) if "name: R1.R," in t)
    model.write_text(text.replace("function: multiplicative, intensity: 0.0", f"function: multiplicative, {record}", 1))
    res = runner.invoke(app, ["validate", str(model)])
    assert res.exit_code == 2 and res.stdout == ""
    assert res.stderr.startswith(f"{model}:{line}:") and message in res.stderr, res.stderr
