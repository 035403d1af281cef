"""A hand-written SSD in the style of the SSP specification's examples imports correctly.

tests/data/ssp/rc_filter.ssd was written by hand, not by our writer: components that name FMUs
and Modelica classes, a nested system with its own connectors, inline parameter sets on
components and on a system, units with SI base exponents (one with a name we do not know),
geometry. The imported model must have the right types, SI values and nodes, and simulate to
the closed-form RC step response.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sra_aug.library import registry
from sra_aug.netlist.io import load, loads
from sra_aug.netlist.resolve import resolve
from sra_aug.netlist.ssp import SspSkipped
from sra_aug.netlist.ssp.mapping import MSL_CLASSES, type_of_source
from sra_aug.netlist.ssp.units_map import definition, means_the_same, from_base_unit

HAND = Path(__file__).parent / "data" / "ssp" / "rc_filter.ssd"


def _load(path=HAND):
    with pytest.warns(SspSkipped) as caught:
        netlist = load(path)
    return netlist, caught


def test_types_values_and_nodes():
    netlist, caught = _load()
    resolved = resolve(netlist)
    types = {c.name: c.type.name for c in resolved.components.values()}
    assert types == {"source": "electrical.StepVoltage", "filter__R": "electrical.Resistor",
                     "filter__C": "electrical.Capacitor", "G": "electrical.Ground"}
    comps = resolved.components
    assert comps["source"].params["V"] == 10.0 and comps["source"].params["t_start"] == pytest.approx(0.1, rel=1e-15)
    assert comps["filter__R"].params["R"] == pytest.approx(4700.0, rel=1e-15)  # 4.7 'kiloohm', factor 1000
    assert comps["filter__C"].params["C"] == pytest.approx(1e-4, rel=1e-15)
    assert netlist.component("filter__C").init == {"v": "0 V"}
    nodes = {frozenset(f"{c}.{p}" for c, p in node) for node in resolved.nodes}
    # the nested system's connectors 'in' and 'out' join the ports on both sides of them
    assert nodes == {frozenset({"source.p", "filter__R.p"}), frozenset({"filter__R.n", "filter__C.p"}),
                     frozenset({"filter__C.n", "G.p", "source.n"})}
    assert resolved.experiment.t_end == 2.5
    skipped = sorted(str(w.message).split(">")[0] + ">" for w in caught)
    assert skipped == ["<ConnectionGeometry>", "<ConnectorGeometry>", "<ElementGeometry>"]
    assert {w.lineno for w in caught} == {_line_of("<ssd:ElementGeometry"), _line_of("<ssd:ConnectorGeometry"),
                                          _line_of("<ssd:ConnectionGeometry")}


def _line_of(needle: str, path=HAND) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def test_positions_point_into_the_ssd():
    netlist, _ = _load()
    smap = netlist.source
    pos = smap.lookup(("components", 1, "params", "R"))
    assert pos.file == str(HAND) and pos.line == _line_of('name="filter.R.R"')


def test_simulates_to_the_rc_step_response():
    from sra_aug.sim.compile import compile_model

    netlist, _ = _load()
    result = compile_model(resolve(netlist)).simulate(outputs=["filter__C.v"])
    t, v = np.asarray(result.time), np.asarray(result["filter__C.v"])
    tau = 4.7e3 * 100e-6
    expected = np.where(t >= 0.1, 10.0 * (1.0 - np.exp(-(t - 0.1) / tau)), 0.0)
    assert np.max(np.abs(v - expected)) < 1e-3


def test_ssp_2_0_file_with_unspecified_connectors(tmp_path):
    text = HAND.read_text().replace('version="1.0" name', 'version="2.0" name').replace('kind="inout"', 'kind="unspecified"')
    path = tmp_path / "rc2.ssd"
    path.write_text(text)
    netlist, _ = _load(path)
    assert len(resolve(netlist).nodes) == 3


def test_ssp_1_0_rejects_2_0_only_kinds(tmp_path):
    from sra_aug.errors import InputError

    text = HAND.read_text().replace('kind="inout"', 'kind="unspecified"', 1)
    with pytest.raises(InputError, match="SSP 1.0") as err:
        loads(text.encode(), "ssd", "x.ssd")
    assert err.value.pos.line == _line_of('kind="inout"')


def test_mapping_table_names_only_registered_types_with_their_msl_names():
    reg = registry()
    for cls, ours in MSL_CLASSES.items():
        assert ours in reg, cls
        assert cls.startswith("Modelica.")
        # our names follow the MSL: the class name is the type name (MSL 'ForceStep' is our StepForce)
        assert cls.rsplit(".", 1)[1] in (ours.split(".")[1], "IdealDiode", "IdealClosingSwitch", "ForceStep",
                                          "TorqueStep", "CombiTable1Ds")
    assert type_of_source("modelica://Modelica.Blocks.Math.Gain") == "signal.Gain"
    assert type_of_source("resources/Modelica.Blocks.Math.Gain.fmu") == "signal.Gain"
    assert type_of_source("sra-aug:faults.rotational.Sticking") == "faults.rotational.Sticking"
    assert type_of_source("resources/Engine.fmu") is None


def test_unit_definitions_match_si():
    kohm = definition("kOhm")
    assert kohm.dim == (2, 1, -3, -2, 0, 0, 0) and kohm.factor == 1000.0
    degc = definition("degC")
    assert degc.to_si(30.0) == pytest.approx(303.15)
    assert definition("km/h").to_si(36.0) == pytest.approx(10.0)
    # a unit named as ours but defined differently is not taken by its name
    assert means_the_same(from_base_unit("bar", {"kg": 1, "m": -1, "s": -2}, 1e5, 0.0))
    assert not means_the_same(from_base_unit("bar", {"kg": 1, "m": -1, "s": -2}, 1e3, 0.0))
    assert not means_the_same(from_base_unit("psi", {"kg": 1, "m": -1, "s": -2}, 6894.757, 0.0))


def test_unit_defined_differently_from_its_name_is_converted(tmp_path):
    text = HAND.read_text().replace('<ssc:Unit name="ms"><ssc:BaseUnit s="1" factor="0.001"/>',
                                    '<ssc:Unit name="ms"><ssc:BaseUnit s="1" factor="0.002"/>')
    path = tmp_path / "odd.ssd"
    path.write_text(text)
    netlist, _ = _load(path)
    assert netlist.component("source").params["t_start"] == pytest.approx(0.2)


_SMALL = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="2.0" name="heat">
  <ssd:System name="heat">
    <ssd:Elements>
      <ssd:Component name="T0" source="modelica://Modelica.Thermal.HeatTransfer.Sources.FixedTemperature">
        <ssd:Connectors><ssd:Connector name="port" kind="unspecified"/></ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="2.0" name="T0"><ssv:Parameters>
            <ssv:Parameter name="T"><ssv:Real value="212" unit="Fahrenheit"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="C" source="modelica://Modelica.Thermal.HeatTransfer.Components.HeatCapacitor">
        <ssd:Connectors><ssd:Connector name="port" kind="unspecified"/></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="T0" startConnector="port" endElement="C" endConnector="port"/>
    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="com.example.layout"><layout zoom="2"/></ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:Units>
    <ssc:Unit name="Fahrenheit"><ssc:BaseUnit K="1" factor="0.5555555555555556" offset="255.3722222222222"/></ssc:Unit>
  </ssd:Units>
</ssd:SystemStructureDescription>
"""


def test_unit_with_offset_converts_to_si_and_foreign_annotations_are_skipped():
    with pytest.warns(SspSkipped, match="annotation 'com.example.layout' skipped"):
        netlist = loads(_SMALL.encode(), "ssd", "heat.ssd")
    # 212 degF is the boiling point of water: 373.15 K
    assert resolve(netlist).components["T0"].params["T"] == pytest.approx(373.15, rel=1e-12)
    assert netlist.connections == [["T0.port", "C.port"]]


def test_nested_system_connectors_must_be_declared():
    from sra_aug.errors import InputError

    text = HAND.read_text().replace('endElement="filter" endConnector="in"', 'endElement="filter" endConnector="inp"')
    with pytest.raises(InputError, match="system 'filter' declares no connector 'inp'") as err:
        with pytest.warns(SspSkipped):
            loads(text.encode(), "ssd", "x.ssd")
    assert err.value.pos.line == _line_of('endConnector="in"')
