"""Library models simulated by the compiler against closed-form solutions (issue 3): max error
<= 1e-4 of the signal's range at rtol 1e-6; energy of undamped oscillators; node balances."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from library_models import build, check_nodes, max_error, simulate
from sra_aug.sim.result import Result

TOL = 1e-4


def series_rlc(R, L, C, V=1.0, t_end=None):
    t_end = t_end or 10 * math.sqrt(L * C) * 2 * math.pi
    return build(
        {"src": ("electrical.StepVoltage", {"V": V, "t_start": 0.0}),
         "R": ("electrical.Resistor", {"R": R}),
         "L": ("electrical.Inductor", {"L": L}, {"i": 0.0}),
         "C": ("electrical.Capacitor", {"C": C}, {"v": 0.0}),
         "gnd": ("electrical.Ground",)},
        [["src.p", "R.p"], ["R.n", "L.p"], ["L.n", "C.p"], ["C.n", "src.n", "gnd.p"]],
        t_end=t_end, interval=t_end / 2000)


def test_rc_step():
    R, C, V = 1e3, 1e-3, 5.0
    model = build(
        {"src": ("electrical.StepVoltage", {"V": V, "t_start": 0.0}),
         "R": ("electrical.Resistor", {"R": R}),
         "C": ("electrical.Capacitor", {"C": C}, {"v": 0.0}),
         "gnd": ("electrical.Ground",)},
        [["src.p", "R.p"], ["R.n", "C.p"], ["C.n", "src.n", "gnd.p"]], t_end=5.0, interval=0.005)
    res = simulate(model)
    t = res.time
    assert max_error(res["C.v"], V * (1 - np.exp(-t / (R * C)))) <= TOL
    assert max_error(res["R.i"], V / R * np.exp(-t / (R * C))) <= TOL


def test_rl():
    R, L, V = 4.0, 0.5, 2.0
    model = build(
        {"src": ("electrical.ConstantVoltage", {"V": V}),
         "R": ("electrical.Resistor", {"R": R}),
         "L": ("electrical.Inductor", {"L": L}, {"i": 0.0}),
         "gnd": ("electrical.Ground",)},
        [["src.p", "R.p"], ["R.n", "L.p"], ["L.n", "src.n", "gnd.p"]], t_end=1.0, interval=0.001)
    res = simulate(model)
    assert max_error(res["L.i"], V / R * (1 - np.exp(-R * res.time / L))) <= TOL


@pytest.mark.parametrize("R", [0.5, 2.0, 8.0], ids=["under", "critical", "over"])
def test_series_rlc(R):
    L, C, V = 1.0, 1.0, 1.0
    res = simulate(series_rlc(R, L, C, V))
    t = res.time
    a, w0 = R / (2 * L), 1 / math.sqrt(L * C)
    if a < w0:
        wd = math.sqrt(w0 ** 2 - a ** 2)
        vc = V * (1 - np.exp(-a * t) * (np.cos(wd * t) + a / wd * np.sin(wd * t)))
        i = C * V * w0 ** 2 / wd * np.exp(-a * t) * np.sin(wd * t)
    elif a == w0:
        vc = V * (1 - np.exp(-a * t) * (1 + a * t))
        i = C * V * a * a * t * np.exp(-a * t)
    else:
        s1, s2 = -a + math.sqrt(a * a - w0 * w0), -a - math.sqrt(a * a - w0 * w0)
        vc = V * (1 - (s2 * np.exp(s1 * t) - s1 * np.exp(s2 * t)) / (s2 - s1))
        i = -C * V * s1 * s2 * (np.exp(s1 * t) - np.exp(s2 * t)) / (s2 - s1)
    assert max_error(res["C.v"], vc) <= TOL
    assert max_error(res["R.i"], i) <= TOL  # the series current C*der(vc)


def oscillator(m, c, d, force=None, x0=0.0, t_end=10.0):
    comps = {"wall": ("translational.Fixed",),
             "sd": ("translational.SpringDamper", {"c": c, "d": d}),
             "mass": ("translational.Mass", {"m": m}, {"s": x0, "v": 0.0})}
    conns = [["wall.flange", "sd.flange_a"], ["sd.flange_b", "mass.flange_a"]]
    if force is not None:
        comps.update(force)
        conns += [["mass.flange_b", "F.flange"]]
        if "sine" in force:
            conns += [["sine.y", "F.u"]]
    return build(comps, conns, t_end=t_end, interval=t_end / 2000)


def test_mass_spring_damper_free():
    m, c, d, x0 = 2.0, 50.0, 1.5, 0.1
    res = simulate(oscillator(m, c, d, x0=x0))
    t = res.time
    a = d / (2 * m)
    wd = math.sqrt(c / m - a * a)
    x = np.exp(-a * t) * (x0 * np.cos(wd * t) + a * x0 / wd * np.sin(wd * t))
    assert max_error(res["mass.s"], x) <= TOL


def test_mass_spring_damper_forced_by_a_sine():
    m, c, d, f0, w = 1.0, 40.0, 2.0, 3.0, 4.0
    res = simulate(oscillator(m, c, d, force={
        "sine": ("signal.Sine", {"amplitude": f0, "f": w / (2 * math.pi)}),
        "F": ("translational.Force",)}))
    t = res.time
    xp_amp = f0 / complex(c - m * w * w, d * w)  # x_p = Im(X e^{iwt}) for F = f0 sin(wt)
    xp = np.imag(xp_amp * np.exp(1j * w * t))
    xp0, vp0 = np.imag(xp_amp), np.real(xp_amp * w)
    a = d / (2 * m)
    wd = math.sqrt(c / m - a * a)
    A = -xp0
    B = (a * A - vp0) / wd
    x = xp + np.exp(-a * t) * (A * np.cos(wd * t) + B * np.sin(wd * t))
    assert max_error(res["mass.s"], x) <= TOL


def test_mass_pushed_by_a_constant_force_settles_at_f_over_c():
    m, c, d, F = 1.0, 100.0, 5.0, 2.0
    res = simulate(oscillator(m, c, d, force={"F": ("translational.ConstantForce", {"F": F})}))
    t = res.time
    a = d / (2 * m)
    wd = math.sqrt(c / m - a * a)
    x = F / c * (1 - np.exp(-a * t) * (np.cos(wd * t) + a / wd * np.sin(wd * t)))
    assert max_error(res["mass.s"], x) <= TOL


def test_torsional_oscillator():
    J, c, d, phi0 = 0.5, 20.0, 0.4, 0.2
    model = build(
        {"fix": ("rotational.Fixed",),
         "k": ("rotational.SpringDamper", {"c": c, "d": d}),
         "J": ("rotational.Inertia", {"J": J}, {"phi": phi0, "w": 0.0})},
        [["fix.flange", "k.flange_a"], ["k.flange_b", "J.flange_a"]], t_end=8.0, interval=0.004)
    res = simulate(model)
    t = res.time
    a = d / (2 * J)
    wd = math.sqrt(c / J - a * a)
    phi = np.exp(-a * t) * (phi0 * np.cos(wd * t) + a * phi0 / wd * np.sin(wd * t))
    assert max_error(res["J.phi"], phi) <= TOL
    assert max_error(res["J.w"], -phi0 * (c / J) / wd * np.exp(-a * t) * np.sin(wd * t)) <= TOL


def test_two_rigidly_connected_inertias_driven_by_a_torque():
    J1, J2, tau = 1.0, 3.0, 2.0
    model = build(
        {"T": ("rotational.ConstantTorque", {"tau": tau}),
         "J1": ("rotational.Inertia", {"J": J1}, {"phi": 0.0, "w": 0.0}),
         "J2": ("rotational.Inertia", {"J": J2})},
        [["T.flange", "J1.flange_a"], ["J1.flange_b", "J2.flange_a"]], t_end=2.0, interval=0.002)
    res = simulate(model)
    t = res.time
    w = tau / (J1 + J2) * t
    assert max_error(res["J1.w"], w) <= TOL and max_error(res["J2.w"], w) <= TOL
    assert max_error(res["J2.phi"], tau / (J1 + J2) * t ** 2 / 2) <= TOL
    # the torque J2 needs is passed through the connection
    assert np.allclose(res["J2.a"], tau / (J1 + J2), rtol=1e-6)


def test_ideal_gear_between_two_inertias():
    J1, J2, ratio, tau = 0.2, 5.0, 4.0, 1.0
    model = build(
        {"T": ("rotational.ConstantTorque", {"tau": tau}),
         "J1": ("rotational.Inertia", {"J": J1}, {"phi": 0.0, "w": 0.0}),
         "gear": ("rotational.IdealGear", {"ratio": ratio}),
         "J2": ("rotational.Inertia", {"J": J2})},
        [["T.flange", "J1.flange_a"], ["J1.flange_b", "gear.flange_a"], ["gear.flange_b", "J2.flange_a"]],
        t_end=2.0, interval=0.002)
    res = simulate(model)
    t = res.time
    w1 = tau / (J1 + J2 / ratio ** 2) * t
    assert max_error(res["J1.w"], w1) <= TOL
    assert max_error(res["J2.w"], w1 / ratio) <= TOL


def test_hydraulic_volume_filled_through_a_laminar_resistance():
    ps, p0, R, V, K = 5e6, 1e5, 1e10, 1e-4, 1.5e9
    model = build(
        {"src": ("hydraulic.PressureSource", {"p": ps}),
         "R": ("hydraulic.LaminarResistance", {"R": R}),
         "vol": ("hydraulic.Volume", {"V": V, "K": K}, {"p": p0})},
        [["src.port", "R.port_a"], ["R.port_b", "vol.port"]], t_end=5 * V * R / K, interval=V * R / K / 400)
    res = simulate(model)
    tau = V * R / K
    assert max_error(res["vol.p"], ps + (p0 - ps) * np.exp(-res.time / tau)) <= TOL


def test_thermal_rc():
    T_amb, T0, G, C = 293.15, 373.15, 2.0, 100.0
    model = build(
        {"amb": ("thermal.FixedTemperature", {"T": T_amb}),
         "G": ("thermal.ThermalConductor", {"G": G}),
         "body": ("thermal.HeatCapacitor", {"C": C}, {"T": T0})},
        [["amb.port", "G.port_a"], ["G.port_b", "body.port"]], t_end=300.0, interval=0.15)
    res = simulate(model)
    assert max_error(res["body.T"], T_amb + (T0 - T_amb) * np.exp(-G * res.time / C)) <= TOL
    # heat leaves the body through the conductor: Q_flow from port_a (ambient) to port_b is negative
    assert max_error(res["G.Q_flow"], G * (T_amb - (T_amb + (T0 - T_amb) * np.exp(-G * res.time / C)))) <= TOL


def test_pi_speed_loop_on_a_first_order_plant():
    """Inertia J with viscous loss d driven by a PI controller on the speed error.
    Reference: the hand-written state space x = (w, x_I) solved by the matrix exponential."""
    J, d, k, Ti, r = 0.5, 0.2, 2.0, 0.3, 10.0
    model = build(
        {"ref": ("signal.Step", {"height": r}),
         "err": ("signal.Feedback",),
         "pi": ("signal.PI", {"k": k, "T": Ti}),
         "motor": ("rotational.Torque",),
         "J": ("rotational.Inertia", {"J": J}, {"phi": 0.0, "w": 0.0}),
         "loss": ("rotational.Damper", {"d": d}),
         "fix": ("rotational.Fixed",),
         "speed": ("rotational.SpeedSensor",)},
        [["ref.y", "err.u1"], ["speed.y", "err.u2"], ["err.y", "pi.u"], ["pi.y", "motor.u"],
         ["motor.flange", "J.flange_a"], ["J.flange_b", "loss.flange_b", "speed.flange"],
         ["loss.flange_a", "fix.flange"]], t_end=6.0, interval=0.003)
    res = simulate(model)
    # J w' = k (r - w + x) - d w ;  Ti x' = r - w
    A = np.array([[-(k + d) / J, k / J], [-1 / Ti, 0.0]])
    b = np.array([k * r / J, r / Ti])
    lam, vec = np.linalg.eig(A)  # expm(A t) = vec diag(exp(lam t)) vec^-1, for all t at once
    e_at = np.real(np.einsum("ij,tj,jk->tik", vec, np.exp(np.outer(res.time, lam)), np.linalg.inv(vec)))
    ref = np.linalg.solve(A, ((e_at - np.eye(2)) @ b).T).T
    assert np.allclose(e_at[-1], expm(A * res.time[-1]))
    assert max_error(res["J.w"], ref[:, 0]) <= TOL
    assert abs(ref[-1, 0] - r) < 1e-2 * r  # the integral part removes the steady-state error


def test_undamped_lc_keeps_its_energy_over_100_periods():
    L, C = 0.5, 2e-3
    period = 2 * math.pi * math.sqrt(L * C)
    model = build(
        {"L": ("electrical.Inductor", {"L": L}, {"i": 0.0}),
         "C": ("electrical.Capacitor", {"C": C}, {"v": 1.0}),
         "gnd": ("electrical.Ground",)},
        [["L.p", "C.p"], ["L.n", "C.n", "gnd.p"]], t_end=100 * period, interval=period / 50,
        rtol=1e-10, atol=1e-12, solver="DOP853")
    res = simulate(model)
    energy = 0.5 * C * res["C.v"] ** 2 + 0.5 * L * res["L.i"] ** 2
    assert np.max(np.abs(energy - energy[0])) / energy[0] <= 1e-5
    assert np.max(res["C.v"][-50:]) == pytest.approx(1.0, rel=1e-4)  # still swinging fully


def test_undamped_mass_spring_keeps_its_energy_over_100_periods():
    m, c = 0.3, 12.0
    period = 2 * math.pi * math.sqrt(m / c)
    model = build(
        {"wall": ("translational.Fixed",),
         "spring": ("translational.Spring", {"c": c}),
         "mass": ("translational.Mass", {"m": m}, {"s": 0.05, "v": 0.0})},
        [["wall.flange", "spring.flange_a"], ["spring.flange_b", "mass.flange_a"]],
        t_end=100 * period, interval=period / 50, rtol=1e-10, atol=1e-12, solver="DOP853")
    res = simulate(model)
    energy = 0.5 * m * res["mass.v"] ** 2 + 0.5 * c * res["mass.s"] ** 2
    assert np.max(np.abs(energy - energy[0])) / energy[0] <= 1e-5


def test_figure_1_oscillators_in_three_domains():
    """One model with the paper's three oscillators: electrical LC with R, mass-spring-damper,
    and a hydraulic volume swinging through a pipe inertance against a pressure source."""
    R, L, C = 0.2, 1.0, 0.25
    m, c, d = 1.0, 4.0, 0.2
    V, K, I, ps = 1e-4, 1e9, 1e13, 2e5
    model = build(
        {"L": ("electrical.Inductor", {"L": L}, {"i": 0.0}), "R": ("electrical.Resistor", {"R": R}),
         "C": ("electrical.Capacitor", {"C": C}, {"v": 1.0}), "gnd": ("electrical.Ground",),
         "wall": ("translational.Fixed",), "sd": ("translational.SpringDamper", {"c": c, "d": d}),
         "mass": ("translational.Mass", {"m": m}, {"s": 1.0, "v": 0.0}),
         "src": ("hydraulic.PressureSource", {"p": ps}), "pipe": ("hydraulic.PipeInertance", {"I": I}, {"q": 0.0}),
         "vol": ("hydraulic.Volume", {"V": V, "K": K}, {"p": 1e5})},
        [["C.p", "R.p"], ["R.n", "L.p"], ["L.n", "C.n", "gnd.p"],
         ["wall.flange", "sd.flange_a"], ["sd.flange_b", "mass.flange_a"],
         ["src.port", "pipe.port_a"], ["pipe.port_b", "vol.port"]], t_end=10.0, interval=0.002)
    res = simulate(model)
    t = res.time
    for x0, a, w0, sig, offset in ((1.0, R / (2 * L), 1 / math.sqrt(L * C), "C.v", 0.0),
                                  (1.0, d / (2 * m), math.sqrt(c / m), "mass.s", 0.0)):
        wd = math.sqrt(w0 ** 2 - a ** 2)
        assert max_error(res[sig], offset + np.exp(-a * t) * (x0 * np.cos(wd * t) + a * x0 / wd * np.sin(wd * t))) <= TOL
    w_h = math.sqrt(K / (V * I))
    assert max_error(res["vol.p"], ps + (1e5 - ps) * np.cos(w_h * t)) <= TOL


def test_kirchhoff_and_force_balance_hold_at_every_node():
    """A bridge circuit and a two-mass chain: across variables equal and through variables
    summing to zero at every node of the result (``simulate`` checks this for every model of
    these tests; here on nodes of three and four ports)."""
    circuit = build(
        {"src": ("electrical.SineVoltage", {"V": 2.0, "f": 3.0}),
         "R1": ("electrical.Resistor", {"R": 10.0}), "R2": ("electrical.Resistor", {"R": 20.0}),
         "R3": ("electrical.Resistor", {"R": 30.0}), "C1": ("electrical.Capacitor", {"C": 1e-2}),
         "L1": ("electrical.Inductor", {"L": 0.5}), "gnd": ("electrical.Ground",)},
        [["src.p", "R1.p", "R2.p"], ["R1.n", "C1.p", "R3.p"], ["R2.n", "L1.p", "R3.n"],
         ["C1.n", "L1.n", "src.n", "gnd.p"]], t_end=1.0, interval=0.001)
    res = simulate(circuit)
    assert np.ptp(res["R3.i"]) > 1e-3  # the bridge carries current, so the check is not vacuous
    chain = build(
        {"wall": ("translational.Fixed",), "k1": ("translational.Spring", {"c": 10.0}),
         "d1": ("translational.Damper", {"d": 0.5}), "m1": ("translational.Mass", {"m": 1.0}, {"s": 0.1}),
         "k2": ("translational.Spring", {"c": 5.0}), "m2": ("translational.Mass", {"m": 2.0}),
         "F": ("translational.StepForce", {"F": 3.0, "t_start": 0.5})},
        [["wall.flange", "k1.flange_a", "d1.flange_a"], ["k1.flange_b", "d1.flange_b", "m1.flange_a"],
         ["m1.flange_b", "k2.flange_a"], ["k2.flange_b", "m2.flange_a"], ["m2.flange_b", "F.flange"]],
        t_end=2.0, interval=0.002)
    res = simulate(chain)
    assert np.ptp(res["k2.f"]) > 0.1
    broken = Result(res.time, {**res.values, "k2.flange_a.f": res["k2.flange_a.f"] * 1.001})
    with pytest.raises(AssertionError, match="through sum"):
        check_nodes(chain, broken)
