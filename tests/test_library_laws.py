"""The constitutive laws and sign conventions of single components, evaluated from their
equation records (independently of the compiler) against hand calculations."""

from __future__ import annotations

import math

import numpy as np
import pytest

from library_models import evaluate, solve_for, solve_local

from sra_aug.library import registry


def test_sources_push_in_the_positive_direction():
    assert solve_local("translational.ConstantForce", {"F": 3.0, "flange.s": 0.0})["flange.f"] == pytest.approx(-3.0)
    assert solve_local("rotational.ConstantTorque", {"tau": 2.0, "flange.phi": 0.0})["flange.tau"] == pytest.approx(-2.0)
    assert solve_local("hydraulic.FlowSource", {"q": 1e-3, "port.p": 1e5})["port.q"] == pytest.approx(-1e-3)
    assert solve_local("thermal.FixedHeatFlow", {"Q_flow": 5.0, "port.T": 300.0})["port.Q_flow"] == pytest.approx(-5.0)
    assert solve_local("hydraulic.PressureSource", {"p": 2e5, "port.q": 1.0})["port.p"] == pytest.approx(2e5)
    # a current source's current leaves the source at n (MSL convention)
    cur = solve_local("electrical.ConstantCurrent", {"I": 1.5, "p.v": 1.0, "n.v": 0.0})
    assert cur["n.i"] == pytest.approx(-1.5) and cur["p.i"] == pytest.approx(1.5)


def test_step_sources_switch_at_t_start():
    for t, f in ((0.99, -1.0), (1.0, -3.0), (2.0, -3.0)):
        sol = solve_local("translational.StepForce", {"F": 2.0, "offset": 1.0, "t_start": 1.0, "flange.s": 0.0, "time": t})
        assert sol["flange.f"] == pytest.approx(f)


@pytest.mark.parametrize("type_name,known,power", [
    # lossless converters: the power flowing into all ports sums to zero
    ("electrical.EMF", {"k": 0.7, "n.v": 0.2, "p.i": 2.0, "phi": 0.3, "der(phi)": 5.0},
     lambda s: (s["p.v"] - 0.2) * 2.0 + s["flange.tau"] * 5.0),
    ("hydraulic.Cylinder", {"A": 2e-4, "port.p": 3e6, "flange.s": 0.01, "der(flange.s)": 0.2},
     lambda s: 3e6 * s["port.q"] + s["flange.f"] * 0.2),
])
def test_converters_conserve_power(type_name, known, power):
    sol = solve_local(type_name, known)
    assert abs(power(sol)) < 1e-9 * max(1.0, max(abs(v) for v in sol.values()))


def test_gear_and_wheel_conserve_power():
    # speeds from the position constraints by finite differences, torques from the equations
    def gear(phi_b):
        return solve_local("rotational.IdealGear", {"ratio": 3.0, "flange_b.phi": phi_b, "flange_a.tau": 2.0})
    a, b = gear(1.0), gear(1.0 + 1e-6)
    w_b = 1.0
    w_a = (b["flange_a.phi"] - a["flange_a.phi"]) / 1e-6
    assert w_a == pytest.approx(3.0, rel=1e-6)
    assert 2.0 * w_a + a["flange_b.tau"] * w_b == pytest.approx(0.0, abs=1e-6)

    wheel = solve_local("rotational.IdealRollingWheel", {"radius": 0.3, "flange_a.phi": 2.0, "flange_b.f": 100.0})
    assert wheel["flange_b.s"] == pytest.approx(0.6)
    # w = 1 rad/s moves the contact at 0.3 m/s: tau*w + f*v = 0
    assert wheel["flange_a.tau"] * 1.0 + 100.0 * 0.3 == pytest.approx(0.0)


def test_spring_pulls_when_stretched():
    sol = solve_local("translational.Spring", {"c": 10.0, "s_rel0": 0.5, "flange_a.s": 0.0, "flange_b.s": 0.7})
    # the spring acts on the body at flange_b with -flange_b.f: back toward flange_a
    assert -sol["flange_b.f"] == pytest.approx(-2.0)
    assert -sol["flange_a.f"] == pytest.approx(2.0)


def test_mass_obeys_newton():
    sol = solve_local("translational.Mass", {"m": 2.0, "L": 0.4, "s": 1.0, "v": 3.0, "flange_a.f": 5.0, "flange_b.f": -1.0})
    assert sol["a"] == pytest.approx(2.0)
    assert sol["der(s)"] == pytest.approx(3.0)
    assert sol["flange_a.s"] == pytest.approx(0.8) and sol["flange_b.s"] == pytest.approx(1.2)


def test_orifice_is_turbulent_above_and_laminar_below_the_transition():
    cd, area, rho, dp_tr = 0.7, 1e-6, 850.0, 1e3
    k = cd * area * math.sqrt(2.0 / rho)
    for dp in (1e4, 1e5, 1e6, 1e7):
        q = solve_for("hydraulic.Orifice", "q", {"dp": dp, "dp_tr": dp_tr})
        turbulent = k * math.sqrt(dp)
        bound = 1.0 - (1.0 + (dp_tr / dp) ** 2) ** -0.25
        assert 0.0 <= (turbulent - q) / turbulent <= bound + 1e-15
        assert solve_for("hydraulic.Orifice", "q", {"dp": -dp}) == pytest.approx(-q, rel=1e-14)
    assert (1.0 - (1.0 + 0.01) ** -0.25) < 0.0025  # the documented 0.25 % at dp = 10*dp_tr
    # laminar near zero: q/dp tends to k/sqrt(dp_tr)
    small = solve_for("hydraulic.Orifice", "q", {"dp": 1e-3, "dp_tr": dp_tr})
    assert small / 1e-3 == pytest.approx(k / math.sqrt(dp_tr), rel=1e-9)


def test_check_valve_is_continuous_at_its_cracking_pressure():
    p = {"R": 1e9, "R_leak": 1e13, "dp_open": 1e5}
    below = solve_for("hydraulic.CheckValve", "q", {**p, "dp": 1e5 * (1 - 1e-12)})
    above = solve_for("hydraulic.CheckValve", "q", {**p, "dp": 1e5 * (1 + 1e-12)})
    assert below == pytest.approx(above, rel=1e-9)
    assert solve_for("hydraulic.CheckValve", "q", {**p, "dp": -2e5}) == pytest.approx(-2e5 / 1e13)
    assert solve_for("hydraulic.CheckValve", "q", {**p, "dp": 3e5}) == pytest.approx(2e5 / 1e9 + 1e5 / 1e13)


def test_tank_pressure_is_hydrostatic():
    sol = solve_local("hydraulic.Tank", {"p": 1e5, "A": 2.0, "rho": 1000.0, "V": 3.0, "port.q": 0.0})
    assert sol["level"] == pytest.approx(1.5)
    assert sol["port.p"] == pytest.approx(1e5 + 1000.0 * 9.80665 * 1.5)


def test_exponential_diode_and_its_linear_continuation():
    ids, vt, r = 1e-6, 0.04, 1e8
    for v in (-1.0, 0.0, 0.3, 0.55):
        assert solve_for("electrical.Diode", "i", {"v": v}) == pytest.approx(ids * (math.exp(v / vt) - 1) + v / r, rel=1e-12)
    v0, h = 15 * vt, 1e-7
    left, right = (solve_for("electrical.Diode", "i", {"v": v0 + d}) for d in (-h, h))
    assert left == pytest.approx(right, rel=1e-5)
    slope_l = (solve_for("electrical.Diode", "i", {"v": v0 - h}) - solve_for("electrical.Diode", "i", {"v": v0 - 2 * h})) / h
    slope_r = (solve_for("electrical.Diode", "i", {"v": v0 + 2 * h}) - solve_for("electrical.Diode", "i", {"v": v0 + h})) / h
    assert slope_l == pytest.approx(slope_r, rel=1e-4)
    # linear, not exponential, far above: no overflow at 100 V
    assert math.isfinite(solve_for("electrical.Diode", "i", {"v": 100.0}))


def test_ideal_diode_and_switch():
    ideal = {"ideal": True}
    p = {"Ron": 0.1, "Goff": 1e-6, "Vknee": 0.6}
    assert solve_for("electrical.Diode", "i", {**p, "v": 1.6}, ideal) == pytest.approx(10.0 + 0.6e-6)
    assert solve_for("electrical.Diode", "i", {**p, "v": -5.0}, ideal) == pytest.approx(-5e-6)
    assert solve_for("electrical.Diode", "i", {**p, "v": 0.6}, ideal) == pytest.approx(0.6e-6)
    sw = {"Ron": 0.01, "Goff": 1e-6, "v": 2.0}
    assert solve_for("electrical.Switch", "i", {**sw, "u": 1.0}) == pytest.approx(200.0)
    assert solve_for("electrical.Switch", "i", {**sw, "u": 0.0}) == pytest.approx(2e-6)


@pytest.mark.parametrize("type_name,structural", [("electrical.Diode", {"ideal": True}), ("electrical.IdealDiode", None)])
def test_ideal_diode_conducts_the_blocking_current_at_the_knee(type_name, structural):
    """MSL's ideal diode is continuous at v = Vknee: conducting i = (v - Vknee)/Ron + Goff*Vknee
    (Ron = 1, Goff = 0.1, Vknee = 0.6 make the Goff*Vknee term 6 % of the current at v = 1.6)."""
    p = {"Ron": 1.0, "Goff": 0.1, "Vknee": 0.6}
    for v, i in ((1.6, 1.0 + 0.06), (0.8, 0.2 + 0.06), (0.3, 0.03), (-2.0, -0.2)):
        guess = {"s": v - 0.6 if v > 0.6 else v}
        got = solve_local(type_name, {**p, "v": v, "n.v": 0.0}, structural, guess=guess)["i"]
        assert got == pytest.approx(i, rel=1e-9), v


@pytest.mark.parametrize("f_applied", [0.1, 0.5, 0.99, -0.7])
def test_sticking_friction_creeps_slower_than_v_eps(f_applied):
    """Below the Coulomb force the regularised friction holds: |v_rel| <= v_eps*|f|/F_Coulomb."""
    v_eps, f_c = 1e-4, 1.0
    v = solve_local("translational.Friction",
                    {"F_Coulomb": f_c, "F_prop": 0.0, "v_eps": v_eps, "s_rel": 0.0, "flange_a.s": 0.0,
                     "flange_b.f": f_applied}, guess={"v_rel": 0.0})["v_rel"]
    assert abs(v) <= v_eps * abs(f_applied) / f_c * (1 + 1e-9)
    assert np.sign(v) == np.sign(f_applied)


def test_sliding_friction_is_coulomb_plus_viscous():
    for v in (0.5, -2.0):
        f = solve_for("translational.Friction", "f", {"F_Coulomb": 3.0, "F_prop": 2.0, "v_eps": 1e-4, "v_rel": v})
        assert f == pytest.approx(3.0 * math.copysign(1, v) + 2.0 * v)


def test_brake_torque_from_normal_force():
    p = {"mu": 0.4, "r_eff": 0.15, "w_eps": 1e-3}
    tau = solve_for("rotational.RegularisedBrake", "tau", {**p, "u": 1000.0, "w_rel": 2.0})
    assert tau == pytest.approx(0.4 * 0.15 * 2 * 1000.0)
    assert solve_for("rotational.RegularisedBrake", "tau", {**p, "u": 1000.0, "w_rel": 2.0}, {"nSurfaces": 4}) == pytest.approx(2 * tau)
    assert solve_for("rotational.RegularisedBrake", "tau", {**p, "u": -50.0, "w_rel": 2.0}) == 0.0  # pads cannot pull


def test_elasto_gap_only_pushes():
    p = {"c": 1e4, "d": 100.0, "s_rel0": 0.01}
    assert solve_for("translational.ElastoGap", "f", {**p, "s_rel": 0.02, "v_rel": -1.0}) == 0.0
    assert solve_for("translational.ElastoGap", "f", {**p, "s_rel": 0.005, "v_rel": 0.0}) == pytest.approx(-50.0)
    # separating fast: the damper would pull, the contact force is clipped at zero
    assert solve_for("translational.ElastoGap", "f", {**p, "s_rel": 0.009, "v_rel": 1.0}) == 0.0


def test_pulse_matches_the_modulo_definition():
    amp, width, period, t0 = 2.0, 0.3, 0.4, 0.1
    for t in np.linspace(0.0, 3.0, 601):
        y = solve_for("signal.Pulse", "y", {"amplitude": amp, "width": width, "period": period,
                                            "offset": 0.5, "start_time": t0, "time": float(t)})
        phase = ((t - t0) % period) / period
        on = t >= t0 and 1e-9 < phase < width - 1e-9
        edge = min(phase, abs(phase - width), 1 - phase) < 1e-9
        if not edge:
            assert y == pytest.approx(0.5 + (amp if on else 0.0))


def test_ramp_sine_step_sources():
    p = {"height": 2.0, "duration": 0.5, "offset": 1.0, "start_time": 1.0}
    for t, y in ((0.5, 1.0), (1.25, 2.0), (1.5, 3.0), (4.0, 3.0)):
        assert solve_for("signal.Ramp", "y", {**p, "time": t}) == pytest.approx(y)
    s = {"amplitude": 3.0, "f": 2.0, "phase": 0.4, "offset": -1.0, "start_time": 0.5}
    for t in (0.2, 0.7, 1.3):
        want = -1.0 + (3.0 * math.sin(2 * math.pi * 2.0 * (t - 0.5) + 0.4) if t >= 0.5 else 0.0)
        assert solve_for("signal.Sine", "y", {**s, "time": t}) == pytest.approx(want)


def test_limiter_and_dead_zone_against_numpy():
    u = np.linspace(-3, 3, 61)
    lim = [solve_for("signal.Limiter", "y", {"uMax": 1.5, "uMin": -0.5, "u": float(x)}) for x in u]
    assert np.allclose(lim, np.clip(u, -0.5, 1.5))
    dz = [solve_for("signal.DeadZone", "y", {"uMax": 1.0, "uMin": -2.0, "u": float(x)}) for x in u]
    assert np.allclose(dz, u - np.clip(u, -2.0, 1.0))


def test_hysteresis_holds_its_state_between_the_thresholds():
    p = {"uLow": -1.0, "uHigh": 1.0, "T": 1e-3, "yLow": -5.0, "yHigh": 5.0}
    for x in (0.0, 0.3, 0.7, 1.0):
        assert solve_for("signal.Hysteresis", "der(x)", {**p, "u": 0.2, "x": x}) == 0.0
        assert solve_for("signal.Hysteresis", "y", {**p, "u": 0.2, "x": x}) == (5.0 if x > 0.5 else -5.0)
    assert solve_for("signal.Hysteresis", "der(x)", {**p, "u": 1.5, "x": 0.0}) == pytest.approx(1e3)
    assert solve_for("signal.Hysteresis", "der(x)", {**p, "u": -1.5, "x": 1.0}) == pytest.approx(-1e3)
    # from x = 0 the relaxation x = 1 - exp(-t/T) passes 0.5 at T*ln(2): the documented delay bound
    assert 1 - math.exp(-math.log(2)) == pytest.approx(0.5)


def test_pid_parts():
    sol = solve_local("signal.PID", {"k": 2.0, "Ti": 0.5, "Td": 0.1, "Nd": 10.0, "u": 1.0, "x_I": 0.3, "x_D": 0.2})
    assert sol["y"] == pytest.approx(2.0 * (1.0 + 0.3 + 10.0 * (1.0 - 0.2)))
    assert sol["der(x_I)"] == pytest.approx(2.0)
    assert sol["der(x_D)"] == pytest.approx((1.0 - 0.2) / 0.01)


def test_table_block_interpolates_its_own_table():
    (eq,) = registry()["signal.Table1D"].equations("X")
    tab = np.array([[0.0, 1.0], [2.0, 5.0], [3.0, 5.0]])
    for u, y in ((1.0, 3.0), (-1.0, 1.0), (10.0, 5.0)):
        assert evaluate(eq, {"X.u": u, "X.y": y}, {"X.table": tab}) == pytest.approx(0.0)
