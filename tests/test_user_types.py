"""User-defined component types: declared as data (YAML ``types:`` or a Modelica model that
extends an MSL partial), checked at load time, simulated against an independent reference.

The reference is a hand-written ODE of the same oscillator, integrated by scipy: a mass m on a
hardening spring f = c*s + c3*s^3 against a wall, m*s'' = -(c*s + c3*s^3), s(0) = 0.1, v(0) = 0.
"""

from __future__ import annotations

from pathlib import Path
from textwrap import dedent

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.netlist.io import dumps, load, loads, to_document
from sra_aug.netlist.resolve import resolve
from sra_aug.scenario import run

M, C, C3, S0, T_END = 2.0, 400.0, 1e5, 0.1, 1.0

YAML = f"""\
sra: 1
model: cubic
types:
  - name: CubicSpring
    extends: translational.PartialCompliant
    doc: "Hardening spring: f = c*s_rel + c3*s_rel^3"
    parameters: {{c: {{unit: N/m, default: 1}}, c3: {{unit: N/m3, default: 0}}}}
    equations: ["f = c*s_rel + c3*s_rel^3"]
components:
  - {{name: wall, type: translational.Fixed}}
  - {{name: k, type: CubicSpring, params: {{c: {C}, c3: {C3}}}}}
  - {{name: m, type: translational.Mass, params: {{m: {M}}}, init: {{s: {S0}, v: 0}}}}
connections:
  - [wall.flange, k.flange_a]
  - [k.flange_b, m.flange_a]
experiment: {{t_end: {T_END}, rtol: 1e-9, atol: 1e-12}}
"""

MODELICA = f"""\
package Cubic
  model CubicSpring "Hardening spring: f = c*s_rel + c3*s_rel^3"
    extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;
    import SI = Modelica.Units.SI;
    parameter SI.TranslationalSpringConstant c = 1 "linear stiffness";
    parameter Real c3(unit="N/m3") = 0 "cubic stiffness";
  equation
    f = c*s_rel + c3*s_rel^3;
  end CubicSpring;

  model Oscillator
    extends Modelica.Icons.Example;
    Modelica.Mechanics.Translational.Components.Fixed wall;
    CubicSpring k(c={C}, c3={C3});
    Modelica.Mechanics.Translational.Components.Mass m(m={M}, s(fixed=true, start={S0}), v(fixed=true));
  equation
    connect(wall.flange, k.flange_a);
    connect(k.flange_b, m.flange_a);
    annotation(experiment(StopTime={T_END}, Tolerance=1e-9));
  end Oscillator;
end Cubic;
"""


def _reference(t: np.ndarray) -> np.ndarray:
    sol = solve_ivp(lambda _, y: [y[1], -(C * y[0] + C3 * y[0] ** 3) / M], (0.0, T_END), [S0, 0.0],
                    t_eval=t, rtol=1e-11, atol=1e-13, method="DOP853")
    return sol.y[0]


def _check_against_reference(netlist) -> None:
    result = run(netlist, outputs=["m.s", "k.f"], interval=T_END / 2000, atol=1e-12)
    expected = _reference(result.time)
    span = float(np.ptp(expected))
    assert span > 0.19  # the oscillation swings through +-0.1 m
    assert np.max(np.abs(result["m.s"] - expected)) <= 1e-4 * span
    s = result["m.s"]
    assert np.allclose(result["k.f"], C * s + C3 * s**3, rtol=1e-9, atol=1e-9)  # the user law itself


def test_yaml_user_type_matches_the_scipy_reference() -> None:
    _check_against_reference(loads(YAML, "yaml", "cubic.yaml"))


def test_modelica_user_type_matches_the_scipy_reference(tmp_path: Path) -> None:
    source = tmp_path / "Cubic.mo"
    source.write_text(MODELICA)
    netlist = load(source)  # the only model not used by another: Cubic.Oscillator
    assert netlist.model == "Oscillator"
    rec = netlist.types[0]
    assert (rec.name, rec.extends) == ("CubicSpring", "translational.PartialCompliant")
    assert rec.parameters["c"].unit == "N/m" and rec.parameters["c3"].unit == "N/m3"
    _check_against_reference(netlist)


def test_user_type_survives_yaml_xml_yaml_and_its_counterpart_is_derived() -> None:
    first = loads(YAML, "yaml", "cubic.yaml")
    back = loads(dumps(loads(dumps(first, "xml"), "xml", "cubic.xml"), "yaml"), "yaml", "again.yaml")
    assert to_document(back) == to_document(first)
    via_ssd = loads(dumps(first, "ssd"), "ssd", "cubic.ssd")
    assert to_document(via_ssd)["types"] == to_document(first)["types"]
    derived = registry()["faults.CubicSpring"]
    names = {p.name for p in derived.parameters}
    assert {"c_function", "c_intensity", "c3_function", "c3_intensity"} <= names
    assert derived.extends == ("CubicSpring",)


def test_library_show_for_a_model(tmp_path: Path) -> None:
    model = tmp_path / "cubic.yaml"
    model.write_text(YAML)
    shown = CliRunner().invoke(app, ["library", "show", "CubicSpring", "--in", str(model)])
    assert shown.exit_code == 0, shown.stderr
    assert "| `c3` | N/m3 |" in shown.stdout and "-c*s_rel - c3*s_rel^3 + f" in shown.stdout


def test_a_user_type_belongs_to_its_model() -> None:
    loads(YAML, "yaml", "cubic.yaml")
    other = loads("sra: 1\nmodel: other\ncomponents:\n  - {name: k, type: CubicSpring}\n", "yaml", "other.yaml")
    with pytest.raises(InputError, match="a type of another model") as err:
        resolve(other)
    assert (err.value.pos.line, err.value.pos.col) == (4, 21)


BAD = {
    "unknown partial": ("extends: translational.PartialSpring", "unknown partial 'translational.PartialSpring'", 5),
    "unit mismatch": ('equations: ["f = c*s_rel^2"]', "unit mismatch in the two sides", 8),
    "unbalanced": ('equations: ["f = c*s_rel", "s_rel = 0"]', "is not balanced: 5 equations", 8),
    "unknown name": ('equations: ["f = k*s_rel"]', "unknown name 'k'", 8),
    "bad unit": ("parameters: {c: {unit: N/mx}}", "parameter 'c'", 7),
    "syntax": ('equations: ["f = c*(s_rel"]', "expected ')'", 8),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_user_type_is_located(case: str) -> None:
    line, fragment, lineno = BAD[case]
    text = dedent(f"""\
        sra: 1
        model: m
        types:
          - name: S
            {line if line.startswith("extends") else "extends: translational.PartialCompliant"}
            doc: a spring
            {line if line.startswith("parameters") else "parameters: {c: {unit: N/m, default: 1}}"}
            {line if line.startswith("equations") else 'equations: ["f = c*s_rel"]'}
        """)
    with pytest.raises(InputError, match=fragment.replace("(", r"\(").replace(")", r"\)")) as err:
        loads(text, "yaml", "m.yaml")
    assert err.value.pos.line == lineno


def test_user_two_pin_gets_the_component_faults_of_its_partial_and_they_act() -> None:
    """A user OnePort (a resistor law written as data) is open-able: at open_active = 1 no current."""
    text = dedent("""\
        sra: 1
        model: divider
        types:
          - name: MyResistor
            extends: electrical.OnePort
            parameters: {R: {unit: Ohm, default: 1}}
            equations: ["v = R*i"]
        components:
          - {name: V, type: electrical.ConstantVoltage, params: {V: 10}}
          - {name: R1, type: faults.MyResistor, params: {R: 100}}
          - {name: G, type: electrical.Ground}
        connections:
          - [V.p, R1.p]
          - [V.n, R1.n, G.p]
        experiment: {t_end: 0.1}
        """)
    netlist = loads(text, "yaml", "divider.yaml")
    kinds = {p.name for p in registry()["faults.MyResistor"].parameters}
    assert {"open_active", "short_active", "R_intensity"} <= kinds
    nominal = run(netlist, outputs=["R1.i"])
    opened = run(netlist, {"R1.open_active": 1.0}, outputs=["R1.i"])
    # opened, only the 1 nS insulation conductance of the open fault conducts: 10 V * 1 nS
    assert np.allclose(nominal["R1.i"], 0.1) and np.allclose(opened["R1.i"], 1e-8, rtol=1e-6, atol=0.0)


def test_modelica_block_with_a_state_and_a_fixed_start(tmp_path: Path) -> None:
    """A SISO block with its own state x: der(x) = u - x/T, y = 2*x; x(fixed=true, start=3), u = 0."""
    source = tmp_path / "L.mo"
    source.write_text(dedent("""\
        package L
          block Leaky "leaky integrator"
            extends Modelica.Blocks.Interfaces.SISO;
            parameter Modelica.Units.SI.Time T = 0.5;
            Real x(start=1);
          equation
            der(x) = u - x/T;
            y = 2*x;
          end Leaky;
          model M
            Modelica.Blocks.Sources.Constant zero(k=0);
            Leaky leaky(T=0.25, x(fixed=true, start=3));
          equation
            connect(zero.y, leaky.u);
            annotation(experiment(StopTime=1, Tolerance=1e-9));
          end M;
        end L;
        """))
    netlist = load(source)
    assert netlist.types[0].variables["x"].start == 1.0 and netlist.component("leaky").init == {"x": 3.0}
    result = run(netlist, outputs=["leaky.y"], interval=1e-3, atol=1e-12)
    assert np.max(np.abs(result["leaky.y"] - 6.0 * np.exp(-result.time / 0.25))) <= 1e-4 * 6.0


@pytest.mark.parametrize("text, expected", [
    ("y = if u > 1 then 2 elseif u < -1 then -2 else u", "if u - 1 > 0 then 2 else if -u - 1 > 0 then -2 else u"),
    ("y = -x^2 + max(a, b)*sin(time)", "sin(time)*max(a, b) - x^2"),  # -x^2 is -(x^2)
    ("y = not (a > 0 and b >= 1) or c <= 2", None),
])
def test_equation_language(text: str, expected: str | None) -> None:
    from sra_aug import expr as ex
    from sra_aug.library import equation_text as et

    lhs, rhs = et.parse_equation(text)
    built = ex.to_str(et.build(rhs, ex.sym))
    assert et.build(lhs, ex.sym) == ex.sym("y")
    if expected is not None:
        assert built == expected


@pytest.mark.parametrize("text, offset, fragment", [
    ("y = x +", 7, "ends too early"), ("y = exec(x)", 4, "unknown function 'exec'"),
    ("y = x == 1", 6, "no margin"), ("y = x; z", 5, "unexpected character"), ("y = " + "(" * 70 + "x", 64, "nested deeper"),
])
def test_equation_language_errors(text: str, offset: int, fragment: str) -> None:
    from sra_aug.library import equation_text as et

    with pytest.raises(et.EquationError, match=fragment) as err:
        et.parse_equation(text)
    assert err.value.offset == offset
