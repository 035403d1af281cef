"""Magic Formula tyre: peaks, slopes, combined slip and low-speed slips against closed forms."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from sra_aug import expr as ex
from sra_aug.library.driving import tyre


@pytest.mark.parametrize("name", sorted(tyre.ROADS))
def test_peak_force_and_peak_slip_match_a_numerical_maximum(name):
    r = tyre.ROADS[name]
    fz = 4000.0
    found = minimize_scalar(lambda x: -tyre.magic_formula(x, r.B, r.C, r.D * fz, r.E),
                            bounds=(1e-4, 1.0), method="bounded", options={"xatol": 1e-10})
    assert tyre.peak_slip(r.B, r.C, r.E) == pytest.approx(found.x, rel=1e-5)
    assert -found.fun == pytest.approx(r.D * fz, rel=1e-9)
    # the peak is the friction limit: no slip gives more
    xs = np.linspace(0.0, 1.0, 2001)
    assert np.max(tyre.magic_formula(xs, r.B, r.C, r.D * fz, r.E)) <= r.D * fz * (1 + 1e-12)


def test_peak_slip_closed_form_for_e_equal_one():
    # E = 1: atan(B*x) = tan(pi/(2C))  =>  x = tan(tan(pi/(2C))) / B
    r = tyre.ROADS["snow"]
    assert tyre.peak_slip(r.B, r.C, r.E) == pytest.approx(math.tan(math.tan(math.pi / (2 * r.C))) / r.B, rel=1e-12)


def test_no_peak_for_c_not_above_one():
    with pytest.raises(ValueError):
        tyre.peak_slip(10.0, 1.0, 0.5)


@pytest.mark.parametrize("name", sorted(tyre.ROADS))
def test_slope_at_zero_is_bcd(name):
    r = tyre.ROADS[name]
    h = 1e-7
    numeric = (tyre.magic_formula(h, r.B, r.C, r.D, r.E) - tyre.magic_formula(-h, r.B, r.C, r.D, r.E)) / (2 * h)
    assert numeric == pytest.approx(tyre.slope_at_zero(r.B, r.C, r.D), rel=1e-6)
    # and the symbolic form differentiates to the same stiffness
    x = ex.sym("x")
    d = ex.diff(tyre.magic_formula(x, r.B, r.C, r.D, r.E), x)
    assert ex.value(ex.subs(d, {x: ex.const(0.0)})) == pytest.approx(r.B * r.C * r.D, rel=1e-12)


def test_slips_at_speed_and_at_rest():
    kappa, alpha = tyre.slips(20.0, -0.5, 20.0 * 1.1 / 0.3, 0.3, 0.5)
    assert kappa == pytest.approx(0.1 * 20.0 / math.hypot(20.0, 0.5))
    assert alpha == pytest.approx(math.atan(0.5 / math.hypot(20.0, 0.5)))
    # standing still: finite, zero slip; a locked wheel of a creeping car has small slip
    assert np.allclose(tyre.slips(0.0, 0.0, 0.0, 0.3, 0.5), 0.0)
    k_locked, _ = tyre.slips(0.01, 0.0, 0.0, 0.3, 0.5)
    assert -0.03 < k_locked < 0


@pytest.mark.parametrize("kappa, force", [(0.02, 0.36201999), (0.05, 0.73561934), (0.1, 0.95584210)])
def test_magic_formula_at_chosen_slips_against_hand_values(kappa, force):
    # dry road B=10, C=1.9, D=1, E=0.97; e.g. kappa = 0.05: B*k = 0.5, atan(0.5) = 0.4636476,
    # phi = 0.5 - 0.97*(0.5 - 0.4636476) = 0.4647382, sin(1.9*atan(phi)) = sin(0.8265805) = 0.7356193
    road = tyre.ROADS["dry"]
    assert tyre.magic_formula(kappa, road.B, road.C, 1.0, road.E) == pytest.approx(force, abs=1e-8)
    assert tyre.magic_formula(-kappa, road.B, road.C, 4000.0, road.E) == pytest.approx(-4000.0 * force, abs=1e-4)
