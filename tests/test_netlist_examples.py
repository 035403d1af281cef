"""The bundled example models behave as their descriptions say, against closed forms.

RC: C1.v = V*(1 - exp(-(t - t_start)/(R*C))). Figure 1: an underdamped second-order step
response overshoots by exp(-pi*zeta/sqrt(1 - zeta^2)) and rings at the damped frequency.
Drivetrain: constant deceleration tau/r/(m + J/r^2) from 100 km/h after the brake step.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load

MODELS = Path(__file__).parents[1] / "examples" / "models"


@pytest.fixture(scope="module")
def simulate():
    from sra_aug.scenario import run

    return lambda name: run(load(MODELS / name))


def overshoot(zeta: float) -> float:
    return math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))


def test_rc_lowpass_charges_exponentially(simulate):
    r = simulate("rc_lowpass.yaml")
    t, v = r.time, r["C1.v"]
    expected = np.where(t >= 0.1, 10 * (1 - np.exp(-(t - 0.1) / 0.1)), 0.0)
    assert np.max(np.abs(v - expected)) < 1e-3


def test_figure1_oscillators_ring_as_designed(simulate):
    r = simulate("oscillators_fig1.yaml")
    t = r.time
    # electrical: step 1 V into series RLC, zeta = R/2*sqrt(C/L) = 0.1
    assert r["C1.v"].max() == pytest.approx(1 + overshoot(0.1), rel=2e-3)
    # hydraulic: 1 bar -> 10 bar through R, I into V/K, zeta = R/2*sqrt(V/K/I) = 0.0408
    zeta_h = 1e8 / 2 * math.sqrt(1e-3 / 1.5e9 / 1e6)
    assert r["volume.p"].max() == pytest.approx(1e6 + 9e5 * overshoot(zeta_h), rel=2e-3)
    # translational: released from 10 mm; half period pi/omega_d with omega_d = sqrt(c/m - (d/2m)^2)
    s = r["mass.s"]
    crossings = t[1:][np.diff(np.sign(s)) != 0]
    half = math.pi / math.sqrt(1000 - 1)
    assert np.diff(crossings)[:3] == pytest.approx([half] * 3, abs=2e-3)


def test_drivetrain_stops_4_5_s_after_the_brake_step(simulate):
    r = simulate("drivetrain_brake.yaml")
    t, v = r.time, r["vehicle.v"]
    assert np.interp(0.99, t, v) == pytest.approx(100 / 3.6, rel=1e-6)
    decel = 0.4 * 0.1 * 2 * 28000 / 0.3 / (1200 + 1 / 0.3**2)
    stop = t[np.argmax(v < 1e-3)]
    assert stop == pytest.approx(1 + (100 / 3.6) / decel, abs=0.02)
