"""The checked-in schemas are current, and documents written by sra conform to them."""

import json
from pathlib import Path

import pytest
from lxml import etree

from sra_aug.netlist.io import dumps, load
from sra_aug.netlist.model import Netlist
from sra_aug.netlist.schema import SOURCE_DIR, json_schema, xsd_schema

EXAMPLES = sorted((Path(__file__).parents[1] / "examples" / "models").glob("*.yaml"))


def test_checked_in_schemas_are_current():
    hint = "schemas are stale: run python -m sra_aug.netlist.schema"
    assert (SOURCE_DIR / "netlist.schema.json").read_text() == json_schema(), hint
    assert (SOURCE_DIR / "netlist.xsd").read_text() == xsd_schema(), hint


def test_json_schema_follows_the_model():
    schema = json.loads(json_schema())
    assert set(schema["required"]) == {"sra", "model"}
    assert set(schema["properties"]) == {f.alias or n for n, f in Netlist.model_fields.items()}
    fault = schema["$defs"]["Fault"]
    assert "class" in fault["properties"] and "class" in fault["required"]


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_written_xml_is_valid_against_the_xsd(path):
    xsd = etree.XMLSchema(etree.fromstring(xsd_schema().encode()))
    doc = etree.fromstring(dumps(load(path), "xml").encode())
    assert xsd.validate(doc), xsd.error_log


def test_xsd_rejects_what_the_reader_rejects():
    xsd = etree.XMLSchema(etree.fromstring(xsd_schema().encode()))
    assert not xsd.validate(etree.fromstring(b'<netlist sra="1" model="m"><bogus/></netlist>'))
    assert not xsd.validate(etree.fromstring(b'<netlist model="m"/>'))
    assert not xsd.validate(etree.fromstring(b'<netlist sra="1" model="m"><experiment solver="Euler"/></netlist>'))
