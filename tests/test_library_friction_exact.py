"""Exact Coulomb friction (MSL PartialFriction: translational SupportFriction and Brake,
rotational BearingFriction, Brake and Clutch) against hand calculations: a stuck element has
exactly zero relative speed (not a creep), a sliding one the closed-form motion, and its mode
signals follow MSL's numbering (-1 backward, 0 stuck, 1 forward, 2 free)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from library_models import build, simulate

G = 9.81


def _pushed(F: float, F_c: float, peak: float = 1.0, v0: float = 0.0, m: float = 2.0, t_end: float = 1.0):
    """A mass on a support with Coulomb friction F_c (break-away peak*F_c), pushed by F."""
    return simulate(build({
        "mass": ("translational.Mass", {"m": m}, {"s": 0.0, "v": v0}),
        "fric": ("translational.SupportFriction", {"f_pos": [[0.0, F_c]], "peak": peak}),
        "push": ("translational.ConstantForce", {"F": F}),
    }, [["push.flange", "mass.flange_a"], ["mass.flange_b", "fric.flange_a"]], t_end=t_end, interval=0.01))


def test_a_force_below_static_friction_holds_the_mass_exactly():
    res = _pushed(F=3.0, F_c=5.0)
    assert np.max(np.abs(res["mass.v"])) == 0.0 and np.max(np.abs(res["mass.s"])) == 0.0
    assert np.all(res["fric.mode"] == 0.0) and np.all(res["fric.locked"] == 1.0)
    assert res["fric.f"] == pytest.approx(np.full(res.time.size, 3.0))  # the sticking force balances the push


def test_a_force_above_static_friction_slides_with_a_equal_F_minus_Fc_over_m():
    F, F_c, m = 8.0, 5.0, 2.0
    res = _pushed(F=F, F_c=F_c, m=m)
    a = (F - F_c) / m
    t = res.time
    assert res["mass.v"] == pytest.approx(a * t, abs=1e-6)
    assert res["mass.s"] == pytest.approx(0.5 * a * t * t, abs=1e-6)
    assert np.all(res["fric.mode"][t > 0.05] == 1.0)


def test_the_peak_holds_a_force_between_sliding_and_break_away_friction():
    stuck = _pushed(F=7.0, F_c=5.0, peak=1.5)  # 5 < 7 < 7.5
    assert np.max(np.abs(stuck["mass.v"])) == 0.0
    free = _pushed(F=8.0, F_c=5.0, peak=1.5, m=2.0)  # above 7.5 it breaks away and slides against 5
    assert free["mass.v"][-1] == pytest.approx((8.0 - 5.0) / 2.0 * 1.0, rel=1e-7)


def test_a_block_sliding_down_a_ramp_stops_and_sticks_where_hand_calculation_says():
    """Slope 20 deg, mu = 0.5 > tan(20 deg): the block launched downhill at 1 m/s decelerates at
    g*(mu*cos - sin), stops at t* = v0/a_dec, s* = v0^2/(2*a_dec), and stays there exactly."""
    m, theta, mu, v0 = 3.0, math.radians(20.0), 0.5, 1.0
    a_dec = G * (mu * math.cos(theta) - math.sin(theta))
    res = simulate(build({
        "block": ("translational.Mass", {"m": m}, {"s": 0.0, "v": v0}),
        "contact": ("translational.Brake", {"mu_pos": [[0.0, mu]], "fn_max": m * G * math.cos(theta)}),
        "pressed": ("signal.Constant", {"k": 1.0}),
        "gravity": ("translational.ConstantForce", {"F": m * G * math.sin(theta)}),
    }, [["gravity.flange", "block.flange_a"], ["block.flange_b", "contact.flange_a"],
        ["pressed.y", "contact.f_normalized"]], t_end=1.0, interval=0.001))
    t_stop, s_stop = v0 / a_dec, v0 * v0 / (2 * a_dec)
    stop = [e[0] for e in res.events if "False" in e[1]]
    assert stop and stop[0] == pytest.approx(t_stop, rel=1e-6)
    after = res.time > t_stop + 1e-6
    assert np.all(res["block.s"][after] == res["block.s"][after][0])  # not a creep: exactly still
    assert res["block.s"][after][0] == pytest.approx(s_stop, rel=1e-6)
    assert np.max(np.abs(res["block.v"][after])) < 1e-12
    assert np.all(res["contact.mode"][after] == 0.0) and np.all(res["contact.mode"][res.time < t_stop - 1e-6] == 1.0)
    # stuck, the contact holds the gravity component: sa is the sticking force
    assert res["contact.sa"][after] == pytest.approx(np.full(after.sum(), m * G * math.sin(theta)), rel=1e-9)


def test_a_released_brake_is_free_and_exerts_nothing():
    res = simulate(build({
        "mass": ("translational.Mass", {"m": 1.0}, {"s": 0.0, "v": -2.0}),
        "brake": ("translational.Brake", {"fn_max": 10.0}),
        "released": ("signal.Constant", {"k": 0.0}),
    }, [["mass.flange_b", "brake.flange_a"], ["released.y", "brake.f_normalized"]], t_end=0.5, interval=0.01))
    assert np.all(res["brake.mode"] == 2.0) and np.all(res["brake.f"] == 0.0)
    assert res["mass.s"] == pytest.approx(-2.0 * res.time)


def test_backward_sliding_starts_from_the_initial_speed():
    res = _pushed(F=0.0, F_c=1.0, v0=-1.0, m=1.0)  # decelerates at 1 m/s2, stops at t = 1 s
    early = res.time < 0.99
    assert np.all(res["fric.mode"][early] == -1.0)
    assert res["mass.v"][early] == pytest.approx(-1.0 + res.time[early], abs=1e-9)


def test_a_clutch_engages_and_locks_where_momentum_conservation_says():
    """Two inertias at different speeds, a clutch of constant torque T = cgeo*mu*fn: the slip
    closes at rate T*(1/J1 + 1/J2) and from then on both turn at (J1*w1 + J2*w2)/(J1 + J2)."""
    J1, J2, w1, w2, mu, fn = 1.0, 0.5, 10.0, 0.0, 0.4, 5.0
    res = simulate(build({
        "in_": ("rotational.Inertia", {"J": J1}, {"phi": 0.0, "w": w1}),
        "out": ("rotational.Inertia", {"J": J2}, {"phi": 0.0, "w": w2}),
        "clutch": ("rotational.Clutch", {"mu_pos": [[0.0, mu]], "fn_max": fn}),
        "pedal": ("signal.Constant", {"k": 1.0}),
    }, [["in_.flange_b", "clutch.flange_a"], ["clutch.flange_b", "out.flange_a"], ["pedal.y", "clutch.f_normalized"]],
        t_end=6.0, interval=0.01))
    T = mu * fn
    t_lock = (w1 - w2) / (T * (1 / J1 + 1 / J2))
    lock = [e[0] for e in res.events if "False" in e[1]]
    assert lock and lock[0] == pytest.approx(t_lock, rel=1e-6)
    after = res.time > t_lock + 1e-6
    common = (J1 * w1 + J2 * w2) / (J1 + J2)
    assert res["in_.w"][after] == pytest.approx(np.full(after.sum(), common), rel=1e-7)
    assert np.max(np.abs(res["clutch.w_rel"][after])) < 1e-12
    assert np.all(res["clutch.mode"][after] == 0.0) and np.all(res["clutch.mode"][res.time < t_lock - 1e-6] == -1.0)


@pytest.mark.parametrize("name,params", [("rotational.BearingFriction", {"tau_pos": [[0.0, 2.0]]}),
                                         ("rotational.Brake", {"mu_pos": [[0.0, 0.5]], "fn_max": 4.0})])
def test_rotational_friction_decelerates_at_its_torque_and_locks(name, params):
    res = simulate(build({
        "wheel": ("rotational.Inertia", {"J": 0.5}, {"phi": 0.0, "w": 3.0}),
        "fric": (name, params),
        "on": ("signal.Constant", {"k": 1.0}),
    }, [["wheel.flange_b", "fric.flange_a"]] + ([["on.y", "fric.f_normalized"]] if "Brake" in name else []),
        t_end=1.5, interval=0.01))
    t = res.time  # torque 2 N.m on 0.5 kg.m2: -4 rad/s2, at rest from t = 0.75 s
    assert res["wheel.w"] == pytest.approx(np.maximum(3.0 - 4.0 * t, 0.0), abs=1e-9)
    assert np.all(res["fric.mode"][t > 0.76] == 0.0)
