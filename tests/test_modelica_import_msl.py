"""Original MSL v4.0.0 example sources, imported and simulated, land inside the reference tube.

The tube is the csv-compare one: every signal of the example's comparisonSignals.txt within
2e-3 of the signal's range of the official reference result, at every reference time point.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from sra_aug.errors import InputError
from sra_aug.netlist.io import dumps, load, loads
from sra_aug.scenario import run
from sra_aug.sim.compare import compare
from sra_aug.sim.result import read_result

DATA = Path(__file__).parent / "data" / "msl"
TUBE = 2e-3

EXAMPLES = [
    "Mechanics.Rotational.Examples.First",
    "Mechanics.Rotational.Examples.RollingWheel",
    "Mechanics.Translational.Examples.Accelerate",
    "Mechanics.Translational.Examples.Damper",
    "Mechanics.Translational.Examples.Oscillator",
    "Mechanics.Translational.Examples.SignConvention",
    "Mechanics.Translational.Examples.InitialConditions",
    "Mechanics.Translational.Examples.Sensors",
    "Electrical.Analog.Examples.CauerLowPassAnalog",
    "Electrical.Analog.Examples.CharacteristicIdealDiodes",
    "Thermal.HeatTransfer.Examples.TwoMasses",
]


def _reference(folder: Path) -> tuple[list[str], np.ndarray]:
    name = folder.name.rsplit(".", 1)[1]
    with open(folder / f"{name}.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.mark.parametrize("example", EXAMPLES)
def test_example_inside_reference_tube(example: str) -> None:
    folder = DATA / example
    name = example.rsplit(".", 1)[1]
    netlist = load(folder / f"{name}.mo")
    header, ref = _reference(folder)
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    assert header == ["time", *signals]
    span = netlist.experiment.t_end - netlist.experiment.t_start
    result = run(netlist, outputs=signals, interval=span / 5000)  # output finer than the reference
    t = ref[:, 0]
    assert abs(result.time[-1] - t[-1]) < 1e-9
    for k, signal in enumerate(signals, start=1):
        expected = ref[:, k]
        width = TUBE * max(float(np.ptp(expected)), 1e-12)
        got = np.interp(t, result.time, result[signal])
        worst = float(np.max(np.abs(got - expected)))
        assert worst <= width, f"{example}: {signal} leaves the tube by {worst / width:.2f} x its width"


# Examples with events (switches, Boolean signals): compared with the csv-compare tube, which is
# 2e-3 of the time span wide as well, so that an event found a little earlier or later passes.
# Translational.Examples.Friction computes its SupportFriction table by an MSL function called
# with named arguments (GenerateStribeckFrictionTable(F_prop=1, ...), msl_functions.py).
# Blocks.Examples.PID_Controller (the class text of Modelica/Blocks/package.mo with its `within`):
# an inner block's modifier (PI's limiter(u(start=0))), one-element arrays (deltaq={driveAngle},
# kinematicPTP.y[1]) and the initial equation der(spring.w_rel) = 0 beside LimPID's SteadyState.
EVENT_EXAMPLES = ["Thermal.HeatTransfer.Examples.ControlledTemperature", "Mechanics.Translational.Examples.Friction",
                  "Blocks.Examples.PID_Controller"]


@pytest.mark.parametrize("example", EVENT_EXAMPLES)
def test_example_with_events_inside_the_csv_compare_tube(example: str) -> None:
    folder = DATA / example
    name = example.rsplit(".", 1)[1]
    reference = read_result(folder / f"{name}.csv")
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    assert reference.names == signals
    result = run(load(folder / f"{name}.mo"), outputs=signals)
    outside = [d for d in compare(reference, result, tol=TUBE, names=signals) if not d.inside]
    assert not outside, "; ".join(f"{d.name} {d.deviation:.3g} at t = {d.time:g}" for d in outside)


def test_rectifier_and_its_outputs_from_the_original_source() -> None:
    """Electrical.Analog.Examples.Rectifier: inside the csv-compare tube of the reference (every
    4th row of it, to keep the peaks of the commutation currents), and its own outputs, defined
    by equations (``uDC = Capacitor1.v + Capacitor2.v``, the arrays ``iAC[3]`` and ``uAC[3]``,
    the diodes' ``Losses``), are result signals named as a Modelica tool names them, equal to
    the same sums of the components' signals computed here."""
    folder = DATA / "Electrical.Analog.Examples.Rectifier"
    reference = read_result(folder / "Rectifier.csv")
    signals = (folder / "comparisonSignals.txt").read_text().split()[1:]
    assert reference.names == signals
    netlist = load(folder / "Rectifier.mo")
    assert netlist.aliases["iAC[2]"] == "Inductor2.i" and netlist.aliases["uDC"] == "(Capacitor1.v + Capacitor2.v)"
    own = ["uDC", "iAC[1]", "iAC[2]", "iAC[3]", "uAC[1]", "uAC[2]", "uAC[3]", "Losses"]
    parts = [f"{c}.{x}" for k in (1, 2, 3) for c, x in ((f"Inductor{k}", "i"), (f"Inductor{k}", "n.v"))]
    parts += [f"IdealDiode{k}.{x}" for k in range(1, 7) for x in ("v", "i")]
    result = run(netlist, outputs=signals + own + parts + ["Capacitor1.v", "Capacitor2.v"], interval=2e-5)
    outside = [d for d in compare(reference, result, tol=TUBE, names=signals) if not d.inside]
    assert not outside, "; ".join(f"{d.name} {d.deviation:.3g} at t = {d.time:g}" for d in outside)
    r = result
    assert np.allclose(r["uDC"], r["Capacitor1.v"] + r["Capacitor2.v"], rtol=1e-12, atol=1e-9)
    for k, nxt in ((1, 2), (2, 3), (3, 1)):
        assert np.array_equal(r[f"iAC[{k}]"], r[f"Inductor{k}.i"])
        assert np.allclose(r[f"uAC[{k}]"], r[f"Inductor{k}.n.v"] - r[f"Inductor{nxt}.n.v"], rtol=1e-12, atol=1e-9)
    losses = sum(r[f"IdealDiode{k}.v"] * r[f"IdealDiode{k}.i"] for k in range(1, 7))
    assert np.allclose(r["Losses"], losses, rtol=1e-9, atol=1e-6)
    assert 1e3 < float(np.mean(r["Losses"][r.time > 0.05])) < 1e4  # about 2 V knee x 500 A per conducting pair


def test_names_and_values_follow_the_source() -> None:
    """Rotational.Examples.First: MSL names kept, parameter expressions and start values mapped."""
    netlist = load(DATA / "Mechanics.Rotational.Examples.First" / "First.mo", "Modelica.Mechanics.Rotational.Examples.First")
    comps = {c.name: c for c in netlist.components}
    assert comps["inertia1"].type == "rotational.Inertia" and comps["inertia1"].params == {"J": 0.1}  # J=Jmotor
    assert comps["inertia3"].params == {"J": 2.0} and comps["inertia3"].init == {"w": 0.0}  # J=Jload
    assert comps["inertia2"].init == {"phi": 0.0, "w": 0.0}
    assert comps["spring"].init == {"phi_rel": 0.0}  # phi_rel(fixed=true): the default start, fixed
    assert comps["sine"].params == {"amplitude": 10.0, "f": 5.0}
    assert ["sine.y", "torque.u"] in netlist.connections  # MSL torque.tau is the registry's input u
    # the gear's support (useSupport=true) sits on the fixed flange, which is what the type assumes;
    # the torque's is its own port, connected there
    assert ["damper.flange_b", "fixed.flange", "torque.support"] in netlist.connections
    assert comps["torque"].params == {"useSupport": True}
    assert netlist.experiment.t_end == 1.0 and netlist.experiment.interval == 0.001
    assert netlist.source.lookup(("components", 2, "params", "J")).line == 16


GUESSES = """\
model Guesses
  Modelica.Mechanics.Rotational.Components.Inertia j1(J=1, w(start=2));
  Modelica.Mechanics.Rotational.Components.Spring sp(c=1);
  Modelica.Mechanics.Rotational.Components.Inertia j2(J=1, phi(start=0.5, fixed=true), w(fixed=true));
equation
  connect(j1.flange_b, sp.flange_a);
  connect(sp.flange_b, j2.flange_a);
end Guesses;
"""


def test_a_guess_is_the_initial_value_only_of_a_state_left_free(tmp_path) -> None:
    """w(start=2) without fixed: a guess (the netlist's ``guess``, no initial equation). j1's
    states are left free by j2's fixed values, so (as Dymola and OpenModelica do) the guess is
    j1.w's initial value; j1.phi keeps its default 0. In Translational.Examples.ElastoGap the
    masses' fixed values determine every state and the springs' s_rel guesses are not used
    (tests/test_msl_mechanics_examples.py)."""
    source = tmp_path / "Guesses.mo"
    source.write_text(GUESSES)
    netlist = load(source)
    assert netlist.component("j1").guess == {"w": 2.0} and not netlist.component("j1").init
    # the netlist's guess survives XML and is the compiler's, whatever the model was read from
    netlist = loads(dumps(netlist, "xml"), "xml", str(tmp_path / "guesses.xml"))
    assert netlist.component("j1").guess == {"w": 2.0}
    result = run(netlist, outputs=["j1.phi", "j1.w", "j2.phi"], interval=0.01)
    # two unit inertias on a unit spring: the centre moves at 1 rad/s, the relative angle
    # phi2 - phi1 = 0.5*cos(sqrt(2)t) - sqrt(2)*sin(sqrt(2)t) from 0.5 and -2 rad/s
    t, r = result.time, np.sqrt(2.0)
    rel = 0.5 * np.cos(r * t) - (2.0 / r) * np.sin(r * t)
    assert np.allclose(result["j2.phi"] - result["j1.phi"], rel, atol=1e-4)
    assert np.allclose(result["j1.phi"] + result["j2.phi"], 0.5 + 2.0 * t, atol=1e-4)


TWO_MASSES = """\
within Modelica.Thermal.HeatTransfer.Examples;
model TwoMassesCore "TwoMasses of MSL v4.0.0 without its two Celsius sensors (ideal: no heat flow)"
  extends Modelica.Icons.Example;
  parameter SI.Temperature T_final_K(fixed=false) "Projected final temperature";
  HeatTransfer.Components.HeatCapacitor mass1(C=15);
  HeatTransfer.Components.HeatCapacitor mass2(C=15, T(start=273.15, fixed=true));
  HeatTransfer.Components.ThermalConductor conduction(G=10);
equation
  connect(mass1.port, conduction.port_a);
  connect(conduction.port_b, mass2.port);
initial equation
  mass1.T = 373.15;
  T_final_K = (mass1.T*mass1.C + mass2.T*mass2.C)/(mass1.C + mass2.C);
  annotation (experiment(StopTime=1.0, Interval=0.001));
end TwoMassesCore;
"""


def test_thermal_two_masses_with_initial_equations(tmp_path) -> None:
    """Initial equations: a start value (mass1.T) and a fixed=false parameter computed from start
    values; the masses then follow the TwoMasses reference result and the closed form."""
    source = tmp_path / "TwoMassesCore.mo"
    source.write_text(TWO_MASSES)
    netlist = load(source)
    assert netlist.component("mass1").init == {"T": 373.15}
    folder = DATA / "Thermal.HeatTransfer.Examples.TwoMasses"
    header, ref = _reference(folder)
    result = run(netlist, outputs=["mass1.T", "mass2.T"], interval=1e-3)
    t = ref[:, 0]
    for k, signal in enumerate(header[1:], start=1):
        got = np.interp(t, result.time, result[signal])
        assert np.max(np.abs(got - ref[:, k])) <= TUBE * np.ptp(ref[:, k])
    closed = 323.15 + 50.0 * np.exp(-10.0 * (2 / 15) * result.time)  # G*(1/C1 + 1/C2) = 4/3 per second
    assert np.allclose(result["mass1.T"], closed, rtol=0, atol=1e-3)  # 2e-5 of the 50 K range


def test_docs_list_every_mapped_class() -> None:
    from sra_aug.netlist.modelica.classmap import CLASSES, PARTIALS

    text = (Path(__file__).parent.parent / "docs" / "modelica.md").read_text()
    for name in [*CLASSES, *PARTIALS]:
        assert f"`{name.removeprefix('Modelica.')}`" in text, name


def test_class_map_agrees_with_the_registry() -> None:
    """Every renamed name exists in the registry type under its new name and not under the MSL one."""
    from sra_aug.library import registry
    from sra_aug.netlist.modelica.classmap import CLASSES, ENUMERATIONS

    for msl, m in CLASSES.items():
        t = registry()[m.type]
        ports, params = {p.name for p in t.ports}, {p.name for p in t.parameters}
        for old, new in m.ports.items():
            assert new in ports and old not in ports, (msl, old, new)
        for old, new in m.params.items():
            assert new in params and old not in params, (msl, old, new)
        assert not set(m.flags) & params, msl  # a flag the type has is a parameter, passed on
        # a support is the type's own port exactly where the type has useSupport (it may move)
        assert m.support is None or (m.support in ports) == ("useSupport" in params), msl
        for name in m.vectors:  # an array's first element is a port or a parameter of the type
            assert m.element(name, 1) in ports | params, (msl, name)
        variables = {v.name for v in t.variables}
        for name, c in m.choices.items():  # MSL choices the type lacks, as start values
            assert name not in params and c.default in c.starts and set(c.starts) <= set(ENUMERATIONS[c.enumeration])
            assert all(set(starts) <= variables for starts in c.starts.values()), (msl, name)


def test_results_carry_the_msl_names_of_renamed_signals(tmp_path) -> None:
    """Translational.Examples.Sensors: the sensors' outputs are ``y`` in the registry and ``v``,
    ``s``, ``a``, ``f`` in the MSL; the result (and its CSV) has the MSL names as a Modelica tool
    writes them, beside the reference CSV's columns, and the export keeps them."""
    from typer.testing import CliRunner

    from sra_aug.cli import app
    from sra_aug.netlist.modelica.writer import modelica_source

    folder = DATA / "Mechanics.Translational.Examples.Sensors"
    netlist = load(folder / "Sensors.mo")
    assert netlist.aliases["speedSensor1.v"] == "speedSensor1.y" and netlist.aliases["force.f"] == "force.u"
    result = run(netlist)
    reference = (folder / "Sensors.csv").read_text().splitlines()[0].split(",")
    msl = ["speedSensor1.v", "positionSensor1.s", "accSensor1.a", "forceSensor.f", "force.f"]
    assert set(reference[1:] + msl) <= set(result.names)
    # the MSL docs: the measured velocity is the mass's, whichever flange the sensor sits on
    assert np.array_equal(result["speedSensor1.v"], result["mass.v"])
    assert np.array_equal(result["force.f"], result["sineForce.y"])  # the force follows its signal
    out = tmp_path / "sensors.csv"
    r = CliRunner().invoke(app, ["simulate", str(folder / "Sensors.mo"), "--vars", "mass.v,speedSensor1.v", "-o", str(out)])
    assert r.exit_code == 0, r.stderr
    assert out.read_text().splitlines()[0].split(",") == ["time", "mass.v", "speedSensor1.v"]
    exported = tmp_path / "Sensors.mo"
    exported.write_text(modelica_source(netlist))
    assert load(exported).aliases == netlist.aliases


def test_enumeration_literals_set_choice_parameters(tmp_path) -> None:
    """``controllerType=Modelica.Blocks.Types.SimpleController.PI`` and ``initType=...Init.
    SteadyState`` (Blocks.Examples.PID_Controller's LimPID) are the registry's choices."""
    source = tmp_path / "Pid.mo"
    source.write_text("model Pid\n  Modelica.Blocks.Continuous.LimPID PI(k=100, Ti=0.1, yMax=12,\n"
                      "    controllerType=Modelica.Blocks.Types.SimpleController.PI,\n"
                      "    initType=Modelica.Blocks.Types.Init.SteadyState);\n"
                      "  Modelica.Blocks.Sources.Constant s(k=1);\n  Modelica.Blocks.Sources.Constant m(k=0);\n"
                      "equation\n  connect(s.y, PI.u_s);\n  connect(m.y, PI.u_m);\nend Pid;\n")
    params = load(source).component("PI").params
    assert params["controllerType"] == "PI" and params["initType"] == "SteadyState" and params["k"] == 100.0


ALIASED = """\
sra: 1
model: aliased
components:
  - {name: V, type: electrical.ConstantVoltage, params: {V: 2}}
  - {name: R, type: electrical.Resistor, params: {R: 4}}
  - {name: G, type: electrical.Ground}
connections: [[V.p, R.p], [R.n, V.n, G.p]]
aliases: {ALIASES}
"""


@pytest.mark.parametrize("aliases, message", [
    ("{R.x: R.nope}", "has no variable 'nope'"),          # the signal must exist
    ("{R.R: V.v}", "a name of the model already"),        # a name the component has
    ("{V: R.i}", "a name of the model already"),          # a component's name
])
def test_a_bad_alias_is_a_located_error(aliases, message, tmp_path) -> None:
    text = ALIASED.replace("{ALIASES}", aliases)
    with pytest.raises(InputError) as err:
        run(loads(text, "yaml", str(tmp_path / "a.yaml")))
    assert message in err.value.message and err.value.pos.line == text.splitlines().index(f"aliases: {aliases}") + 1


def test_an_alias_names_the_signal_in_results(tmp_path) -> None:
    """A YAML netlist's alias is a second name of the signal: i = V/R under both names."""
    result = run(loads(ALIASED.replace("{ALIASES}", "{current: R.i}"), "yaml", str(tmp_path / "a.yaml")))
    assert np.allclose(result["current"], 0.5) and np.array_equal(result["current"], result["R.i"])
