"""Nonlinear and event-driven library elements simulated against hand calculations: friction
stick and slip, brake, end stop, ideal diode, relay, sources and tables, tank, orifice."""

from __future__ import annotations

import math

import numpy as np
import pytest

from library_models import build, max_error, simulate


def sliding_block(force: float, F_c: float, m: float = 1.0, v_eps: float = 1e-4, t_end: float = 2.0):
    return build(
        {"F": ("translational.ConstantForce", {"F": force}),
         "mass": ("translational.Mass", {"m": m}, {"s": 0.0, "v": 0.0}),
         "fric": ("translational.Friction", {"F_Coulomb": F_c, "F_prop": 0.0, "v_eps": v_eps}),
         "ground": ("translational.Fixed",)},
        [["F.flange", "mass.flange_b"], ["mass.flange_a", "fric.flange_b"], ["fric.flange_a", "ground.flange"]],
        t_end=t_end, interval=t_end / 1000)


def test_a_block_pushed_below_break_away_stays_stuck_within_the_creep_bound():
    v_eps, t_end = 1e-4, 2.0
    res = simulate(sliding_block(force=0.8, F_c=1.0, v_eps=v_eps, t_end=t_end))
    assert np.max(np.abs(res["mass.v"])) <= v_eps * 0.8 * (1 + 1e-3)
    assert np.max(np.abs(res["mass.s"])) <= v_eps * t_end


def test_a_block_pushed_above_break_away_accelerates_by_the_force_difference():
    m, force, F_c = 2.0, 5.0, 1.0
    res = simulate(sliding_block(force=force, F_c=F_c, m=m))
    t = res.time
    # once |v| > v_eps (after about m*v_eps/(force - F_c) = 5e-5 s) the friction is exactly F_c
    a = (force - F_c) / m
    assert max_error(res["mass.v"], a * t) <= 1e-4
    assert max_error(res["mass.s"], a * t ** 2 / 2) <= 1e-4


def test_braked_flywheel_decelerates_linearly_then_sticks():
    J, w0, mu, r, fn = 0.5, 20.0, 0.4, 0.1, 250.0
    tau = mu * r * 2 * fn  # two friction surfaces
    t_stop = J * w0 / tau
    model = build(
        {"J": ("rotational.Inertia", {"J": J}, {"phi": 0.0, "w": w0}),
         "brake": ("rotational.RegularisedBrake", {"mu": mu, "r_eff": r, "w_eps": 1e-3}),
         "fix": ("rotational.Fixed",),
         "fn": ("signal.Constant", {"k": fn})},
        [["J.flange_b", "brake.flange_b"], ["brake.flange_a", "fix.flange"], ["fn.y", "brake.u"]],
        t_end=2 * t_stop, interval=t_stop / 500)
    res = simulate(model)
    t = res.time
    w_ref = np.maximum(w0 - tau / J * t, 0.0)
    assert max_error(res["J.w"], w_ref) <= 1e-4
    assert np.max(np.abs(res["J.w"][t > 1.01 * t_stop])) <= 1e-3


def test_mass_bounces_elastically_off_an_end_stop():
    """Undamped contact: the mass comes back with the opposite speed after half a period
    pi*sqrt(m/c) of the contact spring."""
    m, c, v0, gap = 1.0, 1e4, -1.0, 0.1
    model = build(
        {"stop": ("translational.Fixed",),
         "gap": ("translational.ElastoGap", {"c": c, "d": 0.0, "s_rel0": gap}),
         "mass": ("translational.Mass", {"m": m}, {"s": 0.2, "v": v0})},
        [["stop.flange", "gap.flange_a"], ["gap.flange_b", "mass.flange_a"]], t_end=0.3, interval=1e-4)
    res = simulate(model)
    t_contact = 0.1 / abs(v0)
    t_leave = t_contact + math.pi * math.sqrt(m / c)
    after = res.time > t_leave + 1e-3
    assert np.allclose(res["mass.v"][after], -v0, rtol=1e-4)
    assert np.min(res["mass.s"]) == pytest.approx(gap - abs(v0) * math.sqrt(m / c), rel=1e-3)


def test_half_wave_rectifier_with_an_ideal_diode():
    V, f, R, Ron, Vknee = 10.0, 50.0, 100.0, 1e-3, 0.7
    # a second, independent RC loop gives the model a state; the rectifier itself is algebraic
    model = build(
        {"src": ("electrical.SineVoltage", {"V": V, "f": f}),
         "D": ("electrical.Diode", {"ideal": True, "Ron": Ron, "Goff": 1e-9, "Vknee": Vknee}),
         "R": ("electrical.Resistor", {"R": R}), "gnd": ("electrical.Ground",),
         "C2": ("electrical.Capacitor", {"C": 1e-3}, {"v": 1.0}), "R2": ("electrical.Resistor", {"R": 10.0})},
        [["src.p", "D.p"], ["D.n", "R.p"], ["C2.p", "R2.p"], ["R.n", "src.n", "C2.n", "R2.n", "gnd.p"]],
        t_end=0.04, interval=1e-5)
    res = simulate(model)
    vs = V * np.sin(2 * math.pi * f * res.time)
    i_ref = np.where(vs > Vknee, (vs - Vknee) / (R + Ron), vs / (R + 1e9))
    assert max_error(res["R.i"], i_ref) <= 1e-4
    assert max_error(res["C2.v"], np.exp(-res.time / 1e-2)) <= 1e-4


def test_relay_switches_at_the_thresholds():
    T = 1e-4
    model = build(
        {"u": ("signal.Sine", {"amplitude": 2.0, "f": 1.0}),
         "relay": ("signal.Hysteresis", {"uLow": -1.0, "uHigh": 1.0, "yLow": -1.0, "yHigh": 1.0, "T": T})},
        [["u.y", "relay.u"]], t_end=2.0, interval=1e-4)
    res = simulate(model)
    t, u = res.time, 2.0 * np.sin(2 * math.pi * res.time)
    ideal = np.empty_like(t)  # an instantaneous relay on the same samples
    state = -1.0
    for k, x in enumerate(u):
        state = 1.0 if x > 1.0 else (-1.0 if x < -1.0 else state)
        ideal[k] = state
    switches = t[1:][np.diff(ideal) != 0]
    assert len(switches) == 4  # on at 1/12 + k, off at 7/12 + k
    settled = np.all(np.abs(t[:, None] - switches[None, :] - T * math.log(2) / 2) > T * math.log(2) / 2 + 2e-4, axis=1)
    assert np.array_equal(res["relay.y"][settled], ideal[settled])  # the delay is at most T*ln(2)


def test_time_sources_and_integrator():
    model = build(
        {"ramp": ("signal.Ramp", {"height": 2.0, "duration": 0.5, "start_time": 0.2}),
         "table": ("signal.TunableTimeTable", {"table": [[0.0, 0.0], [0.5, 1.0], [1.0, -1.0]]}),
         "pulse": ("signal.Pulse", {"amplitude": 1.0, "width": 0.25, "period": 0.2}),
         "int": ("signal.Integrator", {"k": 3.0, "y_start": 1.0}),
         "sum": ("signal.Add", {"k1": 1.0, "k2": -2.0})},
        [["ramp.y", "sum.u1"], ["table.y", "sum.u2"], ["pulse.y", "int.u"]], t_end=1.0, interval=1e-3,
        max_step=0.01)  # below the pulse width, as the Pulse documentation asks
    res = simulate(model)
    t = res.time
    ramp = np.clip((t - 0.2) / 0.5, 0.0, 1.0) * 2.0
    table = np.interp(t, [0.0, 0.5, 1.0], [0.0, 1.0, -1.0])
    assert max_error(res["sum.y"], ramp - 2 * table) <= 1e-9
    # the integral of the pulse: 0.05 s on in every 0.2 s period
    periods = np.floor(t / 0.2 + 1e-9)
    integral = 0.05 * periods + np.clip(t - 0.2 * periods, 0.0, 0.05)
    assert max_error(res["int.y"], 1.0 + 3.0 * integral) <= 1e-4


def test_tank_filled_by_a_flow_source():
    q, A, rho, p_surf = 2e-3, 0.5, 1000.0, 1e5
    model = build(
        {"pump": ("hydraulic.FlowSource", {"q": q}),
         "tank": ("hydraulic.Tank", {"p": p_surf, "A": A, "rho": rho}, {"V": 0.0}),
         "gauge": ("hydraulic.PressureSensor",)},
        [["pump.port", "tank.port", "gauge.port"]], t_end=10.0, interval=0.01)
    res = simulate(model)
    level = q * res.time / A
    assert max_error(res["tank.level"], level) <= 1e-6
    assert max_error(res["gauge.y"], p_surf + rho * 9.80665 * level) <= 1e-6


def test_volume_discharging_through_an_orifice_follows_the_turbulent_law():
    """dp/dt = -(K/V)*k*sqrt(p): sqrt(p) falls linearly until the laminar region near zero."""
    V, K, Cd, A, rho, p0 = 1e-3, 1.5e9, 0.7, 1e-7, 850.0, 1e7
    k = Cd * A * math.sqrt(2 / rho)
    t_empty = 2 * V * math.sqrt(p0) / (K * k)
    model = build(
        {"vol": ("hydraulic.Volume", {"V": V, "K": K}, {"p": p0}),
         "orifice": ("hydraulic.Orifice", {"Cd": Cd, "A": A, "rho": rho, "dp_tr": 1e3}),
         "tank": ("hydraulic.PressureSource", {"p": 0.0})},
        [["vol.port", "orifice.port_a"], ["orifice.port_b", "tank.port"]], t_end=0.5 * t_empty, interval=t_empty / 2000)
    res = simulate(model)
    ref = (math.sqrt(p0) - K * k / (2 * V) * res.time) ** 2
    # above 0.25*p0 the regularisation changes the flow by less than (dp_tr/p)^2/4 < 1e-13
    assert max_error(res["vol.p"], ref) <= 1e-4


def test_dc_motor_run_up():
    """Voltage V on armature resistance R and EMF k driving an inertia J:
    w = V/k*(1 - exp(-t/tau)) with tau = J*R/k^2; the armature current decays as V/R*exp(-t/tau)."""
    V, R, k, J = 12.0, 0.5, 0.1, 2e-3
    tau = J * R / k ** 2
    model = build(
        {"src": ("electrical.ConstantVoltage", {"V": V}), "R": ("electrical.Resistor", {"R": R}),
         "emf": ("electrical.EMF", {"k": k}), "gnd": ("electrical.Ground",),
         "J": ("rotational.Inertia", {"J": J}, {"phi": 0.0, "w": 0.0})},
        [["src.p", "R.p"], ["R.n", "emf.p"], ["emf.n", "src.n", "gnd.p"], ["emf.flange", "J.flange_a"]],
        t_end=5 * tau, interval=tau / 200)
    res = simulate(model)
    t = res.time
    assert max_error(res["J.w"], V / k * (1 - np.exp(-t / tau))) <= 1e-4
    assert max_error(res["R.i"], V / R * np.exp(-t / tau)) <= 1e-4


def test_cylinder_pushes_a_spring_through_a_resistance():
    """Massless piston (area A) fed from ps through R against a spring c:
    s = ps*A/c*(1 - exp(-t*c/(R*A^2)))."""
    ps, R, A, c = 1e6, 1e10, 1e-3, 1e5
    tau = R * A * A / c
    model = build(
        {"src": ("hydraulic.PressureSource", {"p": ps}), "R": ("hydraulic.LaminarResistance", {"R": R}),
         "cyl": ("hydraulic.Cylinder", {"A": A}), "spring": ("translational.Spring", {"c": c}),
         "wall": ("translational.Fixed",)},
        [["src.port", "R.port_a"], ["R.port_b", "cyl.port"], ["cyl.flange", "spring.flange_b"],
         ["spring.flange_a", "wall.flange"]], t_end=5 * tau, interval=tau / 200)
    res = simulate(model)
    t = res.time
    assert max_error(res["spring.s_rel"], ps * A / c * (1 - np.exp(-t / tau))) <= 1e-4
    assert max_error(res["R.q"], ps / R * np.exp(-t / tau)) <= 1e-4


def test_switch_closes_an_rc_charge():
    V, R, C, t_on = 2.0, 100.0, 1e-3, 0.05
    model = build(
        {"src": ("electrical.ConstantVoltage", {"V": V}), "sw": ("electrical.Switch", {"Ron": 1e-6, "Goff": 1e-12}),
         "cmd": ("signal.Step", {"height": 1.0, "start_time": t_on}), "R": ("electrical.Resistor", {"R": R}),
         "C": ("electrical.Capacitor", {"C": C}, {"v": 0.0}), "gnd": ("electrical.Ground",)},
        [["src.p", "sw.p"], ["sw.n", "R.p"], ["R.n", "C.p"], ["C.n", "src.n", "gnd.p"], ["cmd.y", "sw.u"]],
        t_end=0.5, interval=5e-4)
    res = simulate(model)
    t = res.time
    ref = np.where(t >= t_on, V * (1 - np.exp(-(t - t_on) / (R * C))), 0.0)
    assert max_error(res["C.v"], ref) <= 1e-4


def test_first_order_lag_limited_and_scaled():
    k, T, h = 2.0, 0.3, 1.5
    model = build(
        {"step": ("signal.Step", {"height": h}), "lag": ("signal.FirstOrder", {"k": k, "T": T}, {"y": 0.0}),
         "lim": ("signal.Limiter", {"uMax": 2.0, "uMin": -2.0}), "gain": ("signal.Gain", {"k": -0.5})},
        [["step.y", "lag.u"], ["lag.y", "lim.u"], ["lim.y", "gain.u"]], t_end=2.0, interval=1e-3)
    res = simulate(model)
    lag = k * h * (1 - np.exp(-res.time / T))
    assert max_error(res["lag.y"], lag) <= 1e-4
    assert max_error(res["gain.y"], -0.5 * np.minimum(lag, 2.0)) <= 1e-4
