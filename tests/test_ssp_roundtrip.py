"""YAML -> SSD -> YAML gives the same netlist, for every example model and both SSP versions.

The written SSD is checked against the official schema independently of the writer, and what
SSP has no place for (library types, outputs, experiment, faults, requirements, changes) comes
back from our annotations unchanged.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest
from lxml import etree

from sra_aug.netlist.io import dumps, load, loads, save
from sra_aug.netlist.ssp import dumps_bytes
from sra_aug.netlist.ssp.mapping import SSD_NS
from sra_aug.netlist.ssp.schema import schema
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection, parse_domains

EXAMPLES = sorted(Path(__file__).parents[1].joinpath("examples", "models").glob("*.yaml"))


def canonical(netlist) -> str:
    return dumps(netlist, "yaml")


@pytest.mark.parametrize("version", ["1.0", "2.0"])
@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_every_example_round_trips(path, version):
    nominal = load(path)
    data = dumps_bytes(nominal, "ssd", version)
    root = etree.fromstring(data)
    assert root.get("version") == version
    assert schema(version).validate(root), schema(version).error_log
    back = loads(data, "ssd", f"{path.stem}.ssd")
    assert canonical(back) == canonical(nominal)


def test_save_and_load_by_suffix(tmp_path):
    nominal = load(EXAMPLES[0])
    for name in ("m.ssd", "m.ssp"):
        save(nominal, tmp_path / name)
        assert canonical(load(tmp_path / name)) == canonical(nominal)
    with zipfile.ZipFile(tmp_path / "m.ssp") as zf:
        assert zf.namelist() == ["SystemStructure.ssd"]
        assert etree.fromstring(zf.read("SystemStructure.ssd")).tag == f"{{{SSD_NS}}}SystemStructureDescription"


def test_writing_is_deterministic():
    nominal = load(EXAMPLES[0])
    assert dumps_bytes(nominal, "ssp") == dumps_bytes(nominal, "ssp")


def _drivetrain():
    return next(p for p in EXAMPLES if p.stem == "drivetrain_brake")


def test_faults_requirements_and_changes_survive():
    nominal = load(_drivetrain())
    sel = Selection(domains=parse_domains("mech"), classes=("connector", "component"))
    augmented = augment(nominal, sel).netlist
    assert augmented.faults and augmented.changes and augmented.requirements
    back = loads(dumps_bytes(augmented, "ssd", "2.0"), "ssd", "aug.ssd")
    assert canonical(back) == canonical(augmented)
    assert [f.name for f in back.faults] == [f.name for f in augmented.faults]


def test_signal_node_is_written_from_its_output():
    text = (
        "sra: 1\nmodel: m\ncomponents:\n"
        "  - {name: src, type: signal.Constant, params: {k: 2}}\n"
        "  - {name: g, type: signal.Gain, params: {k: 3}}\n"
        "connections:\n  - [g.u, src.y]\n"
    )
    data = dumps_bytes(loads(text, "yaml"), "ssd")
    conn = etree.fromstring(data).find(f".//{{{SSD_NS}}}Connection")
    assert (conn.get("startElement"), conn.get("startConnector")) == ("src", "y")
    assert loads(data, "ssd").connections == [["src.y", "g.u"]]


def test_values_ssp_cannot_hold_come_back_as_written():
    text = (
        "sra: 1\nmodel: m\ncomponents:\n"
        "  - {name: R1, type: electrical.Resistor, params: {R: 2k}}\n"
        "  - {name: R2, type: electrical.Resistor, params: {R: 1.5e3 Ohm}}\n"
        "  - {name: R3, type: electrical.Resistor, params: {R: 4.7e3}}\n"
        "  - {name: T, type: signal.TunableTimeTable, params: {table: [[0, 0], [1, 2.5]]}}\n"
        "  - {name: B, type: rotational.RegularisedBrake, params: {nSurfaces: 4}}\n"
        "  - {name: R4, type: electrical.Resistor, params: {R: .inf}}\n"
        "subsystems:\n  - {name: s, file: s.yaml, params: {d.track: iso3888-1, d.width: 1.6 m}}\n"
    )
    nominal = loads(text, "yaml")
    data = dumps_bytes(nominal, "ssd")
    assert canonical(loads(data, "ssd")) == canonical(nominal)
    reals = {p.get("name") + "@" + p.getparent().getparent().get("name"): p[0]
             for p in etree.fromstring(data).iter("{*}Parameter")}
    # other tools read the SI value where our text is not value + unit
    assert reals["R@R1"].get("value") == "2000.0" and reals["R@R1"].get("unit") == "Ohm"
    assert reals["nSurfaces@B"].tag.endswith("Integer")
    assert reals["R@R4"].get("value") == "INF"


def test_subsystem_round_trips(tmp_path):
    (tmp_path / "part.yaml").write_text(
        "sra: 1\nmodel: part\ncomponents:\n  - {name: R1, type: electrical.Resistor}\n"
    )
    text = (
        "sra: 1\nmodel: top\ncomponents:\n"
        "  - {name: V, type: electrical.ConstantVoltage, params: {V: 5 V}}\n"
        "  - {name: G, type: electrical.Ground}\n"
        "subsystems:\n  - {name: part, file: part.yaml, params: {R1.R: 2 kOhm}, expose: {a: R1.p, b: R1.n}}\n"
        "connections:\n  - [V.p, part.a]\n  - [part.b, V.n, G.p]\n"
    )
    top = tmp_path / "top.yaml"
    top.write_text(text)
    nominal = load(top)
    save(nominal, tmp_path / "top.ssd")
    back = load(tmp_path / "top.ssd")
    assert canonical(back) == canonical(nominal)
    from sra_aug.netlist.resolve import resolve

    assert resolve(back).components["part.R1"].params["R"] == 2000.0
