"""Modelica export: the written source parses with pymoca (the project's Modelica parser) and has
the structure of the netlist: one instance per component of the right class, one connect per
port joined to a node, the parameter values, start values and fault values, the experiment.

The round trip (export, import with the Modelica reader, simulate) is exact for the nominal
electrical examples; the other examples need models the reader does not import yet (see the
expected failure at the end).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pymoca import ast
from pymoca.parser import parse
from typer.testing import CliRunner

from sra_aug import expr as ex
from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.netlist.fault_values import edit_faults
from sra_aug.netlist.io import load
from sra_aug.netlist.modelica.msl_map import msl_class
from sra_aug.netlist.modelica.writer import _generate, expression, modelica_source
from sra_aug.netlist.resolve import resolve
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from test_modelica_export_vehicle import _first_of_each_kind_acting

EXAMPLES = Path(__file__).parent.parent / "examples" / "models"
SMALL = ["rc_lowpass", "circuit_fig2", "oscillators_fig1", "drivetrain_brake"]


def _model_class(tree, name: str):
    if name in tree.classes:
        return tree.classes[name]
    return tree.classes[f"{name}_package"].classes[name]


def _mods(symbol) -> dict:
    out = {}
    for arg in symbol.class_modification.arguments if symbol.class_modification else ():
        mod = arg.value.modifications[0]
        out[arg.value.component.name] = mod.value if hasattr(mod, "value") else mod
    return out


def _check_structure(netlist) -> None:
    src = modelica_source(netlist)
    tree = parse(src)
    model = _model_class(tree, netlist.model)
    resolved = resolve(netlist)
    assert set(model.symbols) == set(resolved.components)
    for name, comp in resolved.components.items():
        msl = msl_class(comp.type, dict(comp.structural))
        expected = msl.path if msl is not None else comp.type.name.replace(".", "_")
        assert str(model.symbols[name].type).startswith(expected), (name, model.symbols[name].type)
    connects = [e for e in model.equations if isinstance(e, ast.ConnectClause)]
    assert len(connects) == sum(len(node) - 1 for node in resolved.nodes)
    if netlist.model + "_package" in tree.classes:  # every generated class is declared in the package
        declared = set(tree.classes[netlist.model + "_package"].classes)
        used = {str(s.type) for s in model.symbols.values() if not str(s.type).startswith("Modelica")}
        assert used <= declared


@pytest.mark.parametrize("name", SMALL)
def test_examples_and_their_augmented_forms_parse_with_their_structure(name):
    nominal = load(EXAMPLES / f"{name}.yaml")
    _check_structure(nominal)
    _check_structure(augment(nominal, Selection()).netlist)


def test_values_start_values_and_experiment_are_written():
    tree = parse(modelica_source(load(EXAMPLES / "rc_lowpass.yaml")))
    model = tree.classes["rc_lowpass"]
    assert str(model.symbols["R1"].type) == "Modelica.Electrical.Analog.Basic.Resistor"
    assert _mods(model.symbols["R1"])["R"] == 1000.0
    assert _mods(model.symbols["V1"]) == {"V": 10.0, "offset": 0.0, "startTime": 0.1}  # MSL names
    c1 = _mods(model.symbols["C1"])
    assert c1["C"] == pytest.approx(1e-4)
    start = {a.value.component.name: a.value.modifications[0].value for a in c1["v"].arguments}
    assert start == {"start": 0, "fixed": True}
    exp = model.annotation.arguments[0].value.modifications[0].arguments
    assert {a.value.component.name: a.value.modifications[0].value for a in exp}["StopTime"] == 1.0


def test_solver_settings_without_a_modelica_place_go_into_the_vendor_annotation(tmp_path):
    """solver, atol, max_step and init: steady are not experiment(...) settings: they travel in
    __sra(...) of the model and come back, with the recorded outputs."""
    model = load(EXAMPLES / "rc_lowpass.yaml")
    settings = {"solver": "LSODA", "atol": 1e-6, "max_step": 0.01, "init": "steady"}
    model = model.model_copy(update={"experiment": model.experiment.model_copy(update=settings)})
    path = tmp_path / "rc.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    assert {k: getattr(back.experiment, k) for k in settings} == settings and back.outputs == model.outputs


def test_fault_values_become_parameters_of_their_carriers():
    aug = augment(load(EXAMPLES / "rc_lowpass.yaml"),
                  Selection(classes=("component", "connector"), kinds=("parametric", "open"))).netlist
    aug = edit_faults(aug, {"R1.R.intensity": 0.25, "R1.R.function": "exponential"})
    tree = parse(modelica_source(aug))
    pkg = tree.classes["rc_lowpass_package"]
    model = pkg.classes["rc_lowpass"]
    assert _mods(model.symbols["R1"])["R_intensity"] == 0.25
    resistor = pkg.classes[str(model.symbols["R1"].type)]
    assert {"R_intensity", "R_scale", "R_c0", "R_n"} <= set(resistor.symbols)
    assert "R_d0" not in resistor.symbols  # a coefficient of another function: no equation uses it
    # the structural choice is named in the description and equation (2) is in the law
    src = modelica_source(aug)
    assert "R_function=exponential" in resistor.comment
    assert any(line.startswith("    0 = ") and "exp(" in line and "R_intensity" in line and "i_law" in line
               for line in src.splitlines())
    # and, for the reader, as an equation of its own: R_faulty = p0*exp(c0*(scale*intensity)^n)
    assert "R_faulty" in resistor.symbols and "equation (2)" in resistor.symbols["R_faulty"].comment
    faulty = next(line for line in src.splitlines() if line.startswith("    R_faulty = "))
    assert faulty.startswith("    R_faulty = exp(") and faulty.endswith(")*R;")
    opened = next(f for f in aug.faults if f.kind == "open" and f.fault_class == "connector")
    assert "active" in " ".join(_mods(model.symbols[opened.element]))


def test_every_library_type_and_counterpart_generates_a_valid_model():
    """Every type but the cars (seconds each for pymoca to parse; the study's car and its
    counterpart are parsed in tests/test_modelica_export_vehicle.py)."""
    reg = registry()
    cars = ("CompactCar", "SUV", "StationWagon")
    names = [n for n in reg.names() if not n.removeprefix("faults.").removeprefix("driving.") in cars]
    classes = []
    for i, name in enumerate(names):
        t = reg[name]
        structural = {p.name: p.default for p in t.parameters if p.structural}
        classes.append(_generate(t, structural, f"T{i}").text)
    src = "package Everything\n" + "".join(classes).replace("HydraulicPort", "Hyd") + \
        "  connector Hyd\n    Real p;\n    flow Real q;\n  end Hyd;\nend Everything;\n"
    tree = parse(src)
    assert len(tree.classes["Everything"].classes) == len(names) + 1


@pytest.mark.parametrize("domain,rel", [("translational", "s_rel"), ("rotational", "phi_rel")])
def test_a_mechanical_fault_element_extends_the_compliant_partial_and_fixes_its_start(domain, rel):
    """The element's relative position starts undeflected: a given start, written as a modification
    of the MSL partial it extends (MSL declares it with start = 0, not fixed)."""
    t = registry()[f"faults.{domain}.Backlash"]
    text = _generate(t, {p.name: p.default for p in t.parameters if p.structural}, "B").text
    partial = f"Modelica.Mechanics.{domain.capitalize()}.Interfaces.PartialCompliantWithRelativeStates"
    assert f"extends {partial}({rel}(start=0, fixed=true));" in text
    assert f"Real {rel}" not in text  # declared by the partial
    parse(f"package P\n{text}end P;\n")


def test_expressions_are_valid_modelica_with_the_right_grouping():
    a, b, c = ex.sym("a"), ex.sym("b"), ex.sym("c")
    assert expression(a * (-b)) in ("-a*b", "-b*a")
    assert expression(a ** (-2.0)) == "a^(-2)"
    assert expression((a + b) * c) in ("(a + b)*c", "(b + a)*c", "c*(a + b)", "c*(b + a)")
    assert expression((a * b) ** c) in ("(a*b)^c", "(b*a)^c")
    branch = expression(ex.ifelse(ex.rel(">=", a, b), 1.0, c) * 2.0)  # terms keep the session's order
    assert branch.startswith("2*(if (") and branch.endswith(" >= 0) then 1 else c)")
    for e in (a * (-b), a ** (-2.0), (a + b) * c / (a - c), -(a ** b), ex.sin(a - 1.0) * -3.0):
        parse(f"model M\n  Real a, b, c, x;\nequation\n  x = {expression(e)};\nend M;\n")


def test_cli_convert_writes_modelica(tmp_path):
    out = tmp_path / "rc.mo"
    r = CliRunner().invoke(app, ["convert", str(EXAMPLES / "rc_lowpass.yaml"), "-o", str(out)])
    assert r.exit_code == 0, r.stderr
    assert "rc_lowpass" in parse(out.read_text()).classes


def test_a_model_name_that_is_no_modelica_identifier_is_refused_and_nothing_written(tmp_path):
    src = tmp_path / "m.yaml"
    src.write_text((EXAMPLES / "rc_lowpass.yaml").read_text().replace("model: rc_lowpass", "model: rc-lowpass"))
    out = tmp_path / "m.mo"
    r = CliRunner().invoke(app, ["convert", str(src), "-o", str(out)])
    assert r.exit_code == 2 and "no Modelica identifier" in r.stderr and not out.exists()
    assert "Traceback" not in r.stderr


SUBSYS = Path(__file__).parent / "data" / "subsys" / "top.yaml"


def test_subsystems_become_classes_with_their_exposed_connectors_and_overrides():
    pkg = parse(modelica_source(load(SUBSYS))).classes["divided_supply_package"]
    # one class per file and set of exposed ports (f1 exposes inp and mid, f2 only inp)
    assert set(pkg.classes) == {"divided_supply", "divider", "divider_2", "leg"}
    top, divider, leg = pkg.classes["divided_supply"], pkg.classes["divider"], pkg.classes["leg"]
    assert {str(top.symbols["f1"].type), str(top.symbols["f2"].type)} == {"divider", "divider_2"}
    # the values of a subsystem's class are its parameters: the file's own override is the
    # default (divider sets low.R.R = 2 kOhm), f1's override (1 kOhm) a modifier, SI
    assert _mods(divider.symbols["low_R_R"])["value"] == 2000.0 and _mods(leg.symbols["R_R"])["value"] == 5000.0
    assert _mods(top.symbols["f1"]) == {"low_R_R": 1000.0} and not _mods(top.symbols["f2"])
    assert {"R1_R", "low_R_R", "R1", "low", "inp", "mid"} <= set(divider.symbols)
    assert str(divider.symbols["inp"].type) == "Modelica.Electrical.Analog.Interfaces.Pin"
    connects = [e for e in divider.equations if isinstance(e, ast.ConnectClause)]
    assert len(connects) == 3  # two exposed ports and the connection to the leg
    assert str(leg.symbols["R"].type) == "Modelica.Electrical.Analog.Basic.Resistor"


def test_round_trip_of_nested_subsystems_is_exact(tmp_path):
    assert _same_results(load(SUBSYS), tmp_path) <= 1e-9


def test_components_of_an_expanded_subsystem_keep_their_names_quoted():
    aug = augment(load(SUBSYS), Selection(classes=("component",), kinds=("parametric",), include=("f*",))).netlist
    model = parse(modelica_source(aug)).classes["divided_supply_package"].classes["divided_supply"]
    assert {"'f1.R1'", "'f1.low.R'", "'f2.low.G'"} <= set(model.symbols)
    assert _mods(model.symbols["'f1.low.R'"])["R"] == 1000.0


# round trip: export -> import (the reader of branch modelica-import) -> simulate -------------------
def _same_results(model, tmp_path, **settings) -> float:
    """The largest difference, relative to the signal's range, between simulating ``model`` and
    simulating its export imported back (the output grids must be the same)."""
    from sra_aug.scenario import run

    path = tmp_path / f"{model.model}.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    a, b = run(model, {}, **settings), run(back, {}, **settings)
    np.testing.assert_array_equal(a.time, b.time)  # the same grid, event instants included
    return max(float(np.max(np.abs(np.asarray(a[s]) - np.asarray(b[s]))) / max(float(np.ptp(a[s])), 1e-12))
               for s in a.names)


@pytest.mark.parametrize("name", ["rc_lowpass", "circuit_fig2"])
def test_round_trip_of_the_nominal_examples_is_exact(name, tmp_path):
    assert _same_results(load(EXAMPLES / f"{name}.yaml"), tmp_path) <= 1e-9


MSL = Path(__file__).parent / "data" / "msl"


@pytest.mark.parametrize("example", ["Mechanics.Rotational.Examples.First/First.mo",
                                     "Mechanics.Translational.Examples.Damper/Damper.mo",
                                     "Mechanics.Translational.Examples.SignConvention/SignConvention.mo",
                                     "mechanics/Rotational.Friction.mo"])
def test_round_trip_of_imported_msl_examples_is_exact(example, tmp_path):
    """An original MSL example, imported, exported by sra and imported again, simulates the same
    and keeps its MSL signal names (Friction: ``torque.tau``, the model's outputs ``tMotor`` ...,
    written as ``output Real tMotor = torque.tau``; its tables ``mu_pos=[0, 0.5]``)."""
    model = load(MSL / example)
    assert _same_results(model, tmp_path) <= 1e-9
    assert load(tmp_path / f"{model.model}.mo").aliases == model.aliases


def test_round_trip_of_a_user_type_is_exact(tmp_path):
    from test_user_types import YAML

    from sra_aug.netlist.io import loads

    model = loads(YAML, "yaml", str(tmp_path / "cubic.yaml"))
    src = modelica_source(model)
    assert "extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;" in src
    assert _same_results(model, tmp_path, atol=1e-12) <= 1e-9  # atol has no place in the experiment annotation


#: Fault classes of each example in the full round trip. The mechanical examples' connector
#: faults (one element per kind at every port: a minute or more of stiff simulation each) are
#: round-tripped at the ports of one component below (CONNECTOR_SITES), active and inactive.
CLASSES = {"rc_lowpass": ("component", "connector", "bridge"), "circuit_fig2": ("component", "connector", "bridge"),
           "oscillators_fig1": ("component", "bridge", "signal"), "drivetrain_brake": ("component", "bridge", "signal")}


def _with_faults(name: str, classes: tuple[str, ...] | None = None):
    """The augmented example (with its CLASSES, or ``classes``) with a fault of every kind acting:
    the first fault of each kind active (a switched one) or at intensity 0.5 (a graded one), the
    others as they stand; a noise fault gets a seed (its samples are drawn when the faults are carried)."""
    aug = augment(load(EXAMPLES / f"{name}.yaml"), Selection(classes=classes or CLASSES[name])).netlist
    model, first = _first_of_each_kind_acting(aug)
    return model, len(first)


def _as_written(model):
    """The augmented model as it stands, every fault element in place (no neutral elision):
    the model its export holds, and the runtime values of its faults."""
    from sra_aug.netlist.fault_values import carry_faults
    from sra_aug.netlist.resolve import resolve_experiment

    carried, runtime = carry_faults(model, resolve_experiment(model))
    return carried.model_copy(update={"faults": []}), runtime


@pytest.mark.parametrize("name", SMALL)
def test_round_trip_of_the_augmented_examples_with_faults_acting_is_exact(name, tmp_path):
    """Exported with its faults acting and imported back, an augmented example simulates to the
    same grid and values as the augmented model: the generated classes map back onto their
    library types (no counterpart is derived again), start values, tables and outputs kept."""
    from sra_aug.scenario import run

    model, kinds = _with_faults(name)
    assert kinds >= 3
    path = tmp_path / f"{name}.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    assert "__sra(typeName=" in path.read_text() and back.outputs == model.outputs
    assert {c.type for c in back.components} == {c.type for c in _as_written(model)[0].components}
    a, b = run(*_as_written(model)), run(back, {})
    np.testing.assert_array_equal(a.time, b.time)
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


def test_round_trip_of_the_drivetrain_with_all_four_fault_classes_acting_is_exact(tmp_path):
    """Component, connector, bridge and signal faults on the drivetrain, the first of each kind
    acting and every element kept in place: a loop of 44 unknowns whose first tearing divides by
    the neutral coupling's intensity*scale (0), solved by its strict tearing (test_sim_strict_tearing).
    Exported and imported back, it simulates to the same grid and values (the first 0.05 s: the
    brake pressed from the start by the stuck pedal signal, the backlash's first contact; the
    stick-slip that follows costs minutes)."""
    from sra_aug.scenario import run

    model, kinds = _with_faults("drivetrain_brake", ("component", "connector", "bridge", "signal"))
    assert kinds >= 12 and {f.fault_class for f in model.faults} >= {"component", "connector", "bridge", "signal"}
    path = tmp_path / "drivetrain_brake.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    a, b = run(*_as_written(model), t_end=0.05), run(back, {}, t_end=0.05)
    np.testing.assert_array_equal(a.time, b.time)
    assert [e[1] for e in a.events] == [e[1] for e in b.events] and len(a.events) >= 2
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


@pytest.mark.parametrize("name", ["rc_lowpass", "circuit_fig2"])
def test_an_imported_augmented_example_sweeps_like_the_original(name, tmp_path):
    """A sweep point of the original (a fault's intensity, a nominal parameter) and the same
    point of its import, where the fault's values are parameters of its carrier."""
    from sra_aug.scenario import run

    model, _ = _with_faults(name)
    path = tmp_path / f"{name}.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    fault = next(f for f in model.faults if f.kind == "parametric")
    carrier = next(c for c in model.components if c.name == fault.element)
    nominal = next(p.name for p in registry()[carrier.type].parameters if p.name != fault.parameter
                   and p.kind == "real" and not p.structural and p.default)
    _, runtime = _as_written(edit_faults(model, {f"{fault.name}.intensity": 0.8}))
    moved = {k: v for k, v in runtime.items() if k.startswith(f"{fault.element}.{fault.parameter}_")}
    assert moved[f"{fault.element}.{fault.parameter}_intensity"] == 0.8
    value = 1.5 * registry()[carrier.type].parameter(nominal).default
    carried, runtime = _as_written(edit_faults(model, {f"{fault.name}.intensity": 0.8}))
    a = run(carried, {**runtime, f"{carrier.name}.{nominal}": value})
    b = run(back, {**moved, f"{carrier.name}.{nominal}": value})
    np.testing.assert_array_equal(a.time, b.time)
    assert set(a.names) <= set(b.names)
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


def test_round_trip_of_the_counterpart_of_a_user_type_is_exact(tmp_path):
    """A user type's counterpart (faults.CubicSpring) is marked with the class of its user type,
    which the reader reads first: the import declares CubicSpring and simulates the same."""
    from test_user_types import YAML

    from sra_aug.netlist.io import loads
    from sra_aug.scenario import run

    model = loads(YAML, "yaml", str(tmp_path / "cubic.yaml"))
    aug = augment(model, Selection(classes=("component",), kinds=("parametric",))).netlist
    aug = edit_faults(aug, {f"{f.name}.intensity": 0.5 for f in aug.faults})
    path = tmp_path / "cubic_aug.mo"
    path.write_text(modelica_source(aug))
    back = load(path)
    assert [t.name for t in back.types] == ["CubicSpring"] and "faults.CubicSpring" in {c.type for c in back.components}
    a, b = run(*_as_written(aug), atol=1e-12), run(back, {}, atol=1e-12)
    np.testing.assert_array_equal(a.time, b.time)
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


def test_round_trip_of_faults_acting_inside_subsystems_is_exact(tmp_path):
    """Faults inside subsystems expand them; their components keep their path names as quoted
    identifiers ('f1.low.R'), which the reader takes back as the names f1.low.R."""
    from sra_aug.scenario import run

    aug = augment(load(SUBSYS), Selection(classes=("component", "connector"), include=("f*",))).netlist
    first = {}
    for f in aug.faults:
        first.setdefault(f.kind, f)
    model = edit_faults(aug, {(f"{f.name}.active" if f.active is not None else f"{f.name}.intensity"):
                              True if f.active is not None else 0.5 for f in first.values()})
    path = tmp_path / "divided_supply.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    assert {"f1.R1", "f1.low.R", "f2.low.G"} <= {c.name for c in back.components}
    a, b = run(*_as_written(model)), run(back, {})
    np.testing.assert_array_equal(a.time, b.time)
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


def test_a_generated_class_changed_after_writing_is_a_located_error(tmp_path):
    """The digest of the __sra mark: an edited equation of a generated class is never replaced
    silently by the library type's law; the error points at the mark, exit 2, nothing written."""
    aug = augment(load(EXAMPLES / "rc_lowpass.yaml"), Selection(classes=("component",), kinds=("parametric",))).netlist
    src = modelica_source(aug)
    law = next(line for line in src.splitlines() if line.startswith("    0 = ") and "R_intensity" in line)
    path = tmp_path / "edited.mo"
    path.write_text(src.replace(law, law.replace("R_intensity", "2*R_intensity"), 1))
    line = next(i for i, s in enumerate(path.read_text().splitlines(), 1)
                if "__sra(typeName=\"faults.electrical.Resistor\"" in s)
    out = tmp_path / "out.yaml"
    r = CliRunner().invoke(app, ["convert", str(path), "-o", str(out)])
    assert r.exit_code == 2 and f"edited.mo:{line}:" in r.stderr and "was changed after sra wrote it" in r.stderr
    assert "Traceback" not in r.stderr and not out.exists()


#: The connector faults of the mechanical examples at the ports of one component (every kind of
#: the domain: backlash, breakage, loose coupling, sticking), small enough to simulate quickly.
CONNECTOR_SITES = {"oscillators_fig1": "spring", "drivetrain_brake": "brake"}


def _connector_faults(name: str, acting: bool):
    """The example augmented with the connector faults at CONNECTOR_SITES[name]'s ports, the first
    of each kind acting (as in _with_faults) or all of them inactive, kept in place."""
    aug = augment(load(EXAMPLES / f"{name}.yaml"),
                  Selection(classes=("connector",), include=(CONNECTOR_SITES[name],))).netlist
    assert {f.kind for f in aug.faults} == {"backlash", "breakage", "loose_coupling", "sticking"}
    if not acting:
        return aug
    first = {}
    for f in aug.faults:
        first.setdefault(f.kind, f)
    return edit_faults(aug, {(f"{f.name}.active" if f.active is not None else f"{f.name}.intensity"):
                             True if f.active is not None else 0.5 for f in first.values()})


def test_inactive_connector_faults_kept_in_place_simulate_the_nominal_drivetrain():
    """Every connector fault element at the hub's flanges kept in place and inactive (as an export
    holds them; before the fix the zero-friction sticking divided by its zero force and the
    inactive backlash's two play relations crossed at every zero passage): the vehicle brakes as
    by hand, 2240 N.m / 0.3 m / (1200 + 1/0.3^2) kg = 6.16 m/s2 from 100 km/h at t = 1 s (run
    to 3 s)."""
    from sra_aug.scenario import run

    aug = augment(load(EXAMPLES / "drivetrain_brake.yaml"), Selection(classes=("connector",), include=("hub",))).netlist
    assert {f.kind for f in aug.faults} == {"backlash", "breakage", "loose_coupling", "sticking"}
    carried, runtime = _as_written(aug)
    short = carried.model_copy(update={"experiment": carried.experiment.model_copy(update={"t_end": 3.0})})
    kept = run(short, runtime)
    v0, a = 100 / 3.6, 2240 / 0.3 / (1200 + 1 / 0.3 ** 2)
    for t in (0.5, 2.0, 3.0):
        assert np.interp(t, kept.time, kept["vehicle.v"]) == pytest.approx(v0 - a * max(t - 1, 0), rel=1e-3)


def test_inactive_connector_faults_kept_in_place_simulate_the_nominal_oscillator():
    """The spring's connector fault elements kept in place and inactive: the mass oscillates as
    in the nominal model (the intact connection's stiffness 1e8 N/m against the spring's 1000)."""
    from sra_aug.scenario import run

    nominal = run(load(EXAMPLES / "oscillators_fig1.yaml"), {})
    kept = run(*_as_written(_connector_faults("oscillators_fig1", acting=False)))
    s = np.interp(nominal.time, kept.time, kept["mass.s"])
    assert np.max(np.abs(s - nominal["mass.s"])) <= 1e-3 * np.ptp(nominal["mass.s"])


@pytest.mark.parametrize("name", sorted(CONNECTOR_SITES))
@pytest.mark.parametrize("acting", [True, False])
def test_round_trip_of_the_connector_faults_of_the_mechanical_examples_is_exact(name, acting, tmp_path):
    """Exported with its connector faults (active, or inactive but kept switchable) and imported
    back, a mechanical example simulates to the same grid and values."""
    from sra_aug.scenario import run

    model = _connector_faults(name, acting)
    path = tmp_path / f"{name}.mo"
    path.write_text(modelica_source(model))
    back = load(path)
    a, b = run(*_as_written(model)), run(back, {})
    np.testing.assert_array_equal(a.time, b.time)
    for s in a.names:
        assert np.max(np.abs(a[s] - b[s])) <= 1e-9 * max(float(np.ptp(a[s])), 1e-12), s


def test_a_guess_is_written_as_a_start_value_that_is_not_fixed(tmp_path):
    """The drivetrain with the hub's speed as a guess (the rolling constraint fixes it from the
    vehicle's): exported as ``w(start=...)`` without ``fixed``, read back as a guess, the same
    result; and with the wheel radius 1.5x (which would make a fixed hub speed contradict the
    vehicle's: over-specified), the run starts at the vehicle's fixed speed."""
    from sra_aug.netlist.io import loads
    from sra_aug.scenario import run

    text = (EXAMPLES / "drivetrain_brake.yaml").read_text()
    assert "init: {w: 92.5925925925926}" in text
    model = loads(text.replace("init: {w: 92.5925925925926}", "guess: {w: 92.5925925925926}"), "yaml",
                  str(tmp_path / "drivetrain_brake.yaml"))
    src = modelica_source(model)
    assert "hub(J=1, w(start=92.5925925925926))" in src
    path = tmp_path / "drivetrain_brake.mo"
    path.write_text(src)
    back = load(path)
    assert next(c for c in back.components if c.name == "hub").guess == {"w": 92.5925925925926}
    assert _same_results(model, tmp_path) <= 1e-9
    wider = run(back, {"wheel.radius": 0.45})
    assert wider["vehicle.v"][0] == pytest.approx(100 / 3.6, rel=1e-12)
