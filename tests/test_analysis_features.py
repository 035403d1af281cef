"""Features against closed forms, on several output grids (uniform fine, uniform coarse, random).

Each feature treats the signal as its piecewise-linear interpolant, so on a grid of largest
spacing h a value differs from the analytic one by at most h^2/8 * max|x''|, an event time by
that divided by the slope there, and an integral by (b - a) h^2/12 * max|x''|. The bounds below
are these, with the grid's own h: a feature that took the nearest sample (error ~ h) fails them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from sra_aug.analysis import features as F


def grids(t0: float, t1: float):
    rng = np.random.default_rng(7)
    random = np.sort(np.concatenate(([t0, t1], rng.uniform(t0, t1, int(300 * (t1 - t0))))))
    return {
        "fine": np.linspace(t0, t1, int(200 * (t1 - t0)) + 1),
        "coarse": np.linspace(t0, t1, int(20 * (t1 - t0)) + 1),
        "random": random,
    }


def h(t: np.ndarray) -> float:
    return float(np.max(np.diff(t)))


GRIDS_SIN = grids(0.0, 10.0)


@pytest.mark.parametrize("grid", list(GRIDS_SIN))
def test_value_at_interpolates(grid):
    t = GRIDS_SIN[grid]
    for at in (0.37, 4.123, 9.99):
        assert abs(F.value_at(t, np.sin(t), at) - math.sin(at)) <= h(t) ** 2 / 8 + 1e-15
        assert F.value_at(t, 2 * t + 1, at) == pytest.approx(2 * at + 1, abs=1e-12)


def test_value_at_outside_run_is_undefined():
    t = np.linspace(0, 1, 11)
    with pytest.raises(F.FeatureUndefined, match="outside the run"):
        F.value_at(t, t, 1.5)


def test_value_after_a_jump_is_the_value_after_it():
    t = np.array([0.0, 1.0, 1.0, 2.0])
    x = np.array([0.0, 0.0, 5.0, 5.0])
    assert F.value_at(t, x, 1.0) == 5.0
    assert F.value_at(t, x, 0.5) == 0.0


@pytest.mark.parametrize("grid", list(GRIDS_SIN))
def test_integral_mean_rms_over_windows(grid):
    t = GRIDS_SIN[grid]
    x = np.sin(t)
    e_int = lambda span: span * h(t) ** 2 / 12 + 1e-12  # noqa: E731  trapezoid bound, |x''| <= 1
    assert abs(F.integral(t, x, 0.0, math.pi) - 2.0) <= e_int(math.pi)
    assert abs(F.integral(t, x, 1.0, 2.0) - (math.cos(1) - math.cos(2))) <= e_int(1.0)
    assert abs(F.mean(t, x, 0.0, math.pi) - 2 / math.pi) <= e_int(math.pi) / math.pi
    # rms^2 of the interpolant vs of sin: |L x^2 - x^2| <= 2 * max|x| * h^2/8
    assert abs(F.rms(t, x, 0.0, 2 * math.pi) ** 2 - 0.5) <= 2 * h(t) ** 2 / 8
    assert F.minimum(t, x) == pytest.approx(-1.0, abs=h(t) ** 2 / 8 + 1e-15)
    assert F.maximum(t, x, 0.0, 1.0) == pytest.approx(math.sin(1.0), abs=h(t) ** 2 / 8 + 1e-15)


def test_mean_over_a_restricted_window_ignores_idle_time():
    t = np.linspace(0.0, 20.0, 401)
    v = np.maximum(10.0 - 2.0 * t, 0.0)  # stops at 5 s, then stands still
    assert F.mean(t, v, 0.0, 5.0) == pytest.approx(5.0, abs=1e-12)
    assert F.mean(t, v) == pytest.approx(25.0 / 20.0, abs=1e-12)
    with pytest.raises(F.FeatureUndefined, match="zero length"):
        F.mean(t, v, 3.0, 3.0)
    with pytest.raises(F.FeatureUndefined, match="not inside the run"):
        F.mean(t, v, 0.0, 25.0)


def test_rms_is_exact_for_a_linear_signal():
    t = np.array([0.0, 3.0])
    assert F.rms(t, t) == pytest.approx(math.sqrt(3.0), abs=1e-12)  # sqrt(1/3 int_0^3 t^2 dt)


@pytest.mark.parametrize("grid", list(GRIDS_SIN))
def test_crossing_times_of_a_sine(grid):
    t = GRIDS_SIN[grid]
    x = np.sin(t)
    bound = h(t) ** 2 / 8 / math.cos(math.pi / 6) + 1e-12
    assert abs(F.crossing_time(t, x, 0.5) - math.pi / 6) <= bound
    assert abs(F.crossing_time(t, x, 0.5, "falling") - 5 * math.pi / 6) <= bound
    assert abs(F.crossing_time(t, x, 0.5, "either") - math.pi / 6) <= bound
    assert abs(F.crossing_time(t, x, 0.5, after=1.0) - (2 * math.pi + math.pi / 6)) <= bound
    with pytest.raises(F.FeatureUndefined, match="no rising crossing of 2"):
        F.crossing_time(t, x, 2.0)


def chatter_then_step(t):
    """Chatter around 0.5 (never below 0.4) until 3 s, down to 0 at 4 s, a ramp to 1 at 6 s."""
    x3 = 0.5 + 0.04 * math.sin(60.0)
    return np.select(
        [t < 3, t < 4, t < 6],
        [0.5 + 0.04 * np.sin(20 * t), x3 * (4 - t), (t - 4) / 2],
        1.0,
    )


@pytest.mark.parametrize("grid", ["fine", "random"])
def test_hysteresis_ignores_chatter_inside_the_band(grid):
    t = grids(0.0, 8.0)[grid]
    x = chatter_then_step(t)
    # the ramp is linear: the interpolated crossing is exact wherever the samples fall
    assert F.crossing_time(t, x, 0.5, hysteresis=0.1) == pytest.approx(5.0, abs=1e-9)
    # without hysteresis, the first chatter wave already crosses 0.5 upwards, at pi/10
    assert abs(F.crossing_time(t, x, 0.5) - math.pi / 10) <= h(t) ** 2 * 400 / 8 / 0.8 + 1e-9


def gauss(t, c, s=0.2):
    return np.exp(-((t - c) ** 2) / (2 * s * s))


def test_pulses_ignore_a_one_sample_spike_and_small_ripples():
    t = np.linspace(0.0, 8.0, 801)
    x = gauss(t, 2.0) + gauss(t, 5.0)
    x[350] += 2.0  # one-sample spike at 3.5 s, higher than the pulses
    rippled = x + 0.01 * np.sin(40 * t)
    edge = 0.2 * math.sqrt(2 * math.log(2))  # half-height offset of a Gaussian
    assert F.pulse_count(t, rippled, prominence=0.5, width=0.05) == 2
    assert F.pulse_count(t, rippled, prominence=0.5) == 3  # the spike counts only without a width bound
    assert F.pulse_count(t, rippled, prominence=0.005) > 3  # and the ripple without a prominence bound
    first = F.pulse_time(t, x, 0.5, 0.05, n=1)
    second = F.pulse_time(t, x, 0.5, 0.05, n=2)
    assert abs(first - (2.0 - edge)) < 2e-3
    assert abs(second - first - 3.0) < 2e-3
    with pytest.raises(F.FeatureUndefined, match="2 pulse"):
        F.pulse_time(t, x, 0.5, 0.05, n=3)


@pytest.mark.parametrize("grid", list(grids(0.0, 8.0)))
def test_pulse_interval_is_grid_independent(grid):
    t = grids(0.0, 8.0)[grid]
    x = gauss(t, 2.0) + gauss(t, 5.5)
    interval = F.pulse_time(t, x, 0.5, 0.05, n=2) - F.pulse_time(t, x, 0.5, 0.05, n=1)
    # max|x''| = 1/s^2 = 25; slope at half height ~ 2.9/s; error of each edge <= h^2*25/8/2.9 + peak error
    assert abs(interval - 3.5) <= 2 * (h(t) ** 2 * 25 / 8) * (1 + 1 / 2.9) + 1e-9


@pytest.mark.parametrize("grid", list(GRIDS_SIN))
def test_band_margin_with_a_time_dependent_bound(grid):
    t = GRIDS_SIN[grid][GRIDS_SIN[grid] <= 2 * math.pi]
    t = np.append(t, 2 * math.pi) if t[-1] < 2 * math.pi else t
    x = np.sin(t)
    hi = 1.2 - 0.1 * t
    # min of hi - sin: where cos t = -0.1 on the rising half, t* = arccos(-0.1)
    ts = math.acos(-0.1)
    expected = 1.2 - 0.1 * ts - math.sin(ts)
    assert abs(F.band_margin(t, x, -1.5, hi) - expected) <= h(t) ** 2 / 8 + 1e-12
    assert F.band_margin(t, x, -1.5, 0.9) == pytest.approx(-0.1, abs=h(t) ** 2 / 8 + 1e-12)
    assert F.band_margin(t, x, -1.5, 2.0, t0=0.0, t1=math.pi / 2) == pytest.approx(1.0, abs=h(t) ** 2 / 8 + 1e-12)


@pytest.mark.parametrize("grid", ["fine", "coarse", "random"])
def test_settling_time_of_a_first_order_response(grid):
    t = grids(0.0, 10.0)[grid]
    x = 1 - np.exp(-t)
    # enters the 2 % band at ln(50); error <= h^2/8 * e^-t / slope e^-t = h^2/8
    assert abs(F.settling_time(t, x, 0.02, final_value=1.0) - math.log(50)) <= h(t) ** 2 / 8 + 1e-12
    assert F.settling_time(t, x, 2.0, final_value=1.0) == 0.0  # always inside


@pytest.mark.parametrize("grid", ["fine", "random"])
def test_settling_time_of_a_slowly_drifting_signal(grid):
    t = grids(0.0, 30.0)[grid]
    f = lambda s: 1 - np.exp(-s) + 1e-3 * s  # noqa: E731
    x = f(t)
    # against the nominal value 1 it has not settled: it drifts out of the band at t = 20 s
    with pytest.raises(F.FeatureUndefined, match="not settled"):
        F.settling_time(t, x, 0.02, final_value=1.0)
    # against its own final value it settles when it last enters [x(30) - 0.02, x(30) + 0.02]
    target = f(30.0)
    expected = brentq(lambda s: f(s) - (target - 0.02), 1.0, 30.0)
    assert expected == pytest.approx(10.0, abs=0.5)  # sanity of the hand reasoning: 1e-3 s ~ 0.01
    assert abs(F.settling_time(t, x, 0.02) - expected) <= h(t) ** 2 / 8 / 1e-3 + 1e-9


def test_settling_time_is_measured_from_t0():
    t = np.linspace(0.0, 12.0, 2401)
    x = np.where(t < 2, 0.0, 1 - np.exp(-(t - 2)))
    assert F.settling_time(t, x, 0.02, final_value=1.0, t0=2.0) == pytest.approx(math.log(50), abs=1e-5)


def second_order_step(t, zeta=0.5):
    wd = math.sqrt(1 - zeta**2)
    return 1 - np.exp(-zeta * t) / wd * np.sin(wd * t + math.acos(zeta))


@pytest.mark.parametrize("grid", ["fine", "coarse", "random"])
def test_overshoot_and_rise_time_of_second_order_step(grid):
    t = grids(0.0, 40.0)[grid]
    x = second_order_step(t)
    expected = math.exp(-math.pi * 0.5 / math.sqrt(0.75))  # 16.3 %
    assert abs(F.overshoot(t, x, final_value=1.0) - expected) <= h(t) ** 2 / 8 + 1e-12
    assert abs(F.overshoot(t, x) - expected) <= h(t) ** 2 / 8 + 1e-8  # final from x(40)
    f = lambda s, lvl: float(second_order_step(np.array([s]))[0]) - lvl  # noqa: E731
    t10, t90 = brentq(f, 0.01, 1.5, args=(0.1,)), brentq(f, 0.5, 2.5, args=(0.9,))
    slope = 0.5  # the step response's slope exceeds this between 10 % and 90 %
    assert abs(F.rise_time(t, x, final_value=1.0) - (t90 - t10)) <= 2 * h(t) ** 2 / 8 / slope + 1e-12


def test_rise_time_and_overshoot_of_falling_first_order_step():
    t = np.linspace(0.0, 30.0, 30001)
    x = 5 * np.exp(-t)  # falls from 5 to 0: 10 % to 90 % of the step takes ln 9
    assert F.rise_time(t, x, final_value=0.0) == pytest.approx(math.log(9), abs=1e-6)
    assert F.overshoot(t, x, final_value=0.0) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(F.FeatureUndefined, match="no step"):
        F.overshoot(t, np.ones_like(t))


def test_a_time_that_misses_the_end_only_by_rounding_is_the_end():
    t = np.linspace(0.0, 8.0, 81)
    assert F.value_at(t, t, 8.0 * (1 + 1e-12)) == 8.0
    with pytest.raises(F.FeatureUndefined):
        F.value_at(t, t, 8.001)


def test_a_window_opening_at_a_jump_sees_only_the_value_after_it():
    t = np.array([0.0, 1.0, 1.0, 2.0, 3.0, 3.0, 4.0])
    x = np.array([0.0, 0.0, 5.0, 5.0, 5.0, 9.0, 9.0])
    assert F.minimum(t, x, 1.0, 3.0) == 5.0 and F.maximum(t, x, 1.0, 3.0) == 5.0
    assert F.mean(t, x, 1.0, 3.0) == 5.0
    assert F.integral(t, x) == pytest.approx(5.0 * 2 + 9.0)
    assert F.maximum(t, x) == 9.0 and F.minimum(t, x) == 0.0
