"""Reading and writing netlists: positions, round trips (YAML <-> XML), determinism, limits."""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sra_aug.errors import InputError
from sra_aug.netlist.io import MAX_INPUT_BYTES, dumps, load, loads, save, to_document
from sra_aug.netlist.model import Netlist

EXAMPLES = sorted((Path(__file__).parents[1] / "examples" / "models").glob("*.yaml"))

RC = """\
sra: 1
model: rc_lowpass
description: RC low-pass filter
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10, t_start: 0.1}}
  - {name: R1, type: electrical.Resistor, params: {R: "1 kOhm"}}
  - {name: C1, type: electrical.Capacitor, params: {C: "100 uF"}, init: {v: 0}}
  - {name: G,  type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, C1.p]
  - [C1.n, V1.n, G.p]        # one node may join more than two ports
outputs: [C1.v, R1.i]
experiment: {t_end: 1.0}
"""


def test_yaml_values_and_positions():
    n = loads(RC, "yaml", "rc.yaml")
    assert n.component("R1").params == {"R": "1 kOhm"}
    assert n.component("V1").params == {"V": 10, "t_start": 0.1}
    assert isinstance(n.component("V1").params["V"], int)
    assert n.connections[2] == ["C1.n", "V1.n", "G.p"]
    assert str(n.source.lookup(("components", 1, "params", "R"))) == "rc.yaml:6:55"
    assert str(n.source.lookup_key(("components", 1, "params", "R"))) == "rc.yaml:6:52"
    assert str(n.source.lookup(("connections", 2, 1))) == "rc.yaml:12:12"
    assert str(n.source.lookup(("outputs", 1))) == "rc.yaml:13:17"


def test_yaml_1_2_scalars():
    text = RC.replace("description: RC low-pass filter", "description: NO").replace("V: 10,", "V: 1e3,")
    n = loads(text, "yaml")
    assert n.description == "NO"
    assert n.component("V1").params["V"] == 1000.0


def test_saving_is_canonical_and_deterministic(tmp_path):
    n = loads(RC, "yaml", "rc.yaml")
    text = dumps(n)
    assert text == dumps(loads(text, "yaml"))
    lines = text.splitlines()
    assert "  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}" in lines
    assert "  - [C1.n, V1.n, G.p]" in lines
    assert "outputs: [C1.v, R1.i]" in lines
    save(n, tmp_path / "a.yaml")
    save(n, tmp_path / "b.xml")
    assert (tmp_path / "a.yaml").read_text() == text
    assert to_document(load(tmp_path / "b.xml")) == to_document(n)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.yaml", "b.xml"]  # no temp files left


def test_a_changed_parameter_changes_one_line():
    n = loads(RC, "yaml")
    m = n.model_copy(deep=True)
    m.component("R1").params["R"] = "2 kOhm"
    a, b = dumps(n).splitlines(), dumps(m).splitlines()
    assert len(a) == len(b)
    assert sum(x != y for x, y in zip(a, b)) == 1


def test_xml_positions_and_values():
    n = loads(RC, "yaml")
    xml = dumps(n, "xml")
    m = loads(xml, "xml", "rc.xml")
    assert to_document(m) == to_document(n)
    line = next(i for i, t in enumerate(xml.splitlines(), 1) if '<param name="R">' in t)
    pos = m.source.lookup(("components", 1, "params", "R"))
    assert (pos.file, pos.line, pos.col) == ("rc.xml", line, 5)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_examples_round_trip_through_xml(path, tmp_path):
    n = load(path)
    save(n, tmp_path / "m.xml")
    back = load(tmp_path / "m.xml")
    assert to_document(back) == to_document(n)
    assert dumps(back) == dumps(n)
    save(back, tmp_path / "m.yaml")
    assert dumps(load(tmp_path / "m.yaml"), "xml") == (tmp_path / "m.xml").read_text()


# -- hypothesis: any netlist survives load -> save -> load, YAML -> XML -> YAML ----------------

_text = st.text(st.characters(blacklist_categories=("Cs", "Cc", "Cn")), max_size=12)
_name = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,6}", fullmatch=True)
_float = st.floats(allow_nan=False, width=64)
_scalar = st.one_of(st.booleans(), st.integers(-10**12, 10**12), _float, _text)
_param = st.one_of(_scalar, st.lists(_float, max_size=3), st.lists(st.lists(_float, min_size=2, max_size=2), min_size=1, max_size=3))
_json = st.recursive(st.one_of(st.none(), st.booleans(), st.integers(-1000, 1000), _text,
                               st.floats(allow_nan=False, allow_infinity=False)),
                     lambda inner: st.one_of(st.lists(inner, max_size=3), st.dictionaries(_text, inner, max_size=3)),
                     max_leaves=6)

_component = st.fixed_dictionaries(
    {"name": _name, "type": _text},
    optional={
        "params": st.dictionaries(_text, _param, max_size=3),
        "init": st.dictionaries(_text, st.one_of(_float, st.integers(-100, 100), _text), max_size=2),
        "doc": _text,
    },
)
_fault = st.fixed_dictionaries(
    {"name": _name, "class": st.sampled_from(["component", "connector", "bridge", "signal"]), "kind": _text,
     "domain": _text, "target": _text, "element": _text},
    optional={
        "intensity": _float, "active": st.booleans(), "scale": st.one_of(_float, _text),
        "coefficients": st.dictionaries(_text, _float, max_size=2),
        "profile": st.fixed_dictionaries({"type": st.sampled_from(["step", "ramp"]), "t_on": st.one_of(_float, _text)}),
        "scale_method": st.dictionaries(_text, _json, max_size=2),
    },
)
_netlist = st.fixed_dictionaries(
    {"sra": st.just(1), "model": _text},
    optional={
        "description": _text,
        "components": st.lists(_component, max_size=4),
        "connections": st.lists(st.lists(_text, max_size=3), max_size=3),
        "outputs": st.lists(_text, max_size=3),
        "experiment": st.fixed_dictionaries({}, optional={"t_end": st.one_of(_float, _text), "rtol": _float,
                                                            "solver": st.sampled_from(["BDF", "RK45"])}),
        "subsystems": st.lists(st.fixed_dictionaries({"name": _name, "file": _text},
                                                     optional={"params": st.dictionaries(_text, _param, max_size=2),
                                                               "expose": st.dictionaries(_text, _text, max_size=2)}),
                               max_size=2),
        "faults": st.lists(_fault, max_size=2),
        "requirements": st.lists(st.fixed_dictionaries({"name": _name}, optional={
            "assert": st.lists(_text, max_size=2), "of": st.lists(_name, max_size=2),
            "combine": st.sampled_from(["all", "any", "none"]), "validity": _text}), max_size=2),
        "changes": st.lists(st.fixed_dictionaries({"op": _text, "target": _text}, optional={
            "rule": _text, "before": st.dictionaries(_text, _json, max_size=2),
            "after": st.dictionaries(_text, _json, max_size=2)}), max_size=2),
    },
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_netlist)
def test_any_netlist_round_trips(doc):
    n = Netlist.model_validate(doc)
    canonical = to_document(n)
    yaml_text = dumps(n, "yaml")
    from_yaml = loads(yaml_text, "yaml")
    assert to_document(from_yaml) == canonical
    xml_text = dumps(from_yaml, "xml")
    from_xml = loads(xml_text, "xml")
    assert to_document(from_xml) == canonical
    assert dumps(from_xml, "yaml") == yaml_text
    assert dumps(loads(yaml_text, "yaml"), "xml") == xml_text


# -- limits ------------------------------------------------------------------------------------

def test_large_input_is_refused_before_parsing(tmp_path):
    big = tmp_path / "big.yaml"
    with open(big, "w") as fh:
        fh.write("sra: 1\nmodel: big\ndescription: ")
        fh.write("x" * (50 * 1024 * 1024))
    assert big.stat().st_size > MAX_INPUT_BYTES
    with pytest.raises(InputError) as info:
        load(big)
    assert str(info.value).startswith(f"{big}:1:1: file is ")


def test_unknown_suffix():
    with pytest.raises(InputError, match="unknown model format"):
        load("model.json")


# -- reader errors at their position -----------------------------------------------------------

@pytest.mark.parametrize(
    "text, where, fragment",
    [
        ("sra: 1\nmodel: m\ndescription: " + "[" * 100 + "]" * 100, "f.yaml:3:", "maximum depth"),
        ("sra: 1\nmodel: !!python/object:os.system x\n", "f.yaml:2:8", "is not supported"),
        ("sra: 1\nmodel: m\n<<: {a: 1}\n", "f.yaml:3:1", "merge keys"),
        ("", "f.yaml:1:1", "empty document"),
        ("- 1\n", "f.yaml:1:1", "must be a mapping"),
        ("model: m\n", "f.yaml:1:1", "missing format version"),
        ("sra: 1\nmodel: m\ncomponents: [{name: R, type: t, params: {R: {a: 1}}}]\n", "f.yaml:3:45",
         "components[0].params.R: invalid value {'a': 1} (expected bool or int or float or str"),
        ("sra: 1\nmodel: m\nexperiment: {solver: Euler}\n", "f.yaml:3:22", "experiment.solver: input should be 'auto', 'BDF'"),
        ("sra: 1\nmodel: m\ncomponents: [{name: R}]\n", "f.yaml:3:14", "components[0].type: field required"),
    ],
)
def test_yaml_reader_errors(text, where, fragment):
    with pytest.raises(InputError) as info:
        loads(text, "yaml", "f.yaml")
    assert str(info.value).startswith(where) and fragment in str(info.value)


def test_xml_quoting_keeps_strings_strings():
    n = Netlist.model_validate({"sra": 1, "model": "10", "components": [
        {"name": "a", "type": "t", "params": {"s": "10", "q": "'x'", "e": "", "t": [[0, 1], [2, 3]], "l": [1.5], "b": True}}]})
    xml = dumps(n, "xml")
    assert '<param name="s">\'10\'</param>' in xml and '<param name="b">true</param>' in xml
    assert "<row>0.0 1.0</row>" in xml and "<list>1.5</list>" in xml
    assert 'model="10"' in xml  # a name is always text, never quoted
    assert to_document(loads(xml, "xml")) == to_document(n)


@pytest.mark.parametrize(
    "xml, where, fragment",
    [
        ('<netlist sra="1" model="m">\n  <componentz name="a"/>\n</netlist>', "f.xml:2:3", "unknown element <componentz>"),
        ('<model sra="1"/>', "f.xml:1:1", "root element must be <netlist>"),
        ('<netlist sra="1" model="m" colour="red"/>', "f.xml:1:28", "unknown key 'colour'"),
        ('<netlist sra="1" model="m">\n <component name="a" type="t">\n  <param>1</param>\n </component>\n</netlist>',
         "f.xml:3:3", "needs a name attribute"),
        ('<netlist sra="1" model="m">\n <component name="a" type="t">\n  <param name="x">1</param><param name="x">2</param>\n'
         ' </component>\n</netlist>', "f.xml:3:", "duplicate key 'x'"),
        ('<netlist sra="1" model="m"><change op="x" target="y"><before>{oops</before></change></netlist>', "f.xml:1:",
         "must hold JSON"),
        ('<netlist sra="2" model="m"/>', "f.xml:1:10", "unknown format version 2"),
    ],
)
def test_xml_reader_errors(xml, where, fragment):
    with pytest.raises(InputError) as info:
        loads(xml, "xml", "f.xml")
    assert str(info.value).startswith(where) and fragment in str(info.value)
