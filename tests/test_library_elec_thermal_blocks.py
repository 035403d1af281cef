"""Hand-calculated and closed-form checks of the electrical, thermal and block types of issue 15
(the MSL examples of tests/test_msl_examples_elec_thermal.py cover them in circuits)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from library_models import build, simulate, solve_local

K_B, Q_E = 1.380649e-23, 1.602176634e-19


def _on_source(dut: tuple, v_src: float, extra: dict | None = None, conns=(), t_end=0.1):
    """dut between a constant voltage v_src (its p) and ground."""
    comps = {"src": ("electrical.ConstantVoltage", {"V": v_src}), "dut": dut, "gnd": ("electrical.Ground",)}
    comps.update(extra or {})
    return simulate(build(comps, [["src.p", "dut.p"], ["src.n", "dut.n", "gnd.p"], *conns], t_end=t_end,
                          interval=t_end / 10))


def test_conductor_and_temperature_dependent_resistor_with_heat_port():
    r = _on_source(("electrical.Conductor", {"G": 0.5}), 4.0)
    assert r["dut.i"][-1] == pytest.approx(2.0)
    # R = 10 Ohm at T_ref = 300 K, alpha = 0.01: at 350 K R_actual = 15 Ohm; the loss 12^2/15 W
    # flows into the fixed temperature
    fixed = {"T": ("thermal.FixedTemperature", {"T": 350.0})}
    r = _on_source(("electrical.Resistor", {"R": 10.0, "T_ref": 300.0, "alpha": 0.01, "useHeatPort": True}), 12.0,
                   fixed, [["dut.heatPort", "T.port"]])
    assert r["dut.i"][-1] == pytest.approx(12.0 / 15.0)
    assert r["dut.LossPower"][-1] == pytest.approx(144.0 / 15.0)
    assert r["T.port.Q_flow"][-1] == pytest.approx(144.0 / 15.0)  # into the fixed temperature's port
    r = _on_source(("electrical.Conductor", {"G": 0.1, "T_ref": 300.0, "alpha": 0.01, "useHeatPort": True}), 12.0,
                   fixed, [["dut.heatPort", "T.port"]])
    assert r["dut.i"][-1] == pytest.approx(0.1 / 1.5 * 12.0)
    r = _on_source(("electrical.HeatingResistor", {"R_ref": 10.0, "T_ref": 300.0, "alpha": 0.01}), 12.0,
                   fixed, [["dut.heatPort", "T.port"]])
    assert r["dut.R"][-1] == pytest.approx(15.0) and r["T.port.Q_flow"][-1] == pytest.approx(144.0 / 15.0)


def test_resistor_without_heat_port_sits_at_T_ref():
    r = _on_source(("electrical.Resistor", {"R": 10.0, "T_ref": 300.0, "alpha": 0.01}), 5.0)
    assert r["dut.i"][-1] == pytest.approx(0.5) and r["dut.T_heatPort"][-1] == 300.0


@pytest.mark.parametrize("kind,value,current", [("VariableResistor", 4.0, 3.0), ("VariableConductor", 0.25, 3.0)])
def test_variable_resistor_and_conductor_follow_their_input(kind, value, current):
    port = "R" if kind == "VariableResistor" else "G"
    r = _on_source((f"electrical.{kind}",), 12.0 if kind == "VariableResistor" else 12.0,
                   {"c": ("signal.Constant", {"k": value})}, [["c.y", f"dut.{port}"]])
    assert r["dut.i"][-1] == pytest.approx(current)


@pytest.mark.parametrize("v,i", [(0.5, -0.5e-3), (2.0, -1.0e-3 - 0.5e-3), (-3.0, 1.0e-3 + 1.0e-3)])
def test_chua_resistor_piecewise_linear(v, i):
    # Ga = -1 mS inside |v| <= Ve = 1 V, Gb = -0.5 mS outside: at 2 V, Gb*(2 - 1) + Ga*1
    got = solve_local("electrical.NonlinearResistor", {"Ga": -1e-3, "Gb": -0.5e-3, "Ve": 1.0, "p.v": v, "n.v": 0.0})
    assert got["i"] == pytest.approx(i)


def _msl_diode_current(v, T, Ids=1e-6, R=1e8, EG=1.11, N=1.0, TNOM=300.15, XTI=3.0, maxexp=15.0):
    vt = K_B * T / Q_E
    x = v / (N * vt)
    e = math.exp(maxexp) * (1 + x - maxexp) if x > maxexp else math.exp(x)
    return Ids * (e - 1) * (T / TNOM) ** (XTI / N) * math.exp((T / TNOM - 1) * EG / (N * vt)) + v / R


@pytest.mark.parametrize("kind,structural", [("Diode", {"useTemperatureDependency": True, "useHeatPort": True}),
                                             ("HeatingDiode", {})])
def test_temperature_dependent_diode_at_a_fixed_temperature(kind, structural):
    # 0.3 V at 320 K: the MSL formula by hand; the loss v*i leaves through the heat port
    r = _on_source((f"electrical.{kind}", structural), 0.3, {"T": ("thermal.FixedTemperature", {"T": 320.0})},
                   [["dut.heatPort", "T.port"]])
    i = _msl_diode_current(0.3, 320.0)
    assert r["dut.i"][-1] == pytest.approx(i, rel=1e-9)
    assert r["T.port.Q_flow"][-1] == pytest.approx(0.3 * i, rel=1e-9)


def test_ideal_diode_with_zero_on_resistance_and_knee():
    # 10 V through the diode (Ron = 0, Vknee = 0.7) into 100 Ohm: i = 9.3/100; reversed: i = Goff*v
    comps = {"src": ("electrical.ConstantVoltage", {"V": 10.0}), "d": ("electrical.IdealDiode",
             {"Ron": 0.0, "Goff": 0.0, "Vknee": 0.7}), "R": ("electrical.Resistor", {"R": 100.0}),
             "gnd": ("electrical.Ground",)}
    conns = [["src.p", "d.p"], ["d.n", "R.p"], ["R.n", "src.n", "gnd.p"]]
    r = simulate(build(comps, conns, t_end=0.1, interval=0.01))
    assert r["R.i"][-1] == pytest.approx(0.093) and r["d.v"][-1] == pytest.approx(0.7)
    comps["src"] = ("electrical.ConstantVoltage", {"V": -10.0})
    comps["d"] = ("electrical.IdealDiode", {"Ron": 0.0, "Goff": 1e-3, "Vknee": 0.7})
    r = simulate(build(comps, conns, t_end=0.1, interval=0.01))
    # blocking: i = Goff*v_d + 0 with v_d = -10 - 100*i, so i = -10*Goff/(1 + 100*Goff)
    assert r["R.i"][-1] == pytest.approx(-10e-3 / 1.1)


@pytest.mark.parametrize("kind,closed_before", [("IdealClosingSwitch", False), ("IdealOpeningSwitch", True)])
def test_ideal_switches_driven_by_a_boolean_step(kind, closed_before):
    comps = {"src": ("electrical.ConstantVoltage", {"V": 10.0}),
             "sw": (f"electrical.{kind}", {"Ron": 0.0, "Goff": 0.0}),
             "R": ("electrical.Resistor", {"R": 5.0}), "gnd": ("electrical.Ground",),
             "step": ("signal.BooleanStep", {"startTime": 0.5})}
    r = simulate(build(comps, [["src.p", "sw.p"], ["sw.n", "R.p"], ["R.n", "src.n", "gnd.p"],
                               ["step.y", "sw.control"]], t_end=1.0, interval=0.1))
    before, after = r["R.i"][r.time < 0.45], r["R.i"][r.time > 0.55]
    assert np.allclose(before, 2.0 if closed_before else 0.0) and np.allclose(after, 0.0 if closed_before else 2.0)


def test_heat_flow_sources_with_temperature_coefficient_and_collector():
    # two fixed heat flows (10 W and 4 W at T_ref = 300 K, alpha = 0.02) collected into one
    # 100 J/K mass held by nothing else: C*dT/dt = 14*(1 + 0.02*(T - 300)) from T(0) = 300 K
    comps = {"q1": ("thermal.FixedHeatFlow", {"Q_flow": 10.0, "T_ref": 300.0, "alpha": 0.02}),
             "q2": ("thermal.PrescribedHeatFlow", {"T_ref": 300.0, "alpha": 0.02}),
             "k": ("signal.Constant", {"k": 4.0}),
             "col": ("thermal.ThermalCollector",),
             "m": ("thermal.HeatCapacitor", {"C": 100.0}, {"T": 300.0})}
    r = simulate(build(comps, [["q1.port", "col.port_a1"], ["q2.port", "col.port_a2"], ["k.y", "q2.Q_flow"],
                               ["col.port_b", "m.port"]], t_end=2.0, interval=0.1, rtol=1e-9, atol=1e-9))
    a = 14.0 * 0.02 / 100.0
    assert np.allclose(r["m.T"], 300.0 + (np.exp(a * r.time) - 1.0) / 0.02, rtol=0, atol=1e-6)


def _pid(params, u_s, u_m_expr=None, t_end=1.0, **exp):
    comps = {"pid": ("signal.LimPID", params), "s": ("signal.Constant", {"k": u_s})}
    conns = [["s.y", "pid.u_s"]]
    if u_m_expr is None:
        comps["m"] = ("signal.Constant", {"k": 0.0})
    else:
        comps["m"] = u_m_expr
    conns.append(["m.y", "pid.u_m"])
    return simulate(build(comps, conns, t_end=t_end, interval=t_end / 100, **exp))


def test_limpid_p_and_pi_with_limits_and_anti_windup():
    r = _pid({"controllerType": "P", "k": 3.0, "wp": 0.5, "yMax": 10.0, "yMin": -10.0}, 4.0)
    assert np.allclose(r["pid.y"], 6.0)  # k*wp*u_s
    r = _pid({"controllerType": "P", "k": 3.0, "yMax": 10.0, "yMin": -10.0}, 4.0)
    assert np.allclose(r["pid.y"], 10.0)  # limited
    # PI below its limit: I.y = xi_start + e*t/Ti, y = k*(e + I.y)
    r = _pid({"controllerType": "PI", "k": 2.0, "Ti": 0.5, "xi_start": 0.25, "yMax": 100.0, "yMin": -100.0}, 1.0)
    assert np.allclose(r["pid.I.y"], 0.25 + r.time / 0.5, atol=1e-6)
    assert np.allclose(r["pid.y"], 2.0 * (1.0 + 0.25 + r.time / 0.5), atol=1e-5)
    # saturated from the start: Ti*dI/dt = e + (yMax - k*(e + I))/(k*Ni), a linear ODE whose
    # solution relaxes to I* = e*Ni + yMax/k - e
    k, Ti, Ni, e, ymax = 2.0, 0.5, 0.2, 10.0, 5.0
    r = _pid({"controllerType": "PI", "k": k, "Ti": Ti, "Ni": Ni, "yMax": ymax, "yMin": -ymax}, e, rtol=1e-9,
             atol=1e-9)
    rate = 1.0 / (Ti * Ni)
    i_inf = e * Ni + ymax / k - e
    assert np.allclose(r["pid.I.y"], i_inf * (1.0 - np.exp(-rate * r.time)), atol=1e-6)
    assert np.allclose(r["pid.y"], ymax)


def test_limpid_pd_derivative_of_a_ramp_and_initial_output():
    # u_m = t (a ramp), u_s = 0, wd = 0: D.y = -Td*(1 - exp(-t/Tf)), Tf = Td/Nd
    ramp = ("signal.Ramp", {"height": 1.0, "duration": 1.0})
    r = _pid({"controllerType": "PD", "k": 1.0, "Td": 0.2, "Nd": 4.0, "yMax": 100.0, "yMin": -100.0}, 0.0, ramp,
             rtol=1e-9, atol=1e-10)
    tf = 0.05
    assert np.allclose(r["pid.D.y"], -0.2 * (1.0 - np.exp(-r.time / tf)), atol=1e-6)
    # InitialOutput: the integrator starts where k*(e + I.y) = y_start
    r = _pid({"controllerType": "PI", "k": 2.0, "Ti": 1.0, "initType": "InitialOutput", "y_start": 3.0,
              "yMax": 100.0, "yMin": -100.0}, 1.0)
    assert r["pid.y"][0] == pytest.approx(3.0) and r["pid.I.y"][0] == pytest.approx(0.5)


@pytest.mark.parametrize("qd_max,phases", [(1.0, [(1.0, 1.0), (2.0, -1.0)]),
                                           (0.5, [(0.5, 1.0), (2.0, 0.0), (2.5, -1.0)])])
def test_kinematic_ptp_phases_and_distance(qd_max, phases):
    # deltaq = 1, qdd_max = 1: without a cruise phase accelerate for 1 s and brake for 1 s; with
    # qd_max = 0.5 accelerate 0.5 s, cruise until 2 s, brake until 2.5 s; the move covers deltaq
    comps = {"ptp": ("signal.KinematicPTP", {"deltaq": 1.0, "qd_max": qd_max, "qdd_max": 1.0, "startTime": 0.2}),
             "v": ("signal.Integrator",), "q": ("signal.Integrator",)}
    r = simulate(build(comps, [["ptp.y", "v.u"], ["v.y", "q.u"]], t_end=3.0, interval=0.01, rtol=1e-9, atol=1e-10))
    t = r.time - 0.2
    want = np.zeros_like(t)
    start = 0.0
    for end, acc in phases:
        want[(t > start + 1e-9) & (t < end - 1e-9)] = acc
        start = end
    inside = np.all([np.abs(t - e) > 1e-6 for e, _ in [(0.0, 0)] + phases], axis=0)
    assert np.array_equal(r["ptp.y"][inside], want[inside])
    assert r["q.y"][-1] == pytest.approx(1.0, abs=1e-6) and r["v.y"][-1] == pytest.approx(0.0, abs=1e-9)


def test_boolean_sources_and_logic():
    comps = {"step": ("signal.BooleanStep", {"startTime": 0.3}),
             "pulse": ("signal.BooleanPulse", {"width": 25.0, "period": 0.4}),
             "not": ("signal.Not",), "and": ("signal.And",), "or": ("signal.Or",)}
    conns = [["step.y", "not.u", "and.u1", "or.u1"], ["pulse.y", "and.u2", "or.u2"]]
    r = simulate(build(comps, conns, t_end=1.0, interval=0.01, max_step=0.01))
    t = r.time
    step = (t >= 0.3).astype(float)
    pulse = ((t % 0.4) < 0.1).astype(float)
    edge = np.min(np.abs(t[:, None] - np.array([0.0, 0.1, 0.3, 0.4, 0.5, 0.8, 0.9])[None, :]), axis=1) > 1e-6
    for name, want in (("step.y", step), ("pulse.y", pulse), ("not.y", 1 - step),
                       ("and.y", step * pulse), ("or.y", np.maximum(step, pulse))):
        assert np.array_equal(r[name][edge], want[edge]), name


def test_comparisons_math_and_on_off_controller():
    # u = t: Greater(u, 0.5), Less(u, 0.5), Division(u, 2), Abs(u - 0.5)
    comps = {"u": ("signal.Ramp", {"height": 1.0, "duration": 1.0}), "c": ("signal.Constant", {"k": 0.5}),
             "two": ("signal.Constant", {"k": 2.0}), "gt": ("signal.Greater",), "lt": ("signal.Less",),
             "div": ("signal.Division",), "fb": ("signal.Feedback",), "abs": ("signal.Abs",),
             "onoff": ("signal.OnOffController", {"bandwidth": 0.2})}
    conns = [["u.y", "gt.u1", "lt.u1", "div.u1", "fb.u1", "onoff.u"], ["c.y", "gt.u2", "lt.u2", "fb.u2", "onoff.reference"],
             ["two.y", "div.u2"], ["fb.y", "abs.u"]]
    r = simulate(build(comps, conns, t_end=1.0, interval=0.01))
    t = r.time
    away = np.abs(t - 0.5) > 1e-6
    assert np.array_equal(r["gt.y"][away], (t > 0.5)[away].astype(float))
    assert np.array_equal(r["lt.y"][away], (t < 0.5)[away].astype(float))
    assert np.allclose(r["div.y"], t / 2) and np.allclose(r["abs.y"], np.abs(t - 0.5))
    # on below 0.4 (so from the start), off above 0.6 (an exact latch)
    assert np.all(r["onoff.y"][t < 0.6 - 1e-9] == 1.0) and np.all(r["onoff.y"][t > 0.6 + 1e-9] == 0.0)


@pytest.mark.parametrize("pre_y_start,expected", [(False, 0.0), (True, 1.0)])
def test_on_off_controller_starts_from_pre_y_start_inside_the_band(pre_y_start, expected):
    # u = 0.5 + t/10 starts inside the band 0.4 .. 0.6 around 0.5: y keeps pre(y) until u > 0.6 at t = 1
    comps = {"u": ("signal.Ramp", {"height": 0.2, "duration": 2.0, "offset": 0.5}), "c": ("signal.Constant", {"k": 0.5}),
             "onoff": ("signal.OnOffController", {"bandwidth": 0.2, "pre_y_start": pre_y_start})}
    r = simulate(build(comps, [["u.y", "onoff.u"], ["c.y", "onoff.reference"]], t_end=2.0, interval=0.01))
    assert np.all(r["onoff.y"][r.time < 0.99] == expected) and np.all(r["onoff.y"][r.time > 1.01] == 0.0)


def test_pid_initial_state_and_initial_output():
    # u = 1 constant, k = 2, Ti = 1, Td = 0.1, Nd = 10: x_I = xi_start + t, x_D -> u from xd_start
    # with time constant Td/Nd = 0.01; y = k*(u + x_I + Nd*(u - x_D))
    comps = {"c": ("signal.Constant", {"k": 1.0}),
             "pid": ("signal.PID", {"k": 2.0, "Ti": 1.0, "Td": 0.1, "xi_start": 0.5, "xd_start": 0.2})}
    r = simulate(build(comps, [["c.y", "pid.u"]], t_end=0.1, interval=0.001, rtol=1e-9, atol=1e-10))
    x_d = 1.0 - 0.8 * np.exp(-r.time / 0.01)
    assert np.allclose(r["pid.x_I"], 0.5 + r.time, atol=1e-7)
    assert np.allclose(r["pid.y"], 2.0 * (1.0 + 0.5 + r.time + 10.0 * (1.0 - x_d)), atol=1e-5)
    comps["pid"] = ("signal.PID", {"k": 2.0, "Ti": 1.0, "Td": 0.1, "initType": "InitialOutput", "y_start": 5.0})
    r = simulate(build(comps, [["c.y", "pid.u"]], t_end=0.1, interval=0.001))
    # the derivative block starts steady (x_D = u) and the integral takes the rest: 2*(1 + x_I) = 5
    assert r["pid.y"][0] == pytest.approx(5.0) and r["pid.x_D"][0] == pytest.approx(1.0)
    assert r["pid.x_I"][0] == pytest.approx(1.5)
