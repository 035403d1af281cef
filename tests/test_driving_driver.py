"""Drivers keep the car on a straight line, on the ISO 4138 circle and through the ISO 3888-1 cones."""

import math

import numpy as np
import pytest

from driving_numeric import closed_loop, driver_params, vehicle_params
from sra_aug.library.driving import checks, driver, maneuvers


def test_donges_driver_returns_to_a_straight_line_from_an_offset():
    p, d = vehicle_params(), driver_params(v_entry=20.0)
    t = np.linspace(0.0, 8.0, 801)
    sol, ix = closed_loop(p, d, maneuvers.straight(), 20.0, 8.0, start={"y": 0.5}, t_eval=t)
    y = sol.y[ix["y"]]
    assert np.abs(y).max() <= 0.5 + 1e-6  # no overshoot beyond the initial offset
    assert np.abs(y[t > 5.0]).max() < 0.05
    assert sol.y[ix["vx"], -1] == pytest.approx(20.0, abs=0.3)  # speed held


def test_donges_driver_holds_the_iso4138_circle():
    radius, v = 40.0, 12.0
    p, d = vehicle_params(), driver_params(v_entry=v)
    t = np.linspace(0.0, 10.0, 1001)
    sol, ix = closed_loop(p, d, maneuvers.iso4138(radius), v, 10.0, t_eval=t)
    x, y = sol.y[ix["x"]], sol.y[ix["y"]]
    offset = radius - np.hypot(x, y - radius)
    # bounded: the proportional offset feedback balances the heading feedback on the body slip angle
    assert np.abs(offset).max() < 0.35
    late = t > 5.0
    assert np.ptp(offset[late]) < 0.02
    assert sol.y[ix["yaw_rate"], late].mean() == pytest.approx(v / radius, rel=0.02)


def test_pure_pursuit_steers_onto_the_target_circle():
    # on the path, heading along it: the command is the path's own curvature times the steering gain
    d = driver_params(v_entry=10.0, L_min=3.0)
    circle = maneuvers.iso4138(40.0)
    view = type("Q", (), {"x": 0.0, "y": 0.0, "yaw": 0.0, "v": 10.0, "curvature": 0.0})
    delta = driver.pure_pursuit_command(d, circle, view)
    assert delta == pytest.approx(driver.steering_gain(d, 10.0) / 40.0, rel=1e-9)
    # left of a straight path it steers right
    view.y = 0.5
    assert driver.pure_pursuit_command(d, maneuvers.straight(), view) < 0


def _dlc(mu):
    p = vehicle_params(mu=mu)
    d = driver_params(s_brake=60.0, decel=6.0, v_end=8.0)
    track = maneuvers.iso3888_1(p.width)
    sol, ix = closed_loop(p, d, track, 80 / 3.6, 9.0, t_eval=np.linspace(0.0, 9.0, 1801))
    x, y, yaw = sol.y[ix["x"]], sol.y[ix["y"]], sol.y[ix["yaw"]]
    margin = checks.corners_margin(track, checks.body_corners(x, y, yaw, 2.0, 2.5, p.width))
    return margin[x < track.length], sol, ix


def test_nominal_car_passes_the_double_lane_change():
    # (that the slippery car, mu = 0.5, does not is checked on the compiled study model)
    margin, sol, ix = _dlc(1.0)
    assert margin.min() > 0.0
    assert sol.y[ix["x"], -1] > 125.0
    v = np.hypot(sol.y[ix["vx"]], sol.y[ix["vy"]])
    assert v[0] == pytest.approx(22.2, abs=0.1) and v.min() < 9.0  # braking inside the maneuver


def test_speed_control_pedals_stay_in_range():
    d = driver_params(v_entry=20.0, s_brake=0.0, decel=4.0)
    for v in (0.0, 10.0, 30.0, 60.0):
        gas, brake = driver.speed_control(d, v, 30.0)
        assert 0.0 <= gas <= 1.0 and 0.0 <= brake <= 1.0
        assert gas == 0.0 or brake == 0.0
    assert driver.speed_control(d, 60.0, 30.0) == (0.0, 1.0)


def test_donges_driver_passes_the_iso3888_2_obstacle_avoidance_at_50_kmh():
    p, d = vehicle_params(), driver_params(v_entry=50 / 3.6, blend=3.0)
    track = maneuvers.iso3888_2(p.width, 3.0)
    sol, ix = closed_loop(p, d, track, 50 / 3.6, 5.0, t_eval=np.linspace(0.0, 5.0, 1001))
    x, y, yaw = sol.y[ix["x"]], sol.y[ix["y"]], sol.y[ix["yaw"]]
    margin = checks.corners_margin(track, checks.body_corners(x, y, yaw, 2.0, 2.5, p.width))
    assert x[-1] > track.length
    assert margin[x < track.length].min() > 0.0


def _pursuit(**overrides):
    values = {p.name: p.default for p in driver.PurePursuitDriver.parameters if not p.structural and p.kind != "table"}
    values.update(overrides)
    return type("D", (), values)


def test_pure_pursuit_target_lies_on_the_path_at_the_look_ahead_distance():
    track = maneuvers.iso3888_1(1.61, blend=5.0, ramp="cosine")
    for x in (12.0, 25.0, 40.0, 70.0, 90.0):
        ya = float(track.y(x)) - 0.3
        xt, yt = driver.target_on_path(track, x, ya, 8.0)
        assert yt == pytest.approx(float(track.y(xt)), abs=1e-12)
        assert math.hypot(xt - x, yt - ya) == pytest.approx(8.0, abs=1e-3)


def test_pure_pursuit_from_the_rear_axle_on_a_circle_steers_the_kinematic_angle():
    # rear axle on the circle, heading along its tangent: the chord to the target subtends the
    # angle a with 2*sin(a)/L = 1/R, so the road-wheel angle is wheelbase/R (K_us = 0)
    radius = 40.0
    d = _pursuit(l_rear=1.4, wheelbase=2.6, K_us=0.0, L_min=3.0, T_preview=0.3)
    view = type("Q", (), {"x": 1.4, "y": 0.0, "yaw": 0.0, "v": 20.0, "curvature": 0.0})
    circle = maneuvers.iso4138(radius)
    delta = driver.pure_pursuit_command(d, circle, view, aim="rear_axle", lookahead="max")
    # the target is 6 m of arc ahead: the chord's angle is half the arc's, sin(3/40)*2/chord
    chord = 2 * radius * math.sin(6.0 / (2 * radius))
    assert delta == pytest.approx(2.6 * 2 * math.sin(6.0 / (2 * radius)) / chord, rel=1e-9)
    assert delta == pytest.approx(2.6 / radius, rel=1e-9)


def test_look_ahead_is_the_sum_or_the_larger_of_l_min_and_t_v():
    d = _pursuit(L_min=3.0, T_preview=0.3)
    assert driver.look_ahead(d, "sum", 20.0) == pytest.approx(9.0)
    assert driver.look_ahead(d, "max", 20.0) == pytest.approx(6.0)
    assert driver.look_ahead(d, "max", 5.0) == pytest.approx(3.0)
    with pytest.raises(ValueError, match="known: sum, max"):
        driver.look_ahead(d, "min", 5.0)
    front = driver.aim_point(_pursuit(l_rear=1.4, wheelbase=2.6), "front_axle", 0.0, 0.0, math.pi / 2)
    assert front == pytest.approx((0.0, 1.2))


def test_half_cosine_ramps_of_the_reference_track():
    track = maneuvers.iso3888_1(1.61, blend=5.0, ramp="cosine")
    (first, second) = track.transitions
    assert (first.x_start, first.x_start + first.length) == (10.0, 50.0)
    assert (second.x_start, second.x_start + second.length) == (65.0, 100.0)
    x = np.linspace(10.0, 50.0, 9)
    y0, y1 = track.gates[0].centre, track.gates[1].centre
    assert track.y(x) == pytest.approx(y0 + (y1 - y0) * 0.5 * (1 - np.cos(np.pi * (x - 10.0) / 40.0)), abs=1e-12)
    assert track.slope(np.array([10.0, 50.0])) == pytest.approx([0.0, 0.0], abs=1e-12)
    assert track.second(np.array([5.0, 55.0])) == pytest.approx([0.0, 0.0], abs=1e-12)  # straight outside
