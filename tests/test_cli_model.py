"""The model commands: validate, show, convert, library list|show, --help (stdout, stderr, exit code)."""

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.library import registry
from sra_aug.netlist.io import load, to_document

runner = CliRunner()
MODELS = Path(__file__).parents[1] / "examples" / "models"
RC = MODELS / "rc_lowpass.yaml"


def test_validate_prints_a_one_line_summary():
    result = runner.invoke(app, ["validate", str(RC)])
    assert result.exit_code == 0
    assert result.stdout == f"{RC}: ok: rc_lowpass: 4 components, 3 nodes, domains: electrical\n"
    assert result.stderr == ""


def test_validate_counts_domains_of_a_mixed_model():
    result = runner.invoke(app, ["validate", str(MODELS / "drivetrain_brake.yaml")])
    assert result.exit_code == 0
    assert "6 components, 5 nodes, domains: translational, rotational, signal" in result.stdout


def test_show_json_is_only_json_with_si_values():
    result = runner.invoke(app, ["show", str(RC), "--json"])
    assert result.exit_code == 0 and result.stderr == ""
    data = json.loads(result.stdout)
    comps = {c["name"]: c for c in data["components"]}
    assert comps["R1"]["params"] == {"R": 1000.0, "T_ref": 300.15, "alpha": 0.0}  # the defaults of T_ref, alpha
    assert comps["R1"]["structural"] == {"useHeatPort": False}
    assert comps["C1"]["params"] == {"C": 1e-4} and comps["C1"]["init"] == {"v": 0.0}
    assert data["nodes"][2] == {"domain": "electrical", "ports": ["C1.n", "V1.n", "G.p"]}
    assert data["outputs"] == ["C1.v", "R1.i"]
    assert data["experiment"]["t_end"] == 1.0


def test_show_text_lists_components_and_nodes():
    result = runner.invoke(app, ["show", str(RC)])
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[0] == "model rc_lowpass: RC low-pass filter"
    assert any(line.split()[:2] == ["R1", "electrical.Resistor"] and "R=1000," in line.split() for line in lines)
    assert any(line.split() == ["n3", "electrical", "C1.n", "V1.n", "G.p"] for line in lines)


@pytest.mark.parametrize("suffix", ["xml", "yaml"])
def test_convert_round_trip(tmp_path, suffix):
    out = tmp_path / f"m.{suffix}"
    result = runner.invoke(app, ["convert", str(MODELS / "oscillators_fig1.yaml"), "-o", str(out)])
    assert result.exit_code == 0
    assert result.stdout == "" and result.stderr == f"wrote {out}\n"
    assert to_document(load(out)) == to_document(load(MODELS / "oscillators_fig1.yaml"))


def test_convert_to_unknown_suffix_is_a_usage_error(tmp_path):
    result = runner.invoke(app, ["convert", str(RC), "-o", str(tmp_path / "m.txt")])
    assert result.exit_code == 2 and "unknown model format" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_missing_file_is_exit_2(tmp_path):
    result = runner.invoke(app, ["validate", str(tmp_path / "none.yaml")])
    assert result.exit_code == 2 and "cannot read" in result.stderr and result.stdout == ""


def test_library_list_by_domain_short_names():
    result = runner.invoke(app, ["library", "list", "--domain", "hydr", "--json"])
    assert result.exit_code == 0
    names = [t["name"] for t in json.loads(result.stdout)]
    expected = [t.name for t in registry().by_domain() if "hydraulic" in t.domains]
    assert names == expected and "hydraulic.Volume" in names and "electrical.Resistor" not in names
    mech = json.loads(runner.invoke(app, ["library", "list", "-d", "mech", "--json"]).stdout)
    assert {"translational.Mass", "rotational.Inertia"} <= {t["name"] for t in mech}


def test_library_list_unknown_domain():
    result = runner.invoke(app, ["library", "list", "--domain", "plasma"])
    assert result.exit_code == 2 and "unknown domain 'plasma'" in result.stderr


@pytest.mark.parametrize("spec", [",", " , ", ""])
def test_library_list_with_an_empty_domain_list_is_an_error(spec):
    result = runner.invoke(app, ["library", "list", "--domain", spec])
    assert result.exit_code == 2 and result.stdout == "" and "names no domain" in result.stderr


def test_written_files_get_the_umask_mode_or_keep_the_mode_they_had(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    fresh = tmp_path / "fresh.yaml"
    assert runner.invoke(app, ["convert", str(RC), "-o", str(fresh)]).exit_code == 0
    assert stat.S_IMODE(fresh.stat().st_mode) == 0o666 & ~mask  # not the 0600 of a temporary file
    kept = tmp_path / "kept.xml"
    kept.write_text("old")
    kept.chmod(0o640)
    assert runner.invoke(app, ["convert", str(RC), "-o", str(kept)]).exit_code == 0
    assert stat.S_IMODE(kept.stat().st_mode) == 0o640 and kept.read_text().startswith("<?xml")


def test_library_show_prints_the_type_record():
    result = runner.invoke(app, ["library", "show", "electrical.Resistor"])
    assert result.exit_code == 0
    assert "Ideal linear resistor" in result.stdout
    assert "| `R` | Ohm | 1.0 | >= 0 |" in result.stdout
    law = "-i*R*((T_heatPort - T_ref)*alpha + 1) + v"  # v = R*(1 + alpha*(T_heatPort - T_ref))*i
    assert law in result.stdout
    data = json.loads(runner.invoke(app, ["library", "show", "electrical.Resistor", "--json"]).stdout)
    assert [p["name"] for p in data["ports"]] == ["p", "n", "heatPort"]
    assert next(p for p in data["parameters"] if p["name"] == "R") == {"name": "R", "unit": "Ohm", "default": 1.0, "min": 0.0, "max": None,
                                     "kind": "real", "faultable": True, "doc": "resistance at T_ref"}
    assert law in data["equations"]


def test_library_show_unknown_type_suggests():
    result = runner.invoke(app, ["library", "show", "electrical.Resistr"])
    assert result.exit_code == 2
    assert result.stderr == ("<argument NAME>:1:1: unknown component type 'electrical.Resistr' "
                             "(did you mean 'electrical.Resistor'?)\n")


@pytest.mark.parametrize("command", [["validate"], ["show"], ["convert"], ["library", "list"], ["library", "show"]])
def test_every_command_help_has_an_example(command):
    result = runner.invoke(app, command + ["--help"])
    assert result.exit_code == 0 and "Example: sra " in result.stdout


def test_help_imports_nothing_heavy():
    code = ("import sys; from sra_aug.cli import app; "
            "print([m for m in ('scipy.integrate', 'dask', 'matplotlib', 'ruamel.yaml', 'lxml.etree') if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    done = subprocess.run([str(Path(sys.executable).parent / "sra"), "--help"], capture_output=True, text=True, check=True)
    assert "validate" in done.stdout and "Example: sra" in done.stdout


def test_validate_of_a_model_without_faults_loads_neither_numpy_nor_the_fault_library(tmp_path):
    """Start-up budget of `sra validate` (issue 18): tables are checked in plain Python, the fault
    library registers on first need; a model with a fault-augmented type still gets it."""
    code = ("import sys; from sra_aug.cli import run\n"
            "assert run(['sra', 'validate', sys.argv[1]]) == 0\n"
            "print([m for m in ('numpy', 'sra_aug.library.faults.counterparts') if m in sys.modules])")
    vehicle = subprocess.run([sys.executable, "-c", code, str(MODELS / "vehicle_dlc.yaml")],
                             capture_output=True, text=True, check=True)
    assert vehicle.stdout.splitlines()[-1] == "[]"
    faulty_model = tmp_path / "faulty.yaml"
    faulty_model.write_text((MODELS / "rc_lowpass.yaml").read_text().replace("type: electrical.Resistor",
                                                                             "type: faults.electrical.Resistor"))
    faulty = subprocess.run([sys.executable, "-c", code, str(faulty_model)], capture_output=True, text=True, check=True)
    assert "'sra_aug.library.faults.counterparts'" in faulty.stdout.splitlines()[-1]


@pytest.mark.parametrize("args", [["validate", str(MODELS / "rc_lowpass.yaml")], ["validate"], ["validate", "--help"],
                                  ["library", "show", "electrical.Resistr"], ["library", "--help"], ["valdate", "x"],
                                  ["--help"], ["validate", str(MODELS / "rc_lowpass.yaml"), "extra"]])
def test_the_app_of_the_named_command_behaves_as_the_whole_app(args):
    """`sra` hands typer only the command it runs (start-up, issue 18): same output and exit code."""
    from sra_aug.cli import _only_the_named

    one = _only_the_named(app, ["sra", *args])
    assert (one is app) == (args[0] in ("valdate", "--help"))
    whole, alone = runner.invoke(app, args), runner.invoke(one, args)
    assert (alone.exit_code, alone.stdout, alone.stderr) == (whole.exit_code, whole.stdout, whole.stderr)
