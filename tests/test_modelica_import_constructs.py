"""Modelica constructs of the MSL examples Motor, Rectifier and PID_Controller, each on a small
model checked against a hand-computed value: array connector elements and one-element arrays,
inner-block modifiers, choice parameters that mean start values, MSL defaults of one parameter
from another (shiftTime = startTime), initial equations der(x) = v, and a model's outputs
defined by equations (computed signals, arrays of outputs)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sra_aug.errors import InputError
from sra_aug.netlist.io import dumps, load, loads
from sra_aug.scenario import run

BL = "Modelica.Blocks"
ROT = "Modelica.Mechanics.Rotational"


def _load(tmp_path: Path, text: str):
    source = tmp_path / "M.mo"
    source.write_text(text)
    return load(source)


def test_table_elements_and_the_msl_default_of_shift_time(tmp_path):
    """``t.y[2]`` is the registry's ``t.y2`` (and a result signal under the MSL name); MSL's
    shiftTime defaults to startTime: the table's time starts at startTime = 1, so y[2] = 10*(time - 1)
    from 1 s; with shiftTime given it is kept."""
    netlist = _load(tmp_path, f"""model M
  {BL}.Sources.CombiTimeTable t(table=[0, 0, 0; 2, 1, 20], startTime=1,
    extrapolation={BL}.Types.Extrapolation.HoldLastPoint);
  {BL}.Sources.CombiTimeTable s(table=[0, 0; 2, 1], startTime=1, shiftTime=0);
  {BL}.Math.Gain g(k=1);
equation
  connect(t.y[2], g.u);
  annotation(experiment(StopTime=4, Interval=0.5));
end M;
""")
    assert netlist.component("t").params["shiftTime"] == 1.0 and netlist.component("s").params["shiftTime"] == 0.0
    assert ["t.y2", "g.u"] in netlist.connections and netlist.aliases["t.y[2]"] == "t.y2"
    r = run(netlist, outputs=["g.y", "t.y[2]", "s.y[1]"])
    assert np.allclose(r["g.y"], np.where(r.time >= 1.0, np.minimum(10.0 * (r.time - 1.0), 20.0), 0.0))
    assert np.array_equal(r["t.y[2]"], r["g.y"])
    later = r.time > 1.0  # s: the table at time itself (shiftTime 0), extrapolated through its two rows
    assert np.allclose(r["s.y[1]"][later], r.time[later] / 2.0) and not np.any(r["s.y[1]"][r.time < 1.0])


def test_one_element_arrays_of_a_one_axis_block(tmp_path):
    """KinematicPTP for one axis: ``deltaq={q}``, ``qd_max={1}`` and its output ``y[1]``; the
    acceleration of a move of 1 within 1/s and 1/s^2: +1 for 1 s, then -1 for 1 s."""
    netlist = _load(tmp_path, f"""model M
  parameter Real q = 1;
  {BL}.Sources.KinematicPTP p(deltaq={{q}}, qd_max={{1}}, qdd_max={{1}});
  {BL}.Continuous.Integrator v;
equation
  connect(p.y[1], v.u);
  annotation(experiment(StopTime=3, Interval=0.25));
end M;
""")
    assert netlist.component("p").params == {"deltaq": 1.0, "qd_max": 1.0, "qdd_max": 1.0}
    r = run(netlist, outputs=["v.y"])
    assert np.allclose(r["v.y"], np.where(r.time < 1.0, r.time, np.maximum(2.0 - r.time, 0.0)), atol=1e-6)


def test_inner_block_modifiers_and_choices_that_mean_start_values(tmp_path):
    """``limiter(u(start=0.5))`` is the guess of LimPID's variable ``limiter.u``; Integrator's
    initType: InitialState (its MSL default) and InitialOutput fix x = 0, NoInit fixes nothing;
    ``stateSelect`` changes nothing."""
    netlist = _load(tmp_path, f"""model M
  {BL}.Continuous.LimPID PI(controllerType={BL}.Types.SimpleController.PI, yMax=2, limiter(u(start=0.5)));
  {BL}.Continuous.Integrator a;
  {BL}.Continuous.Integrator b(initType={BL}.Types.Init.NoInit);
  {BL}.Continuous.Integrator c(initType={BL}.Types.Init.InitialOutput, y_start=3);
  {ROT}.Components.SpringDamper sd(c=1, d=1, stateSelect=StateSelect.prefer);
  {BL}.Sources.Constant one(k=1);
equation
  connect(one.y, PI.u_s);
  connect(one.y, PI.u_m);
  connect(one.y, a.u);
  connect(one.y, b.u);
  connect(one.y, c.u);
end M;
""")
    pi = netlist.component("PI")
    assert pi.guess == {"limiter.u": 0.5} and pi.params["yMin"] == -2.0  # MSL's yMin = -yMax
    assert netlist.component("a").init == {"x": 0.0} and not netlist.component("b").init
    assert netlist.component("c").init == {"x": 0.0} and netlist.component("c").params == {"y_start": 3.0}
    assert netlist.component("sd").params == {"c": 1.0, "d": 1.0}
    # the export writes MSL's choice back (x = 0 is InitialState, MSL's default: nothing to write)
    from sra_aug.netlist.modelica.writer import modelica_source

    text = modelica_source(netlist)
    assert "b(k=1, y_start=0, initType=Modelica.Blocks.Types.Init.NoInit)" in text and "x(start" not in text
    again = _load(tmp_path, text)
    assert [c.init for c in again.components] == [c.init for c in netlist.components]


DER_INIT = """\
sra: 1
model: rest
components:
  - {name: j, type: rotational.Inertia, params: {J: 2}, init: {w: 0, der(w): 0}}
  - {name: sd, type: rotational.SpringDamper, params: {c: 50, d: 3}}
  - {name: fixed, type: rotational.Fixed}
  - {name: drive, type: rotational.ConstantTorque, params: {tau: 10}}
connections: [[fixed.flange, sd.flange_a], [sd.flange_b, j.flange_a], [j.flange_b, drive.flange]]
experiment: {t_end: 1, interval: 0.1}
"""


def test_an_initial_equation_of_a_derivative(tmp_path):
    """``init: {der(w): 0}`` (Modelica's ``initial equation der(j.w) = 0``): with w = 0 too, the
    spring must balance the torque at the start, phi(0) = tau/c = 0.2 rad, and the inertia stays
    at rest; it survives XML and the Modelica export."""
    from sra_aug.netlist.modelica.writer import modelica_source

    netlist = loads(DER_INIT, "yaml", str(tmp_path / "rest.yaml"))
    r = run(netlist, outputs=["j.phi", "j.w", "j.a"])
    assert np.allclose(r["j.phi"], 0.2, atol=1e-9) and np.allclose(r["j.w"], 0.0, atol=1e-9)
    assert loads(dumps(netlist, "xml"), "xml", str(tmp_path / "rest.xml")).component("j").init == {"w": 0, "der(w)": 0}
    text = modelica_source(netlist)
    assert "der(j.w) = 0;" in text
    source = tmp_path / "Rest.mo"
    source.write_text(text)
    assert load(source).component("j").init == {"w": 0.0, "der(w)": 0.0}


@pytest.mark.parametrize("init, message", [
    ("{der(nope): 0}", "unknown variable 'der(nope)'"),
    ("{der(w): 1 m}", "init 'der(w)'"),  # a derivative of rad/s is in rad/s/s
])
def test_a_bad_derivative_init_is_a_located_error(tmp_path, init, message):
    text = DER_INIT.replace("{w: 0, der(w): 0}", init)
    with pytest.raises(InputError) as err:
        run(loads(text, "yaml", str(tmp_path / "rest.yaml")))
    assert message in err.value.message and err.value.pos.line == 4


OUTPUTS = f"""model M
  parameter Real k = 2;
  output Real p "power";
  output Real v[2];
  {ROT}.Components.Inertia j(J=1, w(start=1, fixed=true));
  {ROT}.Components.Damper d(d=0.5);
  {ROT}.Components.Fixed f;
equation
  p = k*d.tau*d.w_rel;
  v = {{j.w, -j.w}};
  connect(j.flange_b, d.flange_a);
  connect(d.flange_b, f.flange);
  annotation(experiment(StopTime=2, Interval=0.1));
end M;
"""


def test_outputs_defined_by_equations(tmp_path):
    """A model's outputs are computed signals: w = exp(-t/2) (J = 1, d = 0.5), the damper's
    torque tau = d*w_rel = -0.5*w (w_rel = -w), so p = 2*tau*w_rel = w^2; v[1] = w, v[2] = -w."""
    netlist = _load(tmp_path, OUTPUTS)
    assert netlist.aliases["v[1]"] == "j.w" and netlist.aliases["p"] == "((2.0 * d.tau) * d.w_rel)"
    r = run(netlist, outputs=["p", "v[1]", "v[2]"])
    w = np.exp(-0.5 * r.time)
    assert np.allclose(r["v[1]"], w, atol=1e-5) and np.array_equal(r["v[2]"], -r["v[1]"])
    assert np.allclose(r["p"], w ** 2, atol=1e-5)


@pytest.mark.parametrize("alias, message", [
    ('"R.v * R.nope"', "has no variable 'nope'"),
    ('"R.v * (R.i"', "expected ')'"),
    ('"der(R.v)"', "no der()"),
    ('"R.v > 1"', "no der(), no relation"),
])
def test_a_bad_computed_signal_is_a_located_error(tmp_path, alias, message):
    text = ("sra: 1\nmodel: c\ncomponents:\n  - {name: V, type: electrical.ConstantVoltage, params: {V: 2}}\n"
            "  - {name: R, type: electrical.Resistor, params: {R: 4}}\n  - {name: G, type: electrical.Ground}\n"
            f"connections: [[V.p, R.p], [R.n, V.n, G.p]]\naliases: {{power: {alias}}}\n")
    with pytest.raises(InputError) as err:
        run(loads(text, "yaml", str(tmp_path / "c.yaml")))
    assert message in err.value.message and err.value.pos.line == 8
