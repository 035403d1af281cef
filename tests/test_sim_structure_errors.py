"""Structural singularity and over-determination name the components with their file positions."""

from typer.testing import CliRunner

from sra_aug.cli import app

cli = CliRunner()

TWO_SOURCES = """sra: 1
model: over
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 1 V}}
  - {name: V2, type: electrical.ConstantVoltage, params: {V: 2 V}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, V2.p]
  - [V1.n, V2.n, G.p]
"""


def test_two_ideal_sources_in_parallel_name_both_components_where_they_are_written(tmp_path):
    path = tmp_path / "over.yaml"
    path.write_text(TWO_SOURCES)
    res = cli.invoke(app, ["simulate", str(path), "-o", str(tmp_path / "x.csv")])
    assert res.exit_code == 2 and "Traceback" not in res.stderr
    assert res.stderr.startswith(f"{path}:4:5: the model is structurally singular")
    assert f"component 'V1' at {path}:4:5" in res.stderr  # the current nothing determines
    assert f"component 'V2' at {path}:5:5" in res.stderr  # the redundant equation
    assert not (tmp_path / "x.csv").exists()


FLOATING = """sra: 1
model: floating
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 1 V}}
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
connections:
  - [V1.p, R1.p]
  - [V1.n, R1.n]
"""


def test_a_circuit_without_ground_is_located_at_its_components(tmp_path):
    path = tmp_path / "float.yaml"
    path.write_text(FLOATING)
    res = cli.invoke(app, ["simulate", str(path)])
    assert res.exit_code == 2 and "structurally singular" in res.stderr
    assert res.stderr.startswith(f"{path}:4:5: ") or res.stderr.startswith(f"{path}:5:5: ")
    assert f"at {path}:" in res.stderr.split(": ", 1)[1]  # a component named with its position
