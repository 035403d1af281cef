"""Two-track vehicle laws against the linear single-track model, braking closed forms and statics.

These tests integrate the library's laws numerically (tests/driving_numeric.py), independent of
the equation compiler; tests/test_driving_compiled.py checks the compiled component against them.
"""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from driving_numeric import CONFIG, simulate_vehicle, vehicle_params
from sra_aug.library.driving import suspension, vehicle

G = vehicle.GRAVITY


def axle_cornering_stiffness(p, wheels, load):
    """dFy/dalpha at zero slip of an axle's two tyres at half its static load each (central difference)."""
    h = 1e-6
    total = 0.0
    for w in wheels:
        up = vehicle.tyre_forces(p, CONFIG, w, 0.0, h, 0.5 * load)[1]
        down = vehicle.tyre_forces(p, CONFIG, w, 0.0, -h, 0.5 * load)[1]
        total += (up - down) / (2 * h)
    return total


def linear_single_track(p, v):
    """Steady-state yaw-rate gain r/delta of the linear single-track model with the same axle stiffnesses."""
    wheelbase = p.a + p.b
    c_f = axle_cornering_stiffness(p, ("fl", "fr"), p.m * G * p.b / wheelbase)
    c_r = axle_cornering_stiffness(p, ("rl", "rr"), p.m * G * p.a / wheelbase)
    k_us = p.m / wheelbase * (p.b / c_f - p.a / c_r)
    return v / (wheelbase + k_us * v * v), k_us


def _hold_speed(v_target, gain=3000.0):
    def hub(t, q, ze):
        tau = gain * (v_target - q.vx)
        return {"fl": 0.0, "fr": 0.0, "rl": tau, "rr": tau}
    return hub


@pytest.mark.parametrize("kmh", [40.0, 80.0, 120.0])
def test_steady_state_yaw_rate_gain_is_the_linear_single_track_gain(kmh):
    v = kmh / 3.6
    # no roll camber: the single-track model has no roll (with it, the camber thrust per roll
    # angle would add to each axle's cornering stiffness)
    p = vehicle_params(Cw=0.0, f_roll=0.0, camber_f=0.0, camber_r=0.0)
    gain, k_us = linear_single_track(p, v)
    assert k_us > 0  # the front-heavy compact car understeers
    delta = 1.0 / (v * gain * v)  # a_y = v*r = v^2*gain*delta = 1 m/s2
    sol, ix = simulate_vehicle(p, _hold_speed(v), lambda t, q, ze: delta * p.i_steer, v, 8.0)
    r = sol.y[ix["yaw_rate"], -1]
    assert abs(sol.y[ix["yaw_rate"], -50:] - r).max() < 1e-4 * abs(r)  # settled
    speed = math.hypot(sol.y[ix["vx"], -1], sol.y[ix["vy"], -1])
    assert speed * r < 2.0
    assert r / delta == pytest.approx(linear_single_track(p, speed)[0], rel=0.02)


def _constant_brake(torques):
    def hub(t, q, ze):
        return {w: -torques.get(w, 0.0) * np.clip(q.w[w] / 0.5, -1.0, 1.0) for w in vehicle.WHEELS}
    return hub


def test_straight_stop_from_100_kmh_matches_v2_over_2a():
    p = vehicle_params(Cw=0.0, f_roll=0.0)
    torques = {"fl": 700.0, "fr": 700.0, "rl": 300.0, "rr": 300.0}
    v0 = 100 / 3.6
    t = np.linspace(0.0, 8.0, 8001)
    sol, ix = simulate_vehicle(p, _constant_brake(torques), lambda t, q, ze: 0.0, v0, 8.0, t_eval=t)
    # the brakes also decelerate the wheels' spin: sum(T)/R = (m + 4*J/R^2) * a
    a = sum(torques.values()) / p.R_wheel / (p.m + 4 * p.J_wheel / p.R_wheel**2)
    vx = sol.y[ix["vx"]]
    stop = np.argmax(vx < 0.05)
    assert stop > 0
    assert sol.y[ix["x"], stop] == pytest.approx(v0**2 / (2 * a), rel=0.03)
    assert t[stop] == pytest.approx(v0 / a, rel=0.03)
    mid = (vx < 0.8 * v0) & (vx > 0.2 * v0)
    decel = -np.gradient(vx, t)[mid]
    assert decel.mean() == pytest.approx(a, rel=0.03)
    assert np.abs(sol.y[ix["y"]]).max() < 0.1
    # braking pitches the nose down: steady pitch = m*a*h / (pitch stiffness 2*(k_f*a^2 + k_r*b^2) - m*g*h)
    k_pitch = 2 * (p.k_fl * p.a**2 + p.k_rl * p.b**2) - p.m * G * p.h_cg
    steady = sol.y[ix["pitch"]][mid & (t > 1.5)]
    assert steady.mean() == pytest.approx(p.m * a * p.h_cg / k_pitch, rel=0.03)


def test_one_sided_brake_yaws_toward_the_braked_side():
    p = vehicle_params()
    sol, ix = simulate_vehicle(p, _constant_brake({"fl": 700.0, "rl": 300.0}), lambda t, q, ze: 0.0, 100 / 3.6, 3.0)
    assert sol.y[ix["yaw"], -1] > 0.01  # left wheels braked: the car turns left (positive yaw)
    assert sol.y[ix["y"], -1] > 0.0


def _body(**states):
    base = dict(z=0.0, vz=0.0, roll=0.0, roll_rate=0.0, pitch=0.0, pitch_rate=0.0)
    base.update(states)
    return SimpleNamespace(**base)


def _loads(p, kinds=("independent", "independent"), **states):
    g = suspension.mass_geometry(p)
    axles = suspension.axle_geometry(p, g, {"f": kinds[0], "r": kinds[1]})
    return suspension.suspension_forces(p, g, axles, _body(**states)), g, axles


def test_static_axle_loads_from_the_cg_position():
    p = vehicle_params()
    s, _, _ = _loads(p)
    # by hand: m*g = 1093.3 * 9.80665 = 10721.61 N, front share b/L = 1.422/2.578, rear a/L = 1.156/2.578
    assert s.fz["fl"] == pytest.approx(10721.61 * 1.422 / 2.578 / 2, rel=1e-6)
    assert s.fz["rr"] == pytest.approx(10721.61 * 1.156 / 2.578 / 2, rel=1e-6)
    assert s.heave == pytest.approx(p.m * G) and abs(s.roll) < 1e-9 and abs(s.pitch) < 1e-9


def test_a_load_mass_adds_mass_moves_the_cg_and_adds_inertia():
    p = vehicle_params(m_load=100.0, x_load=-1.5, y_load=0.4, h_load=0.8)
    g = suspension.mass_geometry(p)
    assert g.m == pytest.approx(1193.3)
    assert g.x_c == pytest.approx(-150.0 / 1193.3)
    assert g.y_c == pytest.approx(40.0 / 1193.3)
    assert g.h == pytest.approx((1093.3 * 0.575 + 100 * 0.8) / 1193.3)
    # parallel axes: Iz about the new CG = Iz + sum m_k*d_k^2 of both masses to it
    iz = 1791.6 + 1093.3 * (g.x_c**2 + g.y_c**2) + 100 * ((-1.5 - g.x_c) ** 2 + (0.4 - g.y_c) ** 2)
    assert g.Iz == pytest.approx(iz)
    ix = 207.3 + 1093.3 * (g.y_c**2 + (0.575 - g.h) ** 2) + 100 * ((0.4 - g.y_c) ** 2 + (0.8 - g.h) ** 2)
    assert g.Ix == pytest.approx(ix)
    s, _, _ = _loads(p)  # static equilibrium with the loads: total weight, no moment about the new CG
    assert sum(s.fz.values()) == pytest.approx(g.m * G)
    assert abs(s.roll) < 1e-9 and abs(s.pitch) < 1e-9
    assert s.fz["rl"] > s.fz["rr"]  # the load sits left of the centre line


def test_roll_stiffness_of_springs_and_anti_roll_bars():
    p = vehicle_params()
    roll = 0.01
    s, _, axles = _loads(p, roll=roll)
    expected = 0.5 * p.k_fl * p.track_f**2 + p.k_arb_f + 0.5 * p.k_rl * p.track_r**2 + p.k_arb_r
    assert -s.roll / roll == pytest.approx(expected, rel=1e-9)
    assert s.fz["fl"] < s.fz["fr"]  # left side up: the left wheels unload
    front = s.fz["fr"] - s.fz["fl"]
    assert front / 2 * p.track_f == pytest.approx((0.5 * p.k_fl * p.track_f**2 + p.k_arb_f) * roll, rel=1e-9)


def test_rigid_axle_springs_at_the_spring_track_give_less_roll_stiffness():
    p = vehicle_params(spring_track_r=1.0, k_arb_r=0.0)
    roll = 0.01
    indep, _, _ = _loads(p, roll=roll)
    rigid, _, _ = _loads(p, ("independent", "rigid"), roll=roll)
    front = 0.5 * p.k_fl * p.track_f**2 + p.k_arb_f
    assert -rigid.roll / roll == pytest.approx(front + 0.5 * p.k_rl * 1.0**2, rel=1e-9)
    # the beam carries the spring moment to the wheels: dFz = k*(s/2)*roll*s / t per side
    d_rigid = 0.5 * (rigid.fz["rr"] - rigid.fz["rl"])
    assert d_rigid == pytest.approx(p.k_rl * 0.5 * roll * 1.0 * 1.0 / p.track_r, rel=1e-9)
    assert -indep.roll > -rigid.roll


def test_steady_cornering_roll_angle_and_load_transfer():
    p = vehicle_params(Cw=0.0, f_roll=0.0, camber_f=0.0, camber_r=0.0)
    v, steer = 20.0, 0.3
    sol, ix = simulate_vehicle(p, _hold_speed(v), lambda t, q, ze: steer, v, 6.0)
    z = sol.y[:, -1]
    ay = z[ix["vx"]] * z[ix["yaw_rate"]]
    k_roll = 0.5 * p.k_fl * p.track_f**2 + p.k_arb_f + 0.5 * p.k_rl * p.track_r**2 + p.k_arb_r
    assert z[ix["roll"]] == pytest.approx(p.m * ay * p.h_cg / (k_roll - p.m * G * p.h_cg), rel=0.02)


def test_air_drag_decelerates_a_free_rolling_car():
    p = vehicle_params(f_roll=0.0)
    v = 100 / 3.6
    q = SimpleNamespace(**{k: 0.0 for k in vehicle.STATES}, w={w: v / p.R_wheel for w in vehicle.WHEELS})
    q.vx = v
    out = vehicle.two_track(p, CONFIG, q, {"fl": 0.0, "fr": 0.0}, {w: 0.0 for w in vehicle.WHEELS}, 0.0)
    # by hand: rho/2*Cw*A*v^2 = 0.6 * 0.3 * 2.0 m2 * 771.605 = 277.778 N on 1093.3 kg, less what the
    # tyres push at zero slip (MF horizontal and vertical shifts PHX1, PVX1 of the CommonRoad tyre)
    shift = sum(vehicle.tyre_forces(p, CONFIG, w, 0.0, 0.0, out.fz[w])[0] for w in vehicle.WHEELS)
    assert 0.0 < shift < 400.0
    assert out.ax == pytest.approx((shift - 0.6 * 0.3 * 2.0 * v * v) / 1093.3, rel=1e-9)
    assert all(abs(k) < 1e-12 for k in out.kappa.values())
    assert out.dvz == pytest.approx(0.0, abs=1e-12)  # in static equilibrium


def test_mount_torque_rolls_a_longitudinal_engine_car_and_pitches_a_transverse_one():
    p = vehicle_params()
    q = SimpleNamespace(**{k: 0.0 for k in vehicle.STATES}, w={w: 0.0 for w in vehicle.WHEELS})
    zero = {w: 0.0 for w in vehicle.WHEELS}
    angles = {"fl": 0.0, "fr": 0.0}
    longitudinal = SimpleNamespace(**{**vars(CONFIG), "engine": "longitudinal"})
    base = vehicle.two_track(p, CONFIG, q, angles, zero, 0.0)
    lon = vehicle.two_track(p, longitudinal, q, angles, zero, 200.0)
    trans = vehicle.two_track(p, CONFIG, q, angles, zero, 200.0)
    assert lon.droll_rate - base.droll_rate == pytest.approx(200.0 / p.Ix)
    assert lon.dpitch_rate == pytest.approx(base.dpitch_rate, abs=1e-12)
    assert trans.dpitch_rate - base.dpitch_rate == pytest.approx(200.0 / p.Iy)
    assert trans.droll_rate == pytest.approx(base.droll_rate, abs=1e-12)
