"""Magic Formula 5.2 tyre: hand-computed values, slopes, scaling, combined slip, load dependence,
and CommonRoad's own tyre functions as an independent reference."""

import math

import numpy as np
import pytest

from sra_aug import expr as ex
from sra_aug.library.driving import tir, tyre

FZ0 = 4000.0

#: A tyre with round coefficients, so that values can be worked out by hand.
ROUND = f"""
[UNITS]
LENGTH = 'meter'
[DIMENSION]
UNLOADED_RADIUS = 0.3
[VERTICAL]
FNOMIN = {FZ0}
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.5
PDX1 = 1.0
PDX2 = -0.1
PEX1 = 0.5
PKX1 = 20
PKX2 = 4
PKX3 = 0.2
RBX1 = 10
RCX1 = 1
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 0.9
PDY2 = -0.2
PEY1 = -0.5
PKY1 = -15
PKY2 = 1.5
RBY1 = 8
RCY1 = 1
"""


@pytest.fixture(scope="module")
def round_tyre():
    return tir.parse(ROUND, "round.tir")


@pytest.fixture(scope="module")
def cr():
    return tir.bundled("commonroad_vehicle2")


def _pure_x(m, fz, kappa, scaling=None):
    return tyre.longitudinal_pure(m, scaling or m.scaling, fz, kappa)[0]


def _pure_y(m, fz, alpha, scaling=None):
    """Pure lateral force at the vehicle-sign slip angle alpha."""
    return tyre.forces(m, scaling, fz, 0.0, alpha)[1]


def test_pure_slip_matches_hand_computed_values(round_tyre):
    m = round_tyre
    # nominal load: dfz = 0, Kx = 20*Fz, Bx = Kx/(Cx*Dx) = 20/1.5
    b = 20.0 / 1.5
    u = b * 0.05
    expected = FZ0 * math.sin(1.5 * math.atan(u - 0.5 * (u - math.atan(u))))
    assert _pure_x(m, FZ0, 0.05) == pytest.approx(expected, rel=1e-9)
    # Fz = 5000 N: dfz = 0.25, mu_x = 1 - 0.1*0.25, Kx = Fz*(20 + 4*0.25)*exp(0.2*0.25)
    fz, dfz = 5000.0, 0.25
    d = fz * (1.0 - 0.1 * dfz)
    k = fz * (20.0 + 4.0 * dfz) * math.exp(0.2 * dfz)
    u = k / (1.5 * d) * (-0.1)
    expected = d * math.sin(1.5 * math.atan(u - 0.5 * (u - math.atan(u))))
    assert _pure_x(m, fz, -0.1) == pytest.approx(expected, rel=1e-9)
    # lateral at Fz = 3000 N, alpha = 0.04 rad (TYDEX slip alpha* = -tan(0.04))
    fz, dfz = 3000.0, -0.25
    d = fz * (0.9 - 0.2 * dfz)
    k = -15.0 * FZ0 * math.sin(2.0 * math.atan(fz / (1.5 * FZ0)))
    u = k / (1.3 * d) * (-math.tan(0.04))
    expected = d * math.sin(1.3 * math.atan(u + 0.5 * (u - math.atan(u))))
    assert _pure_y(m, fz, 0.04) == pytest.approx(expected, rel=1e-9)
    assert expected > 0.0  # positive slip angle, leftward force


@pytest.mark.parametrize("fz", [1500.0, 4000.0, 6500.0])
def test_slope_at_zero_slip_is_BCD_and_scaled_by_LKX_LKY(round_tyre, fz):
    m = round_tyre
    h = 1e-6
    kx, ky = tyre.stiffness(m, None, fz)
    assert (_pure_x(m, fz, h) - _pure_x(m, fz, -h)) / (2 * h) == pytest.approx(kx, rel=1e-6)
    assert (_pure_y(m, fz, h) - _pure_y(m, fz, -h)) / (2 * h) == pytest.approx(ky, rel=1e-6)
    s = m.scaling.replace(LKX=1.3, LKY=0.7)
    assert (_pure_x(m, fz, h, s) - _pure_x(m, fz, -h, s)) / (2 * h) == pytest.approx(1.3 * kx, rel=1e-6)
    assert (_pure_y(m, fz, h, s) - _pure_y(m, fz, -h, s)) / (2 * h) == pytest.approx(0.7 * ky, rel=1e-6)
    assert tyre.stiffness(m, s, fz) == pytest.approx((1.3 * kx, 0.7 * ky))


def test_peak_friction_times_0_6_leaves_the_slope_unchanged(cr):
    """The issue's case: LMUX = LMUY = 0.6 scales the peak by 0.6, the slope stays (MF's K has no mu)."""
    fz = 3500.0
    low = cr.scaling.replace(LMUX=0.6, LMUY=0.6)
    slips = np.linspace(-0.6, 0.6, 24001)
    for pure in (_pure_x, _pure_y):
        nominal, reduced = pure(cr, fz, slips), pure(cr, fz, slips, low)
        assert reduced.max() == pytest.approx(0.6 * nominal.max(), rel=1e-6)
        assert reduced.min() == pytest.approx(0.6 * nominal.min(), rel=1e-6)
    shx = cr.PHX1  # the slope K sits at kappa = -SHx
    h = 1e-7
    for s in (cr.scaling, low):
        slope = (_pure_x(cr, fz, -shx + h, s) - _pure_x(cr, fz, -shx - h, s)) / (2 * h)
        assert slope == pytest.approx(cr.PKX1 * fz, rel=1e-6)
        slope_y = (_pure_y(cr, fz, h, s) - _pure_y(cr, fz, -h, s)) / (2 * h)
        assert slope_y == pytest.approx(tyre.stiffness(cr, None, fz)[1], rel=1e-6)


def test_combined_weights_are_one_at_zero_slip_in_the_other_direction(cr):
    fz = 3000.0
    kappa = np.linspace(-0.4, 0.4, 33)
    alpha = np.linspace(-0.3, 0.3, 33)
    fx, _ = tyre.forces(cr, None, fz, kappa, 0.0)
    assert np.allclose(fx, _pure_x(cr, fz, kappa), rtol=1e-12, atol=1e-9)
    _, fy = tyre.forces(cr, None, fz, 0.0, alpha)
    fy0 = tyre.lateral_pure(cr, cr.scaling, fz, -np.tan(alpha))[0]
    assert np.allclose(fy, fy0, rtol=1e-12, atol=1e-9)
    assert np.all(tyre.combined_weight_x(cr, cr.scaling, fz, 0.1, -np.tan(alpha)) <= 1.0 + 1e-12)
    g, svyk = tyre.combined_lateral(cr, cr.scaling, fz, 0.0, 0.1, 1.0)
    assert g == pytest.approx(1.0) and svyk == 0.0
    # both slips: each force falls below its pure-slip value, the resultant stays near the friction limit
    fx2, fy2 = tyre.forces(cr, None, fz, 0.08, 0.06)
    assert abs(fx2) < abs(_pure_x(cr, fz, 0.08)) and abs(fy2) < abs(_pure_y(cr, fz, 0.06))
    k, a = np.meshgrid(np.linspace(-1, 1, 41), np.linspace(-0.5, 0.5, 41))
    fx3, fy3 = tyre.forces(cr, None, fz, k, a)
    assert np.max(np.hypot(fx3, fy3)) <= 1.1 * cr.PDX1 * fz


def test_load_dependence(round_tyre):
    m = round_tyre
    # friction coefficient falls with load by PDX2, PDY2 per nominal load
    for fz, dfz in ((2000.0, -0.5), (8000.0, 1.0)):
        peak_x = _pure_x(m, fz, np.linspace(0, 1, 20001)).max()
        assert peak_x / fz == pytest.approx(1.0 - 0.1 * dfz, rel=1e-6)
        peak_y = _pure_y(m, fz, np.linspace(0, 0.8, 20001)).max()
        assert peak_y / fz == pytest.approx(0.9 - 0.2 * dfz, rel=1e-6)
    # cornering stiffness peaks at Fz = PKY2*Fz0 with the value -PKY1*Fz0
    loads = np.linspace(500.0, 12000.0, 23001)
    ky = tyre.stiffness(m, None, loads)[1]
    assert loads[np.argmax(ky)] == pytest.approx(1.5 * FZ0, rel=1e-3)
    assert ky.max() == pytest.approx(15.0 * FZ0, rel=1e-9)
    # LFZO moves the nominal load: with LFZO = 2 the tyre at 2*Fz behaves as at Fz with Fz0 = 2*Fz0
    s = m.scaling.replace(LFZO=2.0)
    assert tyre.stiffness(m, s, 2 * 3000.0)[0] == pytest.approx(
        2 * 3000.0 * (20 + 4 * (6000 / 8000 - 1)) * math.exp(0.2 * (6000 / 8000 - 1)))


def test_mirrored_tyre_cancels_the_shifts_of_its_partner(cr):
    s = cr.scaling.replace(LHY=1.0, LVY=1.0)  # with the published ply-steer shifts
    fz = 3000.0
    left = tyre.forces(cr, s, fz, 0.02, 0.0)[1]
    right = tyre.forces(cr, s, fz, 0.02, 0.0, mirror=True)[1]
    assert abs(left) > 10.0  # PVY1*Fz and Ky*PHY1 of side force at zero slip angle
    assert left + right == pytest.approx(0.0, abs=1e-9)
    a = 0.05
    assert tyre.forces(cr, s, fz, 0.0, a, mirror=True)[1] == pytest.approx(-tyre.forces(cr, s, fz, 0.0, -a)[1])


def test_symbolic_forces_equal_the_numeric_ones(cr):
    names = ("fz", "kappa", "alpha", "lmuy")
    fz, kappa, alpha, lmuy = (ex.sym(n) for n in names)
    fx, fy = tyre.forces(cr, cr.scaling.replace(LMUY=lmuy), fz, kappa, alpha)
    point = {fz: 3200.0, kappa: -0.07, alpha: 0.05, lmuy: 0.7}
    got = [ex.value(ex.subs(e, {k: ex.const(v) for k, v in point.items()})) for e in (fx, fy)]
    want = tyre.forces(cr, cr.scaling.replace(LMUY=0.7), 3200.0, -0.07, 0.05)
    assert got == pytest.approx(want, rel=1e-12)
    # the solver's Jacobian: symbolic derivatives agree with finite differences
    sub = {k: ex.const(v) for k, v in point.items()}
    h = 1e-6
    for e, var, i in ((fx, kappa, 0), (fy, alpha, 1), (fy, kappa, 1)):
        d = ex.value(ex.subs(ex.diff(e, var), sub))
        up = tyre.forces(cr, cr.scaling.replace(LMUY=0.7), 3200.0, -0.07 + h * (var is kappa), 0.05 + h * (var is alpha))
        down = tyre.forces(cr, cr.scaling.replace(LMUY=0.7), 3200.0, -0.07 - h * (var is kappa), 0.05 - h * (var is alpha))
        assert d == pytest.approx((up[i] - down[i]) / (2 * h), rel=1e-5)
    # lean: the four-wheel vehicle evaluates this for every wheel in every step
    assert len(ex.topological([fx, fy])) < 160


def test_relaxation_lengths_and_lag():
    text = ROUND.replace("RBX1 = 10", "RBX1 = 10\nPTX1 = 2.0\nPTX2 = 0.5\nPTX3 = 0.1").replace(
        "RBY1 = 8", "RBY1 = 8\nPTY1 = 2.5\nPTY2 = 1.8")
    m = tir.parse(text, "relax.tir")
    sk, sa = tyre.relaxation_lengths(m, None, 5000.0)
    assert sk == pytest.approx(5000.0 * (2.0 + 0.5 * 0.25) * math.exp(-0.1 * 0.25) * 0.3 / FZ0)
    assert sa == pytest.approx(2.5 * math.sin(2 * math.atan(5000.0 / (1.8 * FZ0))) * 0.3)
    with pytest.raises(ValueError, match="no relaxation"):
        tyre.relaxation_lengths(tir.parse(ROUND, "r.tir"), None, 4000.0)
    # a step of slip: lagged(t) = slip*(1 - exp(-v*t/sigma)) solves the lag (1 - 1/e after sigma rolled)
    v, sigma, slip = 20.0, 0.4, 0.1
    for t in (0.0, 0.3 * sigma / v, sigma / v, 3 * sigma / v):
        lagged = slip * (1 - math.exp(-v * t / sigma))
        rate = slip * v / sigma * math.exp(-v * t / sigma)
        assert tyre.relaxed_slip_rate(slip, lagged, v, sigma) == pytest.approx(rate, rel=1e-12)


def test_road_scaling_sets():
    assert tyre.ROAD_SCALING["dry"] == tir.Scaling()
    wet = tyre.ROAD_SCALING["wet"]
    r, d = tyre.ROADS["wet"], tyre.ROADS["dry"]
    assert wet.LMUX == wet.LMUY == pytest.approx(r.D / d.D)
    assert wet.LKX == wet.LKY == pytest.approx(r.B * r.C * r.D / (d.B * d.C * d.D))
    both = tir.Scaling(LMUY=0.5).times(wet)
    assert both.LMUY == pytest.approx(0.5 * r.D) and both.LKX == wet.LKX


# --- CommonRoad's own tyre functions as an independent reference ------------------------------

def _commonroad():
    tm = pytest.importorskip("vehiclemodels.utils.tire_model")
    params = pytest.importorskip("vehiclemodels.parameters_vehicle2")
    return tm, params.parameters_vehicle2().tire


@pytest.mark.parametrize("fz", [1800.0, 3000.0, 4500.0])
def test_agrees_with_commonroad_tire_model(cr, fz):
    """CommonRoad's tire_model.py (the same coefficients) against this tyre, with three known
    differences taken out: CommonRoad adds S_vx inside the sine (so PVX1 is zeroed on both sides),
    uses the slip angle where MF 5.2 uses its tangent (so it is given tan(alpha)), and has
    K_y = PKY1*Fz (LKY here undoes the file's 1/(1 + (Fz/60 kN)^2))."""
    tm, p = _commonroad()
    p.p_vx1 = 0.0
    u = fz / (cr.PKY2 * cr.fz0)
    s = cr.scaling.replace(LVX=0.0, LKY=1.0 + u * u)
    for kappa in (-0.3, -0.05, 0.0, 0.02, 0.1, 0.5):
        for alpha in (-0.2, -0.03, 0.0, 0.01, 0.08, 0.3):
            a_t = -math.tan(alpha)   # TYDEX slip, what CommonRoad's alpha stands for
            fx0 = tm.formula_longitudinal(-kappa, 0.0, fz, p)  # CommonRoad's slip is -kappa
            fy0, mu_y = tm.formula_lateral(a_t, 0.0, fz, p)
            fx_ref = tm.formula_longitudinal_comb(kappa, a_t, fx0, p)
            fy_ref = tm.formula_lateral_comb(kappa, a_t, 0.0, mu_y, fz, fy0, p)
            fx, fy = tyre.forces(cr, s, fz, kappa, alpha)
            assert fx == pytest.approx(fx_ref, rel=1e-9, abs=1e-6)
            assert fy == pytest.approx(fy_ref, rel=1e-9, abs=1e-6)
