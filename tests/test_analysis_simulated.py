"""Features of a simulated RC low-pass at two solver tolerances and two output grids.

The capacitor voltage after the step at t_s = 0.1 s is v = V (1 - exp(-(t - t_s)/RC)), V = 10 V,
RC = 0.1 s. Each feature must match its closed form within the sum of the interpolation bound of
its grid (h^2/8 max|v''|, divided by the slope |v'| for a time) and the solver's error, taken as
rtol * V: at rtol 1e-4 and 1e-8, on the solver's default output grid and on a 10 ms grid.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from sra_aug.analysis import features as F
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve

V, RC, TS = 10.0, 0.1, 0.1
EXAMPLE = "examples/models/rc_lowpass.yaml"


def slope(t):
    return V / RC * math.exp(-(t - TS) / RC)


@pytest.fixture(scope="module")
def compiled():
    from sra_aug.sim.compile import compile_model

    return compile_model(resolve(load(EXAMPLE)))


@pytest.mark.parametrize("rtol", [1e-4, 1e-8])
@pytest.mark.parametrize("interval", [None, 0.01])
def test_rc_step_features_at_two_tolerances_and_two_grids(compiled, rtol, interval):
    r = compiled.simulate(rtol=rtol, atol=1e-10, interval=interval)
    assert r.ok
    t, v, i = r.time, r["C1.v"], r["R1.i"]
    h = float(np.max(np.diff(t)))
    solver = rtol * V

    def time_bound(at):  # |v''| = |v'| / RC
        return (h * h / 8 * slope(at) / RC + solver) / slope(at)

    t_half = TS + RC * math.log(2)
    assert abs(F.crossing_time(t, v, V / 2) - t_half) <= time_bound(t_half)
    t10, t90 = TS + RC * math.log(10 / 9), TS + RC * math.log(10)
    assert abs(F.rise_time(t, v, initial_value=0.0, final_value=V, t0=TS) - RC * math.log(9)) <= (
        time_bound(t10) + time_bound(t90)
    )
    t_settle = TS + RC * math.log(50)  # within 2 % of V
    assert abs(F.settling_time(t, v, 0.02 * V, final_value=V, t0=TS) - (t_settle - TS)) <= time_bound(t_settle)
    at = 0.35
    assert abs(F.value_at(t, v, at) - V * (1 - math.exp(-(at - TS) / RC))) <= h * h / 8 * slope(at) / RC + solver
    # the charge through R1 after the step: C V (1 - e^-9); trapezoid bound (b - a) h^2/12 max|i''|
    charge = 1e-4 * V * (1 - math.exp(-9))
    i_max2 = V / 1e3 / RC**2
    assert abs(F.integral(t, i, TS, 1.0) - charge) <= 0.9 * h * h / 12 * i_max2 + solver / 1e3 * 0.9
