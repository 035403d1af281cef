"""Per-wheel tyre faults: pressure loss and tread wear act on stiffness, peak friction and radius."""

import numpy as np
import pytest

from sra_aug import expr as ex
from sra_aug.library.driving import tir, tyre, tyre_faults


@pytest.fixture(scope="module")
def cr():
    return tir.bundled("commonroad_vehicle2")


def test_no_fault_changes_nothing(cr):
    assert tyre_faults.pressure_loss(0.0) == tir.Scaling()
    assert tyre_faults.tread_wear(0.0, "wet") == tir.Scaling()
    assert tyre_faults.rolling_radius_change(cr, 3000.0) == 0.0


def test_pressure_loss_softens_the_tyre_and_lowers_its_radius(cr):
    fz = 3000.0
    s = cr.scaling.times(tyre_faults.pressure_loss(0.5))
    kx0, ky0 = tyre.stiffness(cr, None, fz)
    kx, ky = tyre.stiffness(cr, s, fz)
    assert ky / ky0 == pytest.approx(0.8) and kx / kx0 == pytest.approx(0.9)
    peak0 = tyre.forces(cr, None, fz, 0.0, np.linspace(0, 0.5, 5001))[1].max()
    peak = tyre.forces(cr, s, fz, 0.0, np.linspace(0, 0.5, 5001))[1].max()
    assert peak / peak0 == pytest.approx(1.05, rel=1e-6)
    # the extra deflection Fz*(1/Cz - 1/Cz0), of which the effective radius loses about a tenth
    cz0 = cr.VERTICAL_STIFFNESS
    extra = fz / (0.6 * cz0) - fz / cz0
    dr = tyre_faults.rolling_radius_change(cr, fz, pressure_loss_intensity=0.5)
    assert dr == pytest.approx(-extra * (0.27 * 8.4 / (1 + 8.4**2) + 0.07))
    assert -extra < dr < -0.05 * extra
    # the slope is that of MF-Tyre's effective-radius law at the nominal deflection
    b, d, f = 8.4, 0.27, 0.07
    law = lambda r: d * np.arctan(b * r) + f * r  # noqa: E731  (R0 - Re) / rho0
    assert tyre_faults.radius_slope(cr) == pytest.approx((law(1 + 1e-6) - law(1 - 1e-6)) / 2e-6, rel=1e-6)


def test_tread_wear_stiffens_the_tyre_shrinks_it_and_costs_wet_grip(cr):
    s = tyre_faults.tread_wear(1.0, "wet")
    # tread height 1.6 of 8 mm: compliance 0.75 + 0.25*0.2 of a new tyre's
    assert s.LKX == s.LKY == pytest.approx(1.0 / 0.8)
    assert s.LMUX == s.LMUY == pytest.approx(0.7)
    assert tyre_faults.tread_wear(1.0, "dry").LMUY == 1.0
    assert tyre_faults.rolling_radius_change(cr, 3000.0, tread_wear_intensity=0.5) == pytest.approx(-3.2e-3)
    with pytest.raises(ValueError, match="unknown road 'gravel'"):
        tyre_faults.tread_wear(0.5, "gravel")
    # intensities are limited to [0, 1]
    assert tyre_faults.tread_wear(2.0, "wet") == tyre_faults.tread_wear(1.0, "wet")
    wet = cr.scaling.times(tyre.ROAD_SCALING["wet"])
    worn = wet.times(s)
    fy = lambda sc: tyre.forces(cr, sc, 3000.0, 0.0, np.linspace(0, 0.5, 5001))[1].max()  # noqa: E731
    assert fy(worn) / fy(wet) == pytest.approx(0.7, rel=1e-6)


def test_faults_take_symbolic_intensities(cr):
    i, w, fz = ex.sym("i"), ex.sym("w"), ex.sym("fz")
    s = tyre_faults.pressure_loss(i).times(tyre_faults.tread_wear(w, "snow"))
    dr = tyre_faults.rolling_radius_change(cr, fz, i, w)
    point = {i: ex.const(0.3), w: ex.const(0.6), fz: ex.const(2800.0)}
    num = tyre_faults.pressure_loss(0.3).times(tyre_faults.tread_wear(0.6, "snow"))
    for name in ("LKX", "LKY", "LMUX", "LMUY"):
        assert ex.value(ex.subs(getattr(s, name), point)) == pytest.approx(getattr(num, name), rel=1e-12)
    assert ex.value(ex.subs(dr, point)) == pytest.approx(tyre_faults.rolling_radius_change(cr, 2800.0, 0.3, 0.6))


def test_pressure_fault_needs_a_vertical_stiffness(cr):
    text = tir.bundled_path("commonroad_vehicle2").read_text()
    no_cz = "\n".join(line for line in text.splitlines() if not line.startswith("VERTICAL_STIFFNESS"))
    with pytest.raises(ValueError, match="VERTICAL_STIFFNESS"):
        tyre_faults.rolling_radius_change(tir.parse(no_cz, "r.tir"), 3000.0, 0.2)
