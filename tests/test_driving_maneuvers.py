"""Maneuver geometry: ISO 3888 gates against the standard's table, path continuity, corridors."""

import math

import numpy as np
import pytest

from sra_aug import expr as ex
from sra_aug.library.driving import maneuvers


@pytest.mark.parametrize("w", [1.61, 1.844])
def test_iso3888_1_gates_match_the_table(w):
    tr = maneuvers.iso3888_1(w)
    # (start, end, width) of lanes 1, 3 and 5-6 (sections 15/30/25/25/15/15 m)
    expected = [(0.0, 15.0, 1.1 * w + 0.25), (45.0, 70.0, 1.2 * w + 0.25), (95.0, 125.0, 1.3 * w + 0.25)]
    assert [(g.x_start, g.x_end) for g in tr.gates] == [(a, b) for a, b, _ in expected]
    for g, (_, _, width) in zip(tr.gates, expected):
        assert g.width == pytest.approx(width, abs=1e-12)
    lane1, lane3, lane5 = tr.gates
    assert lane3.right - lane1.right == pytest.approx(3.5)  # offset between the right-hand rows
    assert lane5.right == pytest.approx(lane1.right)
    assert tr.length == 125.0


def test_iso3888_2_dimensions():
    w = 1.7
    tr = maneuvers.iso3888_2(w)
    assert tr.length == pytest.approx(61.0)
    l1, l3, l5 = tr.gates
    assert (l1.x_end, l3.x_start, l3.x_end, l5.x_start) == (12.0, 25.5, 36.5, 49.0)
    assert l1.width == pytest.approx(1.1 * w + 0.25)
    assert l3.width == pytest.approx(w + 1.0)
    assert l5.width == pytest.approx(3.0)  # 1.3*w + 0.25 = 2.46 < 3 m
    assert l3.right - l1.left == pytest.approx(1.0)


def test_desired_path_joins_lane_centres_smoothly():
    tr = maneuvers.iso3888_1(1.61, blend=6.0)
    for g in tr.gates:  # on the lane centre wherever no S-curve reaches
        xs = np.linspace(g.x_start + (0 if g.x_start == 0 else 6.0), g.x_end - (0 if g.x_end == 125 else 6.0), 20)
        assert np.allclose(tr.y(xs), g.centre, atol=1e-12)
    xs = np.linspace(-5, 130, 27001)
    y, slope, second = tr.y(xs), tr.slope(xs), tr.second(xs)
    h = xs[1] - xs[0]
    assert np.allclose(np.gradient(y, h), slope, atol=1e-4)
    assert np.allclose(np.gradient(slope, h), second, atol=1e-4)
    assert np.max(np.abs(np.diff(second))) < 1e-4  # curvature has no jumps
    assert np.allclose(tr.curvature(xs), second / (1 + slope**2) ** 1.5)


def test_sine_ramp_peak_curvature_closed_form():
    tr = maneuvers.from_points([(0.0, 0.0), (40.0, 3.0)])
    # h''(t) peaks at t = 1/4 with 2*pi*dy/L^2
    assert tr.second(10.0) == pytest.approx(2 * math.pi * 3.0 / 40.0**2)
    assert tr.y(20.0) == pytest.approx(1.5) and tr.y(40.0) == pytest.approx(3.0)
    assert tr.slope(20.0) == pytest.approx(2 * 3.0 / 40.0)


def test_user_track_rejects_non_increasing_points():
    with pytest.raises(ValueError, match="increasing x"):
        maneuvers.from_points([(0, 0), (10, 1), (10, 2)])
    with pytest.raises(ValueError):
        maneuvers.from_points([(0, 0)])


def test_corridor_margin_inside_outside_and_between_gates():
    w = 1.61
    tr = maneuvers.iso3888_1(w)
    lane1 = tr.gates[0]
    assert maneuvers.corridor_margin(tr, 7.0, 0.5) == pytest.approx(lane1.width / 2 - 0.5)
    assert maneuvers.corridor_margin(tr, 7.0, 0.0) == pytest.approx(1.0)  # capped
    assert maneuvers.corridor_margin(tr, 7.0, lane1.left + 0.1) == pytest.approx(-0.1)
    assert maneuvers.corridor_margin(tr, 30.0, 10.0) == pytest.approx(1.0)  # no cones in the lane change
    lane3 = tr.gates[1]
    assert maneuvers.corridor_margin(tr, 60.0, lane3.right - 0.2) == pytest.approx(-0.2)


def test_geometry_builds_symbolic_expressions_of_the_width():
    w = ex.sym("drv.width")
    tr = maneuvers.iso3888_1(w)
    y = tr.y(ex.sym("car.x"))
    assert w in ex.free_symbols(y)
    got = ex.subs(y, {w: ex.const(1.61), ex.sym("car.x"): ex.const(60.0)})
    assert ex.value(got) == pytest.approx(maneuvers.iso3888_1(1.61).y(60.0))


def test_circle_errors_and_point_ahead():
    c = maneuvers.iso4138(40.0)
    e, s, co = c.errors(0.0, 0.5, 0.1)  # 0.5 m left of the path, heading 0.1 rad left
    assert e == pytest.approx(0.5) and math.atan2(s, co) == pytest.approx(0.1)
    x, y = c.point_ahead(0.0, 0.0, 40.0 * math.pi / 2)  # a quarter circle on
    assert (x, y) == pytest.approx((40.0, 40.0))


def test_speed_profile_brakes_at_constant_deceleration():
    p = maneuvers.SpeedProfile(v_entry=22.0, x_brake=50.0, decel=4.0, v_end=5.0)
    assert p.speed(10.0) == pytest.approx(22.0)
    assert p.speed(80.0) == pytest.approx(math.sqrt(22.0**2 - 2 * 4.0 * 30.0))
    assert p.speed(200.0) == pytest.approx(5.0)
    assert p.acceleration(10.0) == 0.0 and p.acceleration(80.0) == pytest.approx(-4.0)
    assert p.acceleration(200.0) == 0.0


def test_table_track_interpolates_rows_with_straight_lines():
    tr = maneuvers.table_track([(0, 0), (30, 0), (60, 2), (200, 2)])
    assert tr.y(45.0) == pytest.approx(1.0)
    assert tr.slope(np.array([10.0, 45.0, 100.0])) == pytest.approx([0.0, 2 / 30, 0.0])
    assert tr.heading(45.0) == pytest.approx(math.atan(2 / 30))
    assert tr.curvature(45.0) == 0.0
    with pytest.raises(ValueError):
        maneuvers.table_track([(0, 0), (0, 1)])
