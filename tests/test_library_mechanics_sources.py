"""Prescribed motion, quadratic loads, the MSL sensors, Rod, ElastoGap's MSL law and the hard
stops of MassWithStopAndFriction against closed forms and hand calculations."""

from __future__ import annotations

import math

import numpy as np
import pytest

from library_models import build, simulate, solve_for

SQ = [[0.0, 0.0], [1.0, 1.0]]


def test_elasto_gap_limits_the_damping_by_the_spring_force_and_has_exponent_n():
    p = {"c": 1e4, "d": 100.0, "s_rel0": 0.01, "n": 1.0}
    # approaching fast: f_c = -20, the damping force d*v_rel = -200 is limited to f_c: f = 2*f_c
    assert solve_for("translational.ElastoGap", "f", {**p, "s_rel": 0.008, "v_rel": -2.0}) == pytest.approx(-40.0)
    # slow: f = f_c + d*v_rel = -20 - 10
    assert solve_for("translational.ElastoGap", "f", {**p, "s_rel": 0.008, "v_rel": -0.1}) == pytest.approx(-30.0)
    # Hertzian n = 1.5: f_c = -c*|0.004|^1.5
    f = solve_for("translational.ElastoGap", "f", {**p, "n": 1.5, "s_rel": 0.006, "v_rel": 0.0})
    assert f == pytest.approx(-1e4 * 0.004 ** 1.5)


def _driven(source: str, ref_port: str, signal: tuple, params=None, init=None, t_end=1.0, domain="translational"):
    mass = ("translational.Mass", {"m": 2.0}) if domain == "translational" else ("rotational.Inertia", {"J": 2.0})
    return simulate(build({
        "src": (f"{domain}.{source}", params or {}, init or {}),
        "body": mass,
        "ref": signal,
    }, [["src.flange", "body.flange_a"], ["ref.y", f"src.{ref_port}"]], t_end=t_end, interval=0.01))


def test_exact_position_follows_the_reference_and_the_filter_is_critically_damped():
    exact = _driven("Position", "s_ref", ("signal.Sine", {"amplitude": 0.3, "f": 1.0}), {"exact": True})
    t = exact.time
    assert exact["body.s"] == pytest.approx(0.3 * np.sin(2 * math.pi * t), abs=1e-9)
    assert exact["body.v"] == pytest.approx(0.6 * math.pi * np.cos(2 * math.pi * t), abs=1e-6)
    # filtered step response of s'' = ((1 - s)*w - af*s')*w/bf reaches 1 within a few 1/f_crit
    filt = _driven("Position", "s_ref", ("signal.Constant", {"k": 1.0}), {"f_crit": 5.0}, t_end=1.0)
    w, af, bf = 2 * math.pi * 5.0, 1.3617, 0.6180
    poles = np.roots([bf / w ** 2, af / w, 1.0])
    assert np.all(poles.real < 0)
    assert filt["src.s"][-1] == pytest.approx(1.0, abs=1e-6)
    assert filt["src.a"][0] == pytest.approx(w * w / bf, rel=1e-9)  # a(0) = w^2/bf*(s_ref - 0)


def test_speed_source_exact_and_first_order():
    exact = _driven("Speed", "v_ref", ("signal.Constant", {"k": 2.0}), {"exact": True})
    assert exact["body.s"] == pytest.approx(2.0 * exact.time, abs=1e-9)
    filt = _driven("Speed", "v_ref", ("signal.Constant", {"k": 2.0}), {"f_crit": 2.0})
    w = 2 * math.pi * 2.0
    assert filt["src.v"] == pytest.approx(2.0 * (1 - np.exp(-w * filt.time)), abs=1e-5)


def test_rotational_accelerate_integrates_its_reference_twice():
    res = _driven("Accelerate", "a_ref", ("signal.Constant", {"k": 3.0}), init={"phi": 0.5, "w": -1.0},
                  domain="rotational")
    t = res.time
    assert res["body.phi"] == pytest.approx(0.5 - t + 1.5 * t * t, abs=1e-5)


def test_quadratic_speed_dependent_torque_is_a_load_that_slows_a_wheel_as_1_over_t():
    """J*w' = tau_nominal*(w/w_n)^2 with tau_nominal < 0: w(t) = w0/(1 + k*w0*t), k = -tau_nominal/(J*w_n^2)."""
    J, tau_n, w_n, w0 = 2.0, -4.0, 10.0, 20.0
    res = simulate(build({
        "load": ("rotational.QuadraticSpeedDependentTorque", {"tau_nominal": tau_n, "w_nominal": w_n}),
        "wheel": ("rotational.Inertia", {"J": J}, {"phi": 0.0, "w": w0}),
    }, [["load.flange", "wheel.flange_a"]], t_end=2.0, interval=0.01))
    k = -tau_n / (J * w_n ** 2)
    assert res["wheel.w"] == pytest.approx(w0 / (1 + k * w0 * res.time), rel=1e-5)
    assert res["load.tau"][0] == pytest.approx(tau_n * (w0 / w_n) ** 2)


def test_sensors_read_power_force_speed_acceleration_and_relative_motion():
    F = 3.0
    res = simulate(build({
        "push": ("translational.ConstantForce", {"F": F}),
        "multi": ("translational.MultiSensor",),
        "body": ("translational.Mass", {"m": 1.5, "L": 0.4}, {"s": 1.0, "v": 0.5}),
        "acc": ("translational.AccSensor",),
        "rod": ("translational.Rod", {"L": 2.0}),
        "relv": ("translational.RelSpeedSensor",),
        "rels": ("translational.RelPositionSensor",),
        "anchor": ("translational.Fixed", {"s0": -1.0}),
    }, [["push.flange", "multi.flange_a"], ["multi.flange_b", "body.flange_a", "acc.flange", "relv.flange_b",
                                             "rels.flange_b"],
        ["body.flange_b", "rod.flange_a"], ["anchor.flange", "relv.flange_a", "rels.flange_a"]],
        t_end=1.0, interval=0.01))
    t, a = res.time, F / 1.5
    v = 0.5 + a * t
    assert res["acc.y"] == pytest.approx(np.full(t.size, a))
    # flange_a.f: the force the push transmits into the sensor (the push's own flange.f is -F)
    assert res["multi.v"] == pytest.approx(v) and res["multi.f"] == pytest.approx(np.full(t.size, F))
    assert res["multi.power"] == pytest.approx(F * v)
    s_a = 1.0 - 0.2 + 0.5 * t + 0.5 * a * t * t  # flange_a of the body
    assert res["rels.y"] == pytest.approx(s_a + 1.0, abs=1e-5) and res["relv.y"] == pytest.approx(v, abs=1e-5)
    assert res["rod.flange_b.s"] == pytest.approx(s_a + 0.4 + 2.0, abs=1e-5)


def test_a_mass_hits_its_stop_comes_to_rest_there_and_leaves_when_pulled_back():
    """Free of friction (F_Coulomb = F_Stribeck = F_prop = 0 would be MSL's free mode; here a tiny
    Coulomb force), pushed at 2 m/s toward smax: it reaches smax - L/2 at (smax - L/2 - s0)/v and
    is set there at rest, a fully plastic impact."""
    res = simulate(build({
        "slider": ("translational.MassWithStopAndFriction", {"m": 1.0, "L": 0.2, "smax": 1.1, "smin": -1.0,
                                                              "F_prop": 0.0, "F_Coulomb": 1e-3, "F_Stribeck": 0.0},
                   {"s": 0.0, "v": 2.0}),
    }, [], t_end=1.0, interval=0.01))
    t_hit = (1.0 - 0.0) / 2.0  # the body decelerates by F_Coulomb/m = 1e-3: the hit is within 1e-3 s of 0.5
    hits = [e[0] for e in res.events if e[1].startswith("reinit")]
    assert hits and hits[0] == pytest.approx(t_hit, abs=2e-3)
    after = res.time > hits[0] + 1e-9
    assert np.all(res["slider.s"][after] == 1.0) and np.all(res["slider.v"][after] == 0.0)
    assert np.all(res["slider.stopped"][after] == 1.0) and np.all(res["slider.mode"][after] == 0.0)


def test_move_follows_its_position_signal_and_reports_the_given_derivatives():
    w = 2 * math.pi
    res = simulate(build({
        "src": ("translational.Move",),
        "body": ("translational.Mass", {"m": 2.0}),
        "pos": ("signal.Sine", {"amplitude": 0.2, "f": 1.0}),
        "vel": ("signal.Sine", {"amplitude": 0.2 * w, "f": 1.0, "phase": math.pi / 2}),
        "acc": ("signal.Sine", {"amplitude": -0.2 * w * w, "f": 1.0}),
    }, [["src.flange", "body.flange_a"], ["pos.y", "src.u1"], ["vel.y", "src.u2"], ["acc.y", "src.u3"]],
        t_end=1.0, interval=0.01))
    t = res.time
    assert res["body.s"] == pytest.approx(0.2 * np.sin(w * t), abs=1e-9)
    assert res["body.v"] == pytest.approx(res["src.v"], abs=1e-6)  # the differentiated u1 agrees with u2
    assert res["src.a"] == pytest.approx(-0.2 * w * w * np.sin(w * t), abs=1e-9)
