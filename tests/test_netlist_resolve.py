"""Resolution: SI values, defaults, structural parameters, init, subsystems, --set values, speed."""

from pathlib import Path
from textwrap import dedent

import pytest

from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.netlist.io import load, loads
from sra_aug.netlist.model import Component, Netlist
from sra_aug.netlist.resolve import resolve, resolve_value

EXAMPLES = sorted((Path(__file__).parents[1] / "examples" / "models").glob("*.yaml"))


def model(text: str, file: str = "m.yaml"):
    return loads(dedent(text), "yaml", file)


def test_values_become_si_and_defaults_fill_in():
    r = resolve(model("""\
        sra: 1
        model: m
        components:
          - {name: V1, type: electrical.StepVoltage, params: {V: 10, t_start: 100 ms}}
          - {name: R1, type: electrical.Resistor, params: {R: 4.7 kOhm}}
          - {name: C1, type: electrical.Capacitor, params: {C: 100 uF}, init: {v: 2 V}}
          - {name: G, type: electrical.Ground}
        connections:
          - [V1.p, R1.p]
          - [R1.n, C1.p]
          - [C1.n, V1.n, G.p]
        outputs: [C1.v, R1.p.i]
        experiment: {t_end: 2 min, max_step: 1 ms}
        """))
    assert r.components["V1"].params == {"V": 10.0, "offset": 0.0, "t_start": 0.1}
    assert r.components["R1"].params == {"R": 4700.0, "T_ref": 300.15, "alpha": 0.0}  # defaults fill in
    assert r.components["C1"].params == {"C": 1e-4}
    assert r.components["C1"].init == {"v": 2.0}
    assert r.components["C1"].init_fixed == frozenset({"v"})
    assert r.nodes == [[("V1", "p"), ("R1", "p")], [("R1", "n"), ("C1", "p")], [("C1", "n"), ("V1", "n"), ("G", "p")]]
    assert r.outputs == ["C1.v", "R1.p.i"]
    assert (r.experiment.t_end, r.experiment.max_step) == (120.0, 1e-3)


def test_structural_and_integer_parameters_are_separate():
    r = resolve(model("""\
        sra: 1
        model: m
        components:
          - {name: D1, type: electrical.Diode, params: {ideal: true}}
          - {name: B, type: rotational.RegularisedBrake, params: {nSurfaces: 4, mu: 0.3}}
          - {name: u, type: signal.Constant}
        connections:
          - [u.y, B.u]
        """))
    assert r.components["D1"].structural["ideal"] is True
    assert "ideal" not in r.components["D1"].params
    assert r.components["B"].structural["nSurfaces"] == 4
    assert r.components["B"].params["mu"] == 0.3


def test_tables_become_arrays():
    r = resolve(model("""\
        sra: 1
        model: m
        components:
          - {name: tt, type: signal.TunableTimeTable, params: {table: [[0, 0], [1, 2], [3, 2]]}}
        """))
    table = r.components["tt"].params["table"]
    assert table == ((0.0, 0.0), (1.0, 2.0), (3.0, 2.0)) and all(type(v) is float for row in table for v in row)


def test_decreasing_table_is_an_error():
    with pytest.raises(InputError, match="must not decrease"):
        resolve(model("""\
            sra: 1
            model: m
            components:
              - {name: tt, type: signal.TunableTimeTable, params: {table: [[0, 0], [2, 2], [1, 2]]}}
            """))


def test_resolve_value_for_the_command_line():
    R = registry()["electrical.Resistor"].parameter("R")
    assert resolve_value(R, "2k") == 2000.0
    assert resolve_value(R, "3.3 kOhm") == 3300.0
    assert resolve_value(R, 5) == 5.0
    with pytest.raises(InputError, match="must be >= 0"):
        resolve_value(R, "-1")
    ideal = registry()["electrical.Diode"].parameter("ideal")
    assert resolve_value(ideal, "true") is True and resolve_value(ideal, False) is False
    with pytest.raises(InputError, match="true or false"):
        resolve_value(ideal, 1)
    n = registry()["rotational.RegularisedBrake"].parameter("nSurfaces")
    assert resolve_value(n, "3") == 3
    with pytest.raises(InputError, match="must be >= 1"):
        resolve_value(n, "0")
    with pytest.raises(InputError, match="takes an integer"):
        resolve_value(n, "2.5")


def test_init_with_units_against_the_variable_unit():
    r = resolve(model("""\
        sra: 1
        model: m
        components:
          - {name: car, type: translational.Mass, params: {m: 1.2 t}, init: {v: 100 km/h, s: 0}}
        """))
    assert r.components["car"].params["m"] == 1200.0
    assert r.components["car"].init == {"v": pytest.approx(27.7777777777777777), "s": 0.0}
    with pytest.raises(InputError) as info:
        resolve(model("""\
            sra: 1
            model: m
            components:
              - {name: car, type: translational.Mass, init: {v: 3 kg}}
            """))
    assert str(info.value).startswith("m.yaml:4:53: component 'car': init 'v'")


def test_experiment_must_end_after_it_starts():
    with pytest.raises(InputError, match="t_end"):
        resolve(model("sra: 1\nmodel: m\nexperiment: {t_start: 2, t_end: 1 s}\n"))
    with pytest.raises(InputError, match="experiment t_end"):
        resolve(model("sra: 1\nmodel: m\nexperiment: {t_end: 3 kg}\n"))


def test_signal_node_needs_a_driver():
    with pytest.raises(InputError, match="needs one output"):
        resolve(model("""\
            sra: 1
            model: m
            components:
              - {name: a, type: signal.Gain}
              - {name: b, type: signal.Gain}
              - {name: c, type: signal.Constant}
            connections:
              - [a.u, b.u]
              - [c.y, a.y]
            """))


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_examples_resolve(path):
    r = resolve(load(path))
    assert r.components and r.nodes


def test_drivetrain_example_numbers():
    r = resolve(load(Path(__file__).parents[1] / "examples" / "models" / "drivetrain_brake.yaml"))
    c = r.components
    assert c["vehicle"].init["v"] == pytest.approx(100 / 3.6)
    assert c["hub"].init["w"] * c["wheel"].params["radius"] == pytest.approx(c["vehicle"].init["v"], rel=1e-15)
    torque = c["brake"].params["mu"] * c["brake"].params["r_eff"] * c["brake"].structural["nSurfaces"] * c["pedal"].params["height"]
    radius = c["wheel"].params["radius"]
    mass = c["vehicle"].params["m"] + c["hub"].params["J"] / radius**2
    stop = (100 / 3.6) / (torque / radius / mass)
    assert 4.0 < stop < 5.0


# -- subsystems --------------------------------------------------------------------------------

BRAKE = """\
sra: 1
model: brake_circuit
components:
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: R2, type: electrical.Resistor, params: {R: 3 kOhm}}
connections:
  - [R1.n, R2.p]
outputs: [R2.i]
"""


def write(tmp_path, files):
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(dedent(text))
    return tmp_path


def test_subsystem_is_flattened_with_exposed_ports_and_overrides(tmp_path):
    write(tmp_path, {"parts/brake.yaml": BRAKE, "top.yaml": """\
        sra: 1
        model: top
        components:
          - {name: V1, type: electrical.ConstantVoltage, params: {V: 12}}
          - {name: G, type: electrical.Ground}
        subsystems:
          - {name: brakes, file: parts/brake.yaml, params: {R1.R: 2 kOhm}, expose: {a: R1.p, b: R2.n, mid: R2.p}}
        connections:
          - [V1.p, brakes.a]
          - [brakes.b, V1.n, G.p]
          - [brakes.mid, G.p]
        outputs: [brakes.R1.v]
        """})
    with pytest.raises(InputError, match="connected twice"):
        resolve(load(tmp_path / "top.yaml"))
    (tmp_path / "top.yaml").write_text((tmp_path / "top.yaml").read_text().replace("  - [brakes.mid, G.p]\n", ""))
    r = resolve(load(tmp_path / "top.yaml"))
    assert set(r.components) == {"V1", "G", "brakes.R1", "brakes.R2"}
    assert r.components["brakes.R1"].params["R"] == 2000.0
    assert r.components["brakes.R2"].params["R"] == 3000.0
    nodes = sorted(sorted(n) for n in r.nodes)
    assert nodes == sorted([
        sorted([("V1", "p"), ("brakes.R1", "p")]),
        sorted([("brakes.R1", "n"), ("brakes.R2", "p")]),
        sorted([("brakes.R2", "n"), ("V1", "n"), ("G", "p")]),
    ])
    assert r.outputs == ["brakes.R2.i", "brakes.R1.v"]


def test_exposed_port_connected_inside_and_outside_joins_the_nodes(tmp_path):
    write(tmp_path, {"brake.yaml": BRAKE, "top.yaml": """\
        sra: 1
        model: top
        components:
          - {name: G, type: electrical.Ground}
        subsystems:
          - {name: s, file: brake.yaml, expose: {mid: R1.n}}
        connections:
          - [s.mid, G.p]
        """})
    r = resolve(load(tmp_path / "top.yaml"))
    assert sorted(sorted(n) for n in r.nodes) == [[("G", "p"), ("s.R1", "n"), ("s.R2", "p")]]


def test_nested_subsystems_and_outer_override_wins(tmp_path):
    write(tmp_path, {"brake.yaml": BRAKE, "axle.yaml": """\
        sra: 1
        model: axle
        subsystems:
          - {name: left, file: brake.yaml, params: {R1.R: 5 kOhm}, expose: {p: R1.p}}
          - {name: right, file: brake.yaml, expose: {p: R1.p}}
        """, "car.yaml": """\
        sra: 1
        model: car
        components:
          - {name: V1, type: electrical.ConstantVoltage}
        subsystems:
          - {name: front, file: axle.yaml, params: {left.R1.R: 7 kOhm}, expose: {l: left.p, r: right.p}}
        connections:
          - [V1.p, front.l, front.r]
        """})
    r = resolve(load(tmp_path / "car.yaml"))
    assert r.components["front.left.R1"].params["R"] == 7000.0
    assert r.components["front.right.R1"].params["R"] == 1000.0
    node = next(n for n in r.nodes if ("V1", "p") in n)
    assert sorted(node) == [("V1", "p"), ("front.left.R1", "p"), ("front.right.R1", "p")]


def test_subsystem_errors_point_into_the_right_file(tmp_path):
    write(tmp_path, {"brake.yaml": BRAKE.replace("R: 3 kOhm", "R: 3 kV"), "top.yaml": """\
        sra: 1
        model: top
        subsystems:
          - {name: s, file: brake.yaml, params: {R9.R: 1}}
        """})
    with pytest.raises(InputError) as info:
        resolve(load(tmp_path / "top.yaml"))
    assert str(info.value).startswith(f"{tmp_path / 'brake.yaml'}:5:55: component 's.R2'")
    (tmp_path / "brake.yaml").write_text(BRAKE)
    with pytest.raises(InputError) as info:
        resolve(load(tmp_path / "top.yaml"))
    assert str(info.value).startswith(f"{tmp_path / 'top.yaml'}:4:42: subsystem 's' has no component 'R9'")
    (tmp_path / "top.yaml").write_text("sra: 1\nmodel: top\nsubsystems:\n  - {name: s, file: nothere.yaml}\n")
    with pytest.raises(InputError, match="not found"):
        resolve(load(tmp_path / "top.yaml"))


@pytest.mark.parametrize("target, message", [
    ("/etc/passwd", "subsystem 's': /etc/passwd: unknown model format '(no suffix)'"),
    ("/dev/null", "subsystem 's': file '/dev/null' not found"),  # not a regular file
    (".", "subsystem 's': file '.' not found"),
])
def test_a_subsystem_that_is_no_model_file_is_located(tmp_path, target, message):
    write(tmp_path, {"top.yaml": f"""\
        sra: 1
        model: top
        subsystems:
          - {{name: s, file: {target}}}
        """})
    with pytest.raises(InputError) as info:
        resolve(load(tmp_path / "top.yaml"))
    assert str(info.value).startswith(f"{tmp_path / 'top.yaml'}:4:21: {message}")


def test_exposing_an_unknown_port(tmp_path):
    write(tmp_path, {"brake.yaml": BRAKE, "top.yaml": """\
        sra: 1
        model: top
        subsystems:
          - {name: s, file: brake.yaml, expose: {a: R1.x}}
        """})
    with pytest.raises(InputError) as info:
        resolve(load(tmp_path / "top.yaml"))
    assert str(info.value).startswith(f"{tmp_path / 'top.yaml'}:4:45: component 's.R1' has no port 'x'")


# -- size ----------------------------------------------------------------------------------------

def test_a_chain_of_ten_thousand_resistors_resolves_node_by_node():
    n = 10_000
    comps = [Component(name="G", type="electrical.Ground"), Component(name="V", type="electrical.ConstantVoltage")]
    comps += [Component(name=f"R{i}", type="electrical.Resistor", params={"R": "1 kOhm"}) for i in range(n)]
    conns = [["V.p", "R0.p"], ["V.n", "G.p", f"R{n - 1}.n"]] + [[f"R{i}.n", f"R{i + 1}.p"] for i in range(n - 1)]
    r = resolve(Netlist(sra=1, model="chain", components=comps, connections=conns))
    assert len(r.components) == n + 2 and len(r.nodes) == n + 1
    assert all(r.components[f"R{i}"].params["R"] == 1000.0 for i in range(n))
    joined = {frozenset(node) for node in r.nodes}
    assert all(frozenset({(f"R{i}", "n"), (f"R{i + 1}", "p")}) in joined for i in range(n - 1))
