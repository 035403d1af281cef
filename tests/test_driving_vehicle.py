"""Two-track vehicle laws against the linear single-track model and braking closed forms.

These tests integrate the library's laws numerically (tests/driving_numeric.py), independent of
the equation compiler; tests/test_driving_compiled.py checks the compiled component against them.
"""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from driving_numeric import simulate_vehicle, vehicle_params
from sra_aug.library.driving import tyre, vehicle

G = vehicle.GRAVITY


def linear_single_track(p, v, delta):
    """Steady-state yaw rate and lateral acceleration of the linear single-track model."""
    wheelbase = p.a + p.b
    road = tyre.ROADS["dry"]

    def axle(load):  # two tyres at half the axle's static load: the tyre's slope at zero slip
        return 2.0 * tyre.slope_at_zero(road.B, road.C, tyre.peak_force(0.5 * load, road, p.mu, p.p_Dz, p.Fz_nom))

    c_f, c_r = axle(p.m * G * p.b / wheelbase), axle(p.m * G * p.a / wheelbase)
    k_us = p.m / wheelbase * (p.b / c_f - p.a / c_r)
    r = v * delta / (wheelbase + k_us * v * v)
    return r, v * r, k_us


def _hold_speed(v_target, gain=3000.0):
    def hub(t, q, ze):
        tau = gain * (v_target - q.vx)
        return {"fl": 0.0, "fr": 0.0, "rl": tau, "rr": tau}
    return hub


@pytest.mark.parametrize("v, steer", [(15.0, 0.4), (25.0, 0.2)])
def test_steady_state_cornering_matches_the_linear_single_track_model(v, steer):
    p = vehicle_params(Cw=0.0, f_roll=0.0)
    sol, ix = simulate_vehicle(p, _hold_speed(v), lambda t, q, ze: steer, v, 6.0)
    z = sol.y[:, -1]
    vx, vy, r = z[ix["vx"]], z[ix["vy"]], z[ix["yaw_rate"]]
    assert abs(sol.y[ix["yaw_rate"], -50:] - r).max() < 1e-4 * abs(r)  # settled
    speed = math.hypot(vx, vy)
    r_lin, ay_lin, k_us = linear_single_track(p, speed, steer / p.i_steer)
    assert k_us > 0  # the front-heavy compact car understeers
    assert r == pytest.approx(r_lin, rel=0.05)
    assert speed * r == pytest.approx(ay_lin, rel=0.05)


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


def test_one_sided_brake_yaws_toward_the_braked_side():
    p = vehicle_params()
    sol, ix = simulate_vehicle(p, _constant_brake({"fl": 700.0, "rl": 300.0}), lambda t, q, ze: 0.0, 100 / 3.6, 3.0)
    assert sol.y[ix["yaw"], -1] > 0.01  # left wheels braked: the car turns left (positive yaw)
    assert sol.y[ix["y"], -1] > 0.0


def test_load_transfer_conserves_the_total_load_and_shifts_it_forward_when_braking():
    p = vehicle_params()
    static = vehicle.normal_loads(p, 0.0, 0.0)
    assert sum(static.values()) == pytest.approx(p.m * G)
    braking = vehicle.normal_loads(p, -5.0, 3.0)
    assert sum(braking.values()) == pytest.approx(p.m * G)
    front_gain = braking["fl"] + braking["fr"] - static["fl"] - static["fr"]
    assert front_gain == pytest.approx(p.m * 5.0 * p.h_cg / (p.a + p.b))
    assert braking["fr"] > braking["fl"]  # turning left loads the right wheels


def test_static_axle_loads_from_the_cg_position():
    p = vehicle_params()
    loads = vehicle.normal_loads(p, 0.0, 0.0)
    # by hand: m*g = 1093.3 * 9.80665 = 10721.61 N, front share b/L = 1.422/2.578, rear a/L = 1.156/2.578
    assert loads["fl"] == pytest.approx(10721.61 * 1.422 / 2.578 / 2, rel=1e-6)
    assert loads["rr"] == pytest.approx(10721.61 * 1.156 / 2.578 / 2, rel=1e-6)


def test_lateral_load_transfer_per_axle():
    p = vehicle_params()
    static, turning = vehicle.normal_loads(p, 0.0, 0.0), vehicle.normal_loads(p, 0.0, 4.0)
    # each axle carries its static share of m*ay (front b/L), lifted over the track: dFz = F_y,axle*h/track
    front = 1093.3 * 4.0 * 1.422 / 2.578 * 0.575 / 1.387
    assert turning["fr"] - static["fr"] == pytest.approx(front, rel=1e-6)
    assert static["fl"] - turning["fl"] == pytest.approx(front, rel=1e-6)


def test_air_drag_decelerates_a_free_rolling_car():
    p = vehicle_params(f_roll=0.0)
    v = 100 / 3.6
    q = SimpleNamespace(vx=v, vy=0.0, yaw=0.0, yaw_rate=0.0, ax_load=0.0, ay_load=0.0,
                        w={w: v / p.R_wheel for w in vehicle.WHEELS})
    out = vehicle.two_track(p, tyre.ROADS["dry"], q, 0.0, {w: 0.0 for w in vehicle.WHEELS})
    # by hand: rho/2*Cw*A*v^2 = 0.6 * 0.3 * 2.0 m2 * 771.605 = 277.778 N on 1093.3 kg
    assert out.ax == pytest.approx(-277.778 / 1093.3, rel=1e-5)
    assert all(abs(k) < 1e-12 for k in out.kappa.values())
