"""Bad Modelica inputs through the CLI: a located error FILE.mo:LINE:COL, exit 2, nothing written.

Every case is a small model (the line of the offending text is marked ``// <-``); the original
MSL source of Thermal.HeatTransfer.Examples.TwoMasses, which uses a class the library lacks, is
one more case.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app

runner = CliRunner()
ROT = "Modelica.Mechanics.Rotational"

CASES = {
    "syntax error": ("model M\n  Real x\nend M;  // <-\n", "syntax error: missing ';'"),
    "unknown class": ("model M\n  Rotational.Components.Inertia j;  // <-\nend M;\n", "unsupported: unknown class"),
    "unknown MSL class": (f"model M\n  {ROT}.Components.Nope j;  // <-\nend M;\n",
                          "unsupported: class Modelica.Mechanics.Rotational.Components.Nope"),
    "MSL class sra lacks": (f"model M\n  {ROT}.Components.LossyGear c;  // <-\nend M;\n",
                            "unsupported: class Modelica.Mechanics.Rotational.Components.LossyGear"),
    "algorithm section": ("model M  // <-\n  Real x;\nalgorithm\n  x := 1;\nend M;\n", "unsupported: algorithm"),
    "when clause": (f"model M\n  {ROT}.Components.Inertia j;\nequation\n  when time > 1 then  // <-\n"
                    "  end when;\nend M;\n", "unsupported: when clause"),
    "for loop": (f"model M\n  {ROT}.Components.Inertia j;\nequation\n  for i in 1:2 loop  // <-\n"
                 "  end for;\nend M;\n", "unsupported: for loop"),
    "array of components": (f"model M\n  {ROT}.Components.Inertia j[3];  // <-\nend M;\n",
                            "unsupported: array declaration"),
    "function": ("model M\n  function f  // <-\n    input Real u;\n    output Real y;\n  algorithm\n    y := u;\n"
                 "  end f;\nend M;\n", "unsupported"),
    "replaceable": (f"model M\n  replaceable {ROT}.Components.Inertia j;  // <-\nend M;\n", "unsupported: replaceable"),
    "redeclare": (f"model M\n  {ROT}.Components.Inertia j(redeclare Real J);  // <-\nend M;\n", "unsupported"),
    "wrong modifier name": (f"model M\n  {ROT}.Components.Inertia j(Jx=1);  // <-\nend M;\n",
                            "unknown modifier 'Jx'"),
    "unit mismatch in a modifier": (f"model M\n  parameter Modelica.Units.SI.Length L = 1;\n"
                                    f"  {ROT}.Components.Inertia j(J=L);  // <-\nend M;\n", "unit mismatch"),
    "unit mismatch in a parameter": ("model M\n  import SI = Modelica.Units.SI;\n  parameter SI.Length a = 1;\n"
                                     "  parameter SI.Mass b = 2;\n  parameter SI.Length c = a + b;  // <-\n"
                                     f"  {ROT}.Components.Inertia j(J=1);\nend M;\n", "unit mismatch"),
    "unknown parameter in an expression": (f"model M\n  {ROT}.Components.Inertia j(J=Jx);  // <-\nend M;\n",
                                           "unsupported: reference to 'Jx'"),
    "equation in a model": (f"model M\n  {ROT}.Components.Inertia j;\nequation\n  j.w = 1;  // <-\nend M;\n",
                            "unsupported: equation other than connect"),
    "unknown connector": (f"model M\n  {ROT}.Components.Inertia j;\n  {ROT}.Components.Fixed f;\nequation\n"
                          "  connect(j.flange_c, f.flange);  // <-\nend M;\n", "no connector 'flange_c'"),
    "gear support on a moving flange": (
        f"model M\n  {ROT}.Components.IdealGear g(useSupport=true);\n  {ROT}.Components.Inertia j;\n"
        f"  {ROT}.Components.Inertia h;\n  {ROT}.Components.Inertia s;\nequation\n"
        "  connect(j.flange_b, g.flange_a);\n  connect(g.flange_b, h.flange_a);\n"
        "  connect(g.support, s.flange_a);  // <-\nend M;\n",
        "unsupported: support connector"),
    "parameter outside the bound its modifier sets": (
        "model M\n  Modelica.Electrical.Analog.Examples.Utilities.NonlinearResistor nr(Ga(min=-1) = -2);  // <-\n"
        "end M;\n", "parameter 'Ga' = -2 violates its min=-1"),
    "heat port": (f"model M\n  {ROT}.Components.Damper d(useHeatPort=true);  // <-\nend M;\n",
                  "unsupported: useHeatPort=true"),
    "wrong argument of a table function": (
        "model M\n  Modelica.Mechanics.Translational.Components.SupportFriction f(f_pos=\n"
        "    Modelica.Mechanics.Translational.Examples.Utilities.GenerateStribeckFrictionTable(\n"
        "    F_prop=1, F_Coulomb=5, F_Stribeck=10, fexp=2, vmax=12));  // <-\nend M;\n",
        "unsupported: argument 'vmax' of"),
    "function call other than a table function": (
        "model M\n  parameter Real a = 1;\n  Modelica.Mechanics.Translational.Components.SupportFriction f(\n"
        "    f_pos=Modelica.Math.Vectors.interpolate(a=1));  // <-\nend M;\n", "unsupported: "),
    "enumeration literal of the wrong type": (
        "model M\n  Modelica.Blocks.Continuous.LimPID PI(\n"
        "    controllerType=Modelica.Blocks.Types.Init.SteadyState);  // <-\nend M;\n",
        "unsupported: controllerType=Modelica.Blocks.Types.Init.SteadyState"),
    "guess in a wrong unit": (
        f"model M\n  parameter Modelica.Units.SI.Length L = 1;\n"
        f"  {ROT}.Components.Inertia j1(J=1, w(start=L));  // <-\nend M;\n",
        "unit mismatch: start value of 'w'"),
    "output without a definition": (f"model M\n  output Real y;  // <-\n  {ROT}.Components.Inertia j;\nend M;\n",
                                    "unsupported: output 'y' without a binding or an equation"),
    "output defined twice": (f"model M\n  output Real y = j.w;\n  {ROT}.Components.Inertia j;\n"
                             "equation\n  y = j.phi;  // <-\nend M;\n", "output 'y' is defined twice"),
    "output of an unknown type": (f"model M\n  output Foo y = j.w;  // <-\n  {ROT}.Components.Inertia j;\nend M;\n",
                                  "unsupported: unknown class 'Foo'"),
    "output element out of range": (f"model M\n  output Real y[2];\n  {ROT}.Components.Inertia j;\n"
                                    "equation\n  y[1] = j.w;\n  y[3] = j.phi;  // <-\nend M;\n", "has elements 1 .. 2"),
    "output array of a parameter's size": (f"model M\n  parameter Integer n = 2;\n  output Real y[n];  // <-\n"
                                           f"  {ROT}.Components.Inertia j;\nend M;\n", "unsupported: output array 'y'"),
    "output element left undefined": (f"model M\n  output Real y[2];  // <-\n  {ROT}.Components.Inertia j;\n"
                                      "equation\n  y[1] = j.w;\nend M;\n", "unsupported: output 'y[2]' without"),
    "derivative in an output": (f"model M\n  output Real y;\n  {ROT}.Components.Inertia j;\n"
                                "equation\n  y = 2*der(j.w);  // <-\nend M;\n", "no der()"),
    "subscripted connector of a scalar": (
        "model M\n  Modelica.Blocks.Sources.Constant c;\n  Modelica.Blocks.Math.Gain g;\nequation\n"
        "  connect(c.y[1], g.u);  // <-\nend M;\n", "unsupported: connection to 'c.y[1]'"),
    "table output beyond the eighth": (
        "model M\n  Modelica.Blocks.Sources.CombiTimeTable t(table=[0, 1; 1, 2]);\n  Modelica.Blocks.Math.Gain g;\n"
        "equation\n  connect(t.y[9], g.u);  // <-\nend M;\n", "unsupported: connection to 't.y[9]'"),
    "two-element array for a one-axis block": (
        "model M\n  Modelica.Blocks.Sources.KinematicPTP p(deltaq={1, 2});  // <-\nend M;\n",
        "unsupported: deltaq with 2 elements"),
    "inner block modifier the type lacks": (
        "model M\n  Modelica.Blocks.Continuous.LimPID PI(I(k=2));  // <-\nend M;\n",
        "unsupported: modifier 'I.k' of an inner block"),
    "initial equation of another form": (
        f"model M\n  {ROT}.Components.Inertia j(J=1);\ninitial equation\n  j.w + j.phi = 0;  // <-\nend M;\n",
        "unsupported: initial equation other than"),
    "integrator steady state": (
        "model M\n  Modelica.Blocks.Continuous.Integrator i(\n"
        "    initType=Modelica.Blocks.Types.Init.SteadyState);  // <-\nend M;\n",
        "unsupported: initType=Modelica.Blocks.Types.Init.SteadyState"),
    "output bound to an unknown variable": (f"model M\n  output Real y = j.wx;  // <-\n"
                                            f"  {ROT}.Components.Inertia j;\nend M;\n",
                                            "has no variable or connector 'wx'"),
    "initial equation for a parameter": (
        f"model M\n  parameter Real p = 1;\n  {ROT}.Components.Inertia j(J=1);\ninitial equation\n"
        "  p = 2;  // <-\nend M;\n", "unsupported: initial equation for 'p'"),
    "fixed=false without an initial equation": (
        f"model M\n  parameter Real p(fixed=false);  // <-\n  {ROT}.Components.Inertia j(J=1);\nend M;\n",
        "has fixed=false but no initial equation"),
    "conditional component": (f"model M\n  {ROT}.Components.Inertia j(J=2) if false;  // <-\nend M;\n",
                              "unsupported: conditional declaration 'j'"),
    "model containing itself": ("package P\n  model A\n    B b;\n  end A;\n  model B\n    A a;  // <-\n  end B;\n"
                                "  model M\n    A a;\n  end M;\nend P;\n", "contains itself"),
    "unqualified import": ("model M\n  import Modelica.Units.SI.*;  // <-\n  parameter Real a = 1;\n"
                           f"  {ROT}.Components.Inertia j(J=a);\nend M;\n", "unsupported: unqualified import"),
    "unbalanced user type": (
        "package P\n  model S  // <-\n    extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;\n"
        "    parameter Real c = 1;\n  equation\n  end S;\n  model M\n    S s;\n  end M;\nend P;\n",
        "is not balanced"),
    "unknown name in a user equation": (
        "package P\n  model S\n    extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;\n"
        "  equation\n    f = k*s_rel;  // <-\n  end S;\n  model M\n    S s;\n  end M;\nend P;\n",
        "unknown name 'k'"),
    "unit mismatch in a user equation": (
        "package P\n  model S\n    extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;\n"
        "    parameter Modelica.Units.SI.TranslationalSpringConstant c = 1;\n  equation\n"
        "    f = c*s_rel^2;  // <-\n  end S;\n  model M\n    S s;\n  end M;\nend P;\n", "unit mismatch"),
}


def _convert(tmp_path: Path, source: Path):
    out = tmp_path / "out.yaml"
    result = runner.invoke(app, ["convert", str(source), "-o", str(out)])
    return result, out


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_a_located_error(tmp_path: Path, case: str) -> None:
    text, fragment = CASES[case]
    source = tmp_path / "bad.mo"
    source.write_text(text)
    line = next(i for i, s in enumerate(text.splitlines(), start=1) if "// <-" in s)
    result, out = _convert(tmp_path, source)
    assert result.exit_code == 2, (case, result.stdout, result.stderr)
    first = result.stderr.splitlines()[0]
    assert re.match(rf"^{re.escape(str(source))}:{line}:\d+: ", first), (case, first)
    assert fragment in first, (case, first)
    assert "Traceback" not in result.stderr
    assert not out.exists()


def test_original_msl_source_with_a_class_sra_lacks_is_refused(tmp_path: Path) -> None:
    """Translational.Examples.EddyCurrentBrake uses Sources.EddyCurrentForce, not in the library."""
    folder = Path(__file__).parent / "data" / "msl" / "refused"
    source = tmp_path / "EddyCurrentBrake.mo"
    shutil.copy(folder / "EddyCurrentBrake.mo", source)
    result, out = _convert(tmp_path, source)
    assert result.exit_code == 2
    assert result.stderr.startswith(f"{source}:5:5: unsupported: class "
                                    "Modelica.Mechanics.Translational.Sources.EddyCurrentForce")
    assert not out.exists()
