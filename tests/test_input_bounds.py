"""Every input's cost is bounded before the work: node ceilings of YAML and XML files (counted
while parsing, so a 20 MB file of millions of values is refused in about a second), the
component ceiling of a flattened model, and a finite simulation horizon."""

import time
import warnings
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.netlist import resolve as resolve_mod
from sra_aug.netlist import xml_io, yaml_io
from sra_aug.netlist.io import load, loads, save

ROOT = Path(__file__).resolve().parents[1]
RC = ROOT / "examples/models/rc_lowpass.yaml"
cli = CliRunner()


def test_a_20_MB_flow_list_of_ten_million_numbers_is_refused_fast_and_located(tmp_path, monkeypatch):
    """Refused while streaming, at the node past the ceiling (here 100,000: the time it takes is
    linear in the ceiling, about 3 us a node; the default scales with the component ceiling)."""
    monkeypatch.setattr(yaml_io, "MAX_NODES", 100_000)
    head = RC.read_text()
    path = tmp_path / "big.yaml"
    path.write_text(head + "outputs_extra: [" + ",".join(["1"] * 9_900_000) + "]\n")
    assert 19e6 < path.stat().st_size < 20e6  # under the byte cap: only the node ceiling stops it
    t0 = time.monotonic()
    with pytest.raises(InputError, match=f"more than {yaml_io.MAX_NODES} YAML nodes") as err:
        load(path)
    assert time.monotonic() - t0 < 5.0
    line = head.count("\n") + 1
    assert (err.value.pos.file, err.value.pos.line) == (str(path), line) and err.value.pos.col > 100_000


def test_the_reader_counts_too_where_libyaml_is_missing(monkeypatch):
    import yaml

    monkeypatch.delattr(yaml, "CSafeLoader", raising=False)  # PyYAML's pure-Python parser
    monkeypatch.setattr(yaml_io, "MAX_NODES", 40)
    text = "a:\n" + "".join(f"  - {k}\n" for k in range(60))
    with pytest.raises(InputError, match="more than 40 YAML nodes") as err:
        yaml_io.read_yaml(text, "m.yaml")
    assert err.value.pos.line == 39  # node 41: the root mapping, the key, the list, 38 items before it


def test_an_xml_file_of_a_million_elements_is_refused_while_parsing(tmp_path, monkeypatch):
    monkeypatch.setattr(xml_io, "MAX_NODES", 100_000)  # as the YAML test: time linear in the ceiling
    small = tmp_path / "rc.xml"
    save(load(RC), small)
    text = small.read_text()
    big = text.replace("</netlist>", "<output>x</output>" * 1_000_000 + "</netlist>")
    t0 = time.monotonic()
    with pytest.raises(InputError, match=f"more than {xml_io.MAX_NODES} XML elements") as err:
        loads(big, "xml", "big.xml")
    assert time.monotonic() - t0 < 5.0 and err.value.pos.file == "big.xml"
    assert load(small).model == "rc_lowpass"  # the ordinary file still reads


def test_a_model_over_the_component_ceiling_is_refused_at_the_first_component_too_many(monkeypatch):
    from sra_aug.netlist.resolve import resolve

    netlist = load(RC)
    monkeypatch.setattr(resolve_mod, "MAX_COMPONENTS", 2)
    with pytest.raises(InputError, match="more than 2 components") as err:
        resolve(netlist)
    assert err.value.pos.file == str(RC) and err.value.pos.line > 1


def test_an_infinite_horizon_is_refused_at_once_like_nan(tmp_path):
    for bad in ("inf", "nan"):
        t0 = time.monotonic()
        res = cli.invoke(app, ["simulate", str(RC), "--t-end", bad, "-o", str(tmp_path / "x.csv")])
        assert res.exit_code == 2, res.output
        assert time.monotonic() - t0 < 10 and not (tmp_path / "x.csv").exists()
    err = cli.invoke(app, ["simulate", str(RC), "--t-end", "inf"]).stderr
    assert err.startswith("<option --t-end>:1:1: ") and "finite" in err and "got inf" in err


def test_a_horizon_of_millions_of_steps_is_warned_about():
    from sra_aug.netlist.resolve import HorizonWarning, check_horizon

    with pytest.warns(HorizonWarning, match=r"1e\+07 solver steps"):
        check_horizon(0.0, 1e4, None, 1e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", HorizonWarning)
        check_horizon(0.0, 10.0, 1e-3, 1e-3)  # 1e4 steps: no warning
