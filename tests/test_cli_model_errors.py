"""Every bad-input case of issue 2 through the CLI: FILE:LINE:COL on stderr, exit 2, nothing written.

Each case converts the model (``sra convert bad.yaml -o out.xml``): the error must name the exact
position, the process must exit 2 without a traceback, and the output file must not exist.
"""

import socket
import threading
from textwrap import dedent

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.library import registry
from sra_aug.library.types import Parameter, Port, Registry, define

runner = CliRunner()

HEAD = "sra: 1\nmodel: m\n"


def run_convert(tmp_path, files: dict[str, str | bytes], main: str, out: str = "out.xml"):
    for name, content in files.items():
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(dedent(content))
    result = runner.invoke(app, ["convert", str(tmp_path / main), "-o", str(tmp_path / out)])
    return result, tmp_path / out


def assert_error(tmp_path, files, main, line, col, fragment):
    result, out = run_convert(tmp_path, files, main)
    assert result.exit_code == 2, (result.stdout, result.stderr)
    assert result.stdout == ""
    first = result.stderr.splitlines()[0]
    assert first.startswith(f"{tmp_path / main}:{line}:{col}: "), first
    assert fragment in first, first
    assert "Traceback" not in result.stderr
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temp file left


RC = HEAD + """\
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10}}
  - {name: R1, type: electrical.Resistor, params: {R: "1 kOhm"}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, V1.n, G.p]
"""


def test_valid_model_converts(tmp_path):
    result, out = run_convert(tmp_path, {"m.yaml": RC}, "m.yaml")
    assert result.exit_code == 0, result.stderr
    assert out.exists() and out.read_text().startswith("<?xml")
    assert result.stdout == ""


def test_malformed_yaml(tmp_path):
    bad = RC.replace("{name: R1, type", "{name: R1 type: x,")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 19, "malformed YAML")


def test_malformed_xml(tmp_path):
    bad = '<?xml version="1.0"?>\n<netlist sra="1" model="m">\n  <component name="R1" type="x">\n</netlist>\n'
    assert_error(tmp_path, {"m.xml": bad}, "m.xml", 4, 11, "malformed XML")


def test_unknown_format_version(tmp_path):
    assert_error(tmp_path, {"m.yaml": RC.replace("sra: 1", "sra: 2")}, "m.yaml", 1, 6, "unknown format version 2")


def test_schema_error_is_mapped_to_its_position(tmp_path):
    bad = RC.replace("{name: R1,", "{name: 1R,")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 12, "components[1].name")


def test_unknown_key(tmp_path):
    bad = RC.replace("params: {R:", "parms: {R:")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 43, "components[1]: unknown key 'parms'")


def test_duplicate_key(tmp_path):
    bad = RC.replace("params: {V: 10}", "params: {V: 10, V: 11}")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 4, 62, "duplicate key 'V'")


def test_alias_bomb(tmp_path):
    bomb = HEAD + 'description: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' \
        "outputs: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\n"
    assert_error(tmp_path, {"m.yaml": bomb}, "m.yaml", 3, 14, "anchors and aliases are not supported")


def test_unknown_component_type(tmp_path):
    bad = RC.replace("electrical.Resistor", "electrical.Resistr")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 22, "unknown component type 'electrical.Resistr' (did you mean 'electrical.Resistor'?)")


def test_unknown_port(tmp_path):
    bad = RC.replace("[V1.p, R1.p]", "[V1.p, R1.q]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 8, 12, "component 'R1' has no port 'q'")


def test_unknown_parameter(tmp_path):
    bad = RC.replace('{R: "1 kOhm"}', '{r: "1 kOhm"}')
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 52, "component 'R1': unknown parameter 'r' (did you mean 'R'?)")


def _registry_with(*types):
    reg = Registry()
    for name in registry().names():
        reg.register(registry()[name])
    for t in types:
        reg.register(t)
    return reg


def test_missing_parameter(tmp_path, monkeypatch):
    needy = define("testing.Needy", "needs R", ports=(Port("p", "electrical"),),
                   parameters=(Parameter("R", "Ohm", None, "resistance without a default"),))
    monkeypatch.setattr("sra_aug.netlist.resolve.registry", lambda: _registry_with(needy))
    bad = RC.replace("  - {name: G,", "  - {name: N1, type: testing.Needy}\n  - {name: G,")
    bad = bad.replace("[V1.p, R1.p]", "[V1.p, R1.p, N1.p]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 6, 5, "component 'N1': missing parameter 'R'")


def test_wrong_unit_dimension(tmp_path):
    bad = RC.replace('"1 kOhm"', '"1 kV"')
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 55, "unit 'kV' has dimension")


def test_value_out_of_bounds(tmp_path):
    bad = RC.replace('"1 kOhm"', '"-1 kOhm"')
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 55, "parameter 'R' must be >= 0, got -1000")


@pytest.mark.parametrize("value", ["9" * 5000, "0x" + "f" * 400, "0o" + "7" * 400, ".inf", ".nan"])
def test_numbers_beyond_the_float_range_are_refused(tmp_path, value):
    # 5000 decimal digits exceed Python's int conversion limit; 0x/0o integers overflow a float
    bad = RC.replace('"1 kOhm"', value)
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 5, 55, "parameter 'R': number out of range")


def test_an_integer_parameter_beyond_the_float_range_is_refused(tmp_path):
    bad = RC.replace('{name: G, type: electrical.Ground}',
                     '{name: G, type: electrical.Ground}\n  - {name: B, type: rotational.RegularisedBrake, params: {nSurfaces: 0x' + 'f' * 400 + '}}')
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 7, 70, "parameter 'nSurfaces': integer out of range")


def test_a_table_entry_beyond_the_float_range_is_refused(tmp_path):
    bad = RC.replace('{name: G, type: electrical.Ground}',
                     '{name: G, type: electrical.Ground}\n  - {name: T, type: signal.Table1D, params: {table: [[0, 1], [1, 0x' + 'f' * 400 + ']]}}')
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 7, 53, "params.table: invalid value [[0, 1], [1, 4446")
    first = runner.invoke(app, ["validate", str(tmp_path / "m.yaml")]).stderr.splitlines()[0]
    assert len(first) < len(str(tmp_path)) + 200  # the 482-digit number is shortened


def test_an_output_grid_beyond_memory_is_refused(tmp_path):
    # 1000 s at 1 ps would be 1e15 samples (7 PiB for the time axis alone)
    bad = RC + "experiment: {t_end: 1000, interval: 1e-12}\n"
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 37, "gives 1e+15 output points over 1000 s")


def test_a_run_storing_more_values_than_memory_holds_is_refused_before_it_starts(tmp_path):
    # 10,000,001 points are within the grid's limit, but with every one of the circuit's 18
    # variables (it names no outputs) they are 180,000,018 values: refused before the integration starts
    (tmp_path / "m.yaml").write_text(dedent(RC) + "experiment: {t_end: 100000, interval: 0.01}\n")
    out = tmp_path / "r.csv"
    result = runner.invoke(app, ["simulate", str(tmp_path / "m.yaml"), "-o", str(out)])
    assert result.exit_code == 2, result.stderr
    assert "10000001 output points of 18 signals are 180,000,018 values; at most 20,000,000" in result.stderr
    # located at the interval that makes the grid (line 10: the experiment), not at an option not given
    assert result.stderr.startswith(f"{tmp_path / 'm.yaml'}:10:39: simulation settings:"), result.stderr
    assert "Traceback" not in result.stderr and not out.exists()


def test_an_unknown_signal_in_vars_is_located_at_its_column(tmp_path):
    (tmp_path / "m.yaml").write_text(dedent(RC))
    out = tmp_path / "r.csv"
    result = runner.invoke(app, ["simulate", str(tmp_path / "m.yaml"), "--vars", "R1.v,R1.x", "-o", str(out)])
    assert result.exit_code == 2, result.stderr
    assert result.stderr.startswith("<option --vars>:1:6: unknown variable 'R1.x' (did you mean 'R1.v'?)"), result.stderr
    assert not out.exists()


def test_a_run_whose_span_overflows_is_refused(tmp_path):
    bad = RC + "experiment: {t_start: -1e308, t_end: 1e308}\n"
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 38, "the span t_end - t_start overflows")


def test_duplicate_component_names(tmp_path):
    bad = RC.replace("{name: G,", "{name: R1,")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 6, 12, "duplicate component name 'R1'")


def test_port_connected_twice(tmp_path):
    bad = RC.replace("[R1.n, V1.n, G.p]", "[R1.n, V1.n, G.p]\n  - [R1.p, G.p]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 6, "port 'R1.p' is connected twice (first at")


def test_ports_of_different_domains(tmp_path):
    bad = RC.replace("  - {name: G,", "  - {name: M, type: translational.Mass}\n  - {name: G,")
    bad = bad.replace("[R1.n, V1.n, G.p]", "[R1.n, V1.n, G.p, M.flange_a]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 23, "ports of different domains in one node")


SIGNALS = HEAD + """\
components:
  - {name: a, type: signal.Constant}
  - {name: b, type: signal.Constant}
  - {name: g, type: signal.Gain}
connections:
  - [a.y, g.u]
"""


def test_two_signal_outputs_in_one_node(tmp_path):
    bad = SIGNALS.replace("[a.y, g.u]", "[a.y, b.y, g.u]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 8, 11, "two signal outputs in one node: 'a.y' and 'b.y'")


def test_unconnected_signal_input(tmp_path):
    bad = SIGNALS.replace("  - [a.y, g.u]\n", "  - [a.y, b.y]\n").replace("{name: b, type: signal.Constant}", "{name: b, type: signal.Gain}")
    bad = bad.replace("[a.y, b.y]", "[a.y, b.u]")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 6, 5, "component 'g': signal input 'u' is not connected")


def test_required_port_unconnected(tmp_path, monkeypatch):
    strict = define("testing.Strict", "port p must be connected",
                    ports=(Port("p", "electrical", required=True), Port("n", "electrical")))
    monkeypatch.setattr("sra_aug.netlist.resolve.registry", lambda: _registry_with(strict))
    bad = RC.replace("  - {name: G,", "  - {name: S, type: testing.Strict}\n  - {name: G,")
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 6, 5, "component 'S': port 'p' must be connected")


def test_unknown_component_in_outputs(tmp_path):
    bad = RC + "outputs: [R1.v, R2.v]\n"
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 17, "output 'R2.v': unknown component 'R2' (did you mean 'R1'?)")


def test_unknown_variable_in_outputs(tmp_path):
    bad = RC + "outputs: [R1.w]\n"
    assert_error(tmp_path, {"m.yaml": bad}, "m.yaml", 10, 11, "component 'R1' has no variable 'w'")


def test_include_cycle(tmp_path):
    a = HEAD + "subsystems:\n  - {name: b, file: b.yaml}\n"
    b = HEAD + "subsystems:\n  - {name: c, file: sub/c.yaml}\n"
    c = HEAD + "subsystems:\n  - {name: a, file: ../a.yaml}\n"
    (tmp_path / "sub").mkdir()
    result, out = run_convert(tmp_path, {"a.yaml": a, "b.yaml": b, "sub/c.yaml": c}, "a.yaml")
    assert result.exit_code == 2
    assert result.stderr.startswith(f"{tmp_path / 'sub' / 'c.yaml'}:4:21: include cycle: a.yaml -> b.yaml -> c.yaml -> a.yaml")
    assert not out.exists()


def test_fifty_megabyte_input(tmp_path):
    big = tmp_path / "m.yaml"
    with open(big, "w") as fh:
        fh.write(RC + "description: " + "x" * (50 * 1024 * 1024) + "\n")
    result = runner.invoke(app, ["convert", str(big), "-o", str(tmp_path / "out.xml")])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"{big}:1:1: file is ")
    assert "more than the limit" in result.stderr
    assert not (tmp_path / "out.xml").exists()


@pytest.fixture
def listener():
    """A local TCP server that counts connections: a fetch by the XML parser would show here."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(4)
    server.settimeout(0.2)
    hits = []
    stop = threading.Event()

    def accept():
        while not stop.is_set():
            try:
                conn, _ = server.accept()
            except OSError:
                continue
            hits.append(1)
            conn.close()

    thread = threading.Thread(target=accept, daemon=True)
    thread.start()
    yield server.getsockname()[1], hits
    stop.set()
    thread.join()
    server.close()


def test_xml_with_dtd_is_refused(tmp_path):
    bad = '<?xml version="1.0"?>\n<!DOCTYPE netlist [\n  <!ELEMENT netlist ANY>\n]>\n<netlist sra="1" model="m"/>\n'
    assert_error(tmp_path, {"m.xml": bad}, "m.xml", 2, 1, "DOCTYPE")


def test_xml_external_entity_is_never_fetched(tmp_path, listener):
    port, hits = listener
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET")
    bad = (f'<?xml version="1.0"?>\n<!DOCTYPE netlist [ <!ENTITY s SYSTEM "file://{secret}">\n'
           f'  <!ENTITY n SYSTEM "http://127.0.0.1:{port}/x"> ]>\n'
           '<netlist sra="1" model="m"><description>&s;&n;</description></netlist>\n')
    assert_error(tmp_path, {"m.xml": bad}, "m.xml", 2, 1, "DOCTYPE")
    result, _ = run_convert(tmp_path, {"m.xml": bad}, "m.xml")
    assert "TOP-SECRET" not in result.stdout + result.stderr
    assert hits == []


def test_xml_doctype_in_utf16_is_refused_too(tmp_path):
    text = '<?xml version="1.0" encoding="UTF-16"?>\n<!DOCTYPE netlist>\n<netlist sra="1" model="m"/>\n'
    result, out = run_convert(tmp_path, {"m.xml": text.encode("utf-16")}, "m.xml")
    assert result.exit_code == 2
    assert "DOCTYPE is not allowed" in result.stderr
    assert not out.exists()


def test_xinclude_is_never_processed(tmp_path, listener):
    port, hits = listener
    (tmp_path / "secret.txt").write_text("TOP-SECRET")
    bad = ('<?xml version="1.0"?>\n<netlist sra="1" model="m" xmlns:xi="http://www.w3.org/2001/XInclude">\n'
           f'  <description><xi:include href="http://127.0.0.1:{port}/x" parse="text"/></description>\n'
           '  <xi:include href="secret.txt" parse="text"/>\n</netlist>\n')
    assert_error(tmp_path, {"m.xml": bad}, "m.xml", 3, 16, "XInclude is not supported")
    assert hits == []
