"""Malformed SSD files give located errors (file:line:col) and exit 2 through the CLI.

Each case edits one line of a small valid SSD; the error must name that line, the process must
exit 2 without a traceback, and no output file may appear.
"""

from __future__ import annotations

from textwrap import dedent

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app

runner = CliRunner()

BASE = dedent("""\
    <?xml version="1.0" encoding="UTF-8"?>
    <ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
        xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
        xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="rc">
      <ssd:System name="rc">
        <ssd:Elements>
          <ssd:Component name="R" source="modelica://Modelica.Electrical.Analog.Basic.Resistor">
            <ssd:Connectors>
              <ssd:Connector name="p" kind="inout"/>
              <ssd:Connector name="n" kind="inout"/>
            </ssd:Connectors>
            <ssd:ParameterBindings>
              <ssd:ParameterBinding>
                <ssd:ParameterValues>
                  <ssv:ParameterSet version="1.0" name="R">
                    <ssv:Parameters>
                      <ssv:Parameter name="R"><ssv:Real value="2" unit="kOhm"/></ssv:Parameter>
                    </ssv:Parameters>
                  </ssv:ParameterSet>
                </ssd:ParameterValues>
              </ssd:ParameterBinding>
            </ssd:ParameterBindings>
          </ssd:Component>
          <ssd:Component name="G" source="modelica://Modelica.Electrical.Analog.Basic.Ground">
            <ssd:Connectors>
              <ssd:Connector name="p" kind="inout"/>
            </ssd:Connectors>
          </ssd:Component>
        </ssd:Elements>
        <ssd:Connections>
          <ssd:Connection startElement="R" startConnector="n" endElement="G" endConnector="p"/>
        </ssd:Connections>
      </ssd:System>
      <ssd:Units>
        <ssc:Unit name="kOhm"><ssc:BaseUnit kg="1" m="2" s="-3" A="-2" factor="1000"/></ssc:Unit>
      </ssd:Units>
    </ssd:SystemStructureDescription>
    """)

CONNECTION = '<ssd:Connection startElement="R" startConnector="n" endElement="G" endConnector="p"/>'
REAL = '<ssv:Real value="2" unit="kOhm"/>'
UNIT = '<ssc:BaseUnit kg="1" m="2" s="-3" A="-2" factor="1000"/>'

CASES = {
    "missing connector": (CONNECTION, CONNECTION.replace('endConnector="p"', 'endConnector="x"'),
                          "element 'G' declares no connector 'x'", 'endConnector="x"'),
    "unknown element in a connection": (CONNECTION, CONNECTION.replace('startElement="R"', 'startElement="R9"'),
                                        "unknown element 'R9'", 'startElement="R9"'),
    "unknown child of a connection": (CONNECTION, CONNECTION[:-2] + "><ssd:Wire/></ssd:Connection>",
                                      "not a valid SSP 1.0 SSD", "<ssd:Connection "),
    "transformation in a connection": (CONNECTION, CONNECTION[:-2] + '><ssc:LinearTransformation factor="2"/></ssd:Connection>',
                                       "<LinearTransformation> in <Connection> is not supported", "<ssd:Connection "),
    "unknown unit": (REAL, '<ssv:Real value="2" unit="furlong"/>', "unit 'furlong' is not defined", 'unit="furlong"'),
    "unit of the wrong dimension": (UNIT, '<ssc:BaseUnit s="1" factor="1000"/>', "unit 'kOhm' has dimension s",
                                    'unit="kOhm"'),
    "bad unit exponent": (UNIT, UNIT.replace('m="2"', 'm="two"'), "'two' is not a valid value", 'm="two"'),
    "unknown port": ('<ssd:Connector name="n" kind="inout"/>', '<ssd:Connector name="q" kind="inout"/>',
                     "has no port 'q' (ports: p, n, heatPort)", 'name="q"'),
    "signal kind on a physical port": ('<ssd:Connector name="n" kind="inout"/>', '<ssd:Connector name="n" kind="input"/>',
                                       "kind 'input', but port 'n' of electrical.Resistor is inout", 'kind="input"'),
    "unmappable source": ('source="modelica://Modelica.Electrical.Analog.Basic.Ground"', 'source="resources/Ground.fmu"',
                          "component 'G': cannot map source 'resources/Ground.fmu'", 'source="resources/Ground.fmu"'),
    "unknown parameter": ('<ssv:Parameter name="R">', '<ssv:Parameter name="Rx">',
                          "has no parameter or variable 'Rx' (did you mean 'R'?)", 'name="Rx"'),
    "parameter set in another file": ("<ssd:ParameterBinding>", '<ssd:ParameterBinding source="R.ssv">',
                                      "a parameter set in another file is not supported", 'source="R.ssv"'),
    "unknown version": ('version="1.0" name="rc"', 'version="3.0" name="rc"', "unknown SSP version '3.0'",
                        'version="3.0"'),
    "malformed XML": ("</ssd:Connections>", "</ssd:Connection>", "malformed XML", "</ssd:Connection>"),
    "integer connector": ('<ssd:Connector name="n" kind="inout"/>',
                          '<ssd:Connector name="n" kind="inout"><ssc:Integer/></ssd:Connector>',
                          "<Integer> in <Connector> is not supported", "<ssc:Integer/>"),
    "parameter mapping": ("</ssd:ParameterValues>", '</ssd:ParameterValues><ssd:ParameterMapping source="R.ssm"/>',
                          "<ParameterMapping> in <ParameterBinding> is not supported", "<ssd:ParameterMapping"),
    "DOCTYPE": ('<?xml version="1.0" encoding="UTF-8"?>', '<?xml version="1.0"?>\n<!DOCTYPE x [<!ENTITY e "e">]>',
                "DOCTYPE or entity declaration is not allowed", "<!DOCTYPE"),
}


def run_convert(tmp_path, text: str):
    (tmp_path / "bad.ssd").write_text(text)
    out = tmp_path / "out.yaml"
    result = runner.invoke(app, ["convert", str(tmp_path / "bad.ssd"), "-o", str(out)])
    return result, out


def test_base_file_is_valid(tmp_path):
    result, out = run_convert(tmp_path, BASE)
    assert result.exit_code == 0, result.stderr
    assert "R: 2 kOhm" in out.read_text()


@pytest.mark.parametrize("case", list(CASES))
def test_located_error_and_exit_2(tmp_path, case):
    old, new, message, needle = CASES[case]
    assert BASE.count(old) == 1
    text = BASE.replace(old, new)
    result, out = run_convert(tmp_path, text)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert result.stdout == ""
    assert "Traceback" not in result.stderr
    assert not out.exists()
    lines = text.splitlines()
    line = next(i for i, ln in enumerate(lines, 1) if needle in ln)
    first = result.stderr.strip().splitlines()[0]
    assert first.startswith(f"{tmp_path / 'bad.ssd'}:{line}:"), first
    assert message in first, first


def test_column_points_at_the_attribute(tmp_path):
    old, new, _, needle = CASES["missing connector"]
    text = BASE.replace(old, new)
    result, _ = run_convert(tmp_path, text)
    line = next(ln for ln in text.splitlines() if needle in ln)
    col = int(result.stderr.split(":")[2])
    assert line[col - 1:].startswith('endConnector="x"')
