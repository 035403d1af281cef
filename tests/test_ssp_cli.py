"""`sra ssp export` and the .ssd/.ssp suffixes of the common commands."""

from __future__ import annotations

from pathlib import Path

import pytest
from lxml import etree
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.netlist.io import dumps, load
from sra_aug.netlist.ssp import dumps_bytes

runner = CliRunner()
EXAMPLE = Path(__file__).parents[1] / "examples" / "models" / "circuit_fig2.yaml"


@pytest.mark.parametrize("version,physical", [("1.0", "inout"), ("2.0", "unspecified")])
def test_export_writes_the_requested_version(tmp_path, version, physical):
    out = tmp_path / "m.ssd"
    result = runner.invoke(app, ["ssp", "export", str(EXAMPLE), "-o", str(out), "--version", version])
    assert result.exit_code == 0 and result.stdout == ""
    assert f"SSP {version}" in result.stderr
    root = etree.parse(str(out)).getroot()
    assert root.get("version") == version
    assert {c.get("kind") for c in root.iter("{*}Connector")} == {physical}
    result = runner.invoke(app, ["validate", str(out)])
    assert result.exit_code == 0 and "6 components, 5 nodes" in result.stdout


@pytest.mark.parametrize("args,message", [
    (["--version", "3.0"], "unknown SSP version '3.0'"),
    (["-o", "m.yaml"], "is an .ssd or .ssp file"),
])
def test_export_refuses_bad_options(tmp_path, args, message):
    out = tmp_path / "m.ssd"
    argv = ["ssp", "export", str(EXAMPLE), "-o", str(out)] + args
    argv = [str(tmp_path / a) if a == "m.yaml" else a for a in argv]
    result = runner.invoke(app, argv)
    assert result.exit_code == 2 and result.stdout == "" and message in result.stderr
    assert not any(tmp_path.iterdir())


def test_dumps_gives_the_ssd_text():
    netlist = load(EXAMPLE)
    assert dumps(netlist, "ssd") == dumps_bytes(netlist, "ssd").decode("utf-8")
    with pytest.raises(InputError, match="binary"):
        dumps(netlist, "ssp")
