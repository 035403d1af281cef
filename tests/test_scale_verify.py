"""The verification table's claims against separate runs and closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from scale_models import (DIVIDER, F_PUSH, LC_STAGE, LEAKY_VOLUME, MASS, Q0, R1, R2, R_LC, R_LINE, V0, PUSHED_MASS,
                          augmented)
from rules_models import open_conductance
from sra_aug.scale import scale_model
from sra_aug.scale.estimate import SHORT_FACTOR, STICK_FACTOR
from sra_aug.scale.nominal import rate, with_all_outputs
from sra_aug.scale.verify import MAX_FRACTION, SETTLE_FRACTION
from sra_aug.scenario import run


def _window(result, x):
    t = result.time
    keep = t >= t[0] + SETTLE_FRACTION * (t[-1] - t[0])
    return t[keep], np.abs(x[keep])


def _settled(result, x):
    return float(np.max(_window(result, x)[1]))


def _settled_mean(result, x):
    """Time average over the settled window, each output interval weighted by its end value."""
    t, y = _window(result, x)
    return float(np.sum(y[1:] * np.diff(t)) / (t[-1] - t[0]))


def _row(outcome, name):
    return next(c for c in outcome.checks if c.fault == name)


def test_sticking_stops_the_pushed_mass():
    outcome = scale_model(augmented(PUSHED_MASS, ("sticking",)))
    row = _row(outcome, "sticking1")
    scaled = with_all_outputs(outcome.netlist)
    stuck = run(scaled, {"sticking1.intensity": 1.0})
    speed = rate(stuck.time, stuck["mass.flange_a.s"])
    assert row.at_1 == pytest.approx(_settled(stuck, speed), rel=1e-6, abs=1e-9)
    assert row.at_1 < MAX_FRACTION * row.nominal and row.maximal
    # at intensity 0.1 the friction is 0.1*STICK_FACTOR*F: the mass accelerates at (F - 0.2F)/m
    expected = (F_PUSH - 0.1 * STICK_FACTOR * F_PUSH) / MASS * 1.0
    assert row.at_01 == pytest.approx(expected, rel=2e-2)
    assert row.sensitive
    assert row.nominal == pytest.approx(F_PUSH / MASS, rel=1e-2)


def test_short_to_ground_pulls_the_divider_node_down():
    outcome = scale_model(augmented(DIVIDER, ("short_to_ground",)), faults=["shortToGround2"])
    row = _row(outcome, "shortToGround2")
    g = SHORT_FACTOR / (R1 * R2 / (R1 + R2))
    # node voltage with a conductance a*g to ground: V0 / (1 + R1/R2 + a*g*R1)
    for a, measured in ((1.0, row.at_1), (0.1, row.at_01)):
        assert measured == pytest.approx(V0 / (1 + R1 / R2 + a * g * R1), rel=1e-3)
    shorted = run(with_all_outputs(outcome.netlist), {"shortToGround2.intensity": 1.0})
    assert row.at_1 == pytest.approx(_settled_mean(shorted, shorted["R1.n.v"]), rel=1e-9)
    assert row.maximal and row.sensitive and row.solvable and row.passed


def test_leak_drains_the_volume():
    outcome = scale_model(augmented(LEAKY_VOLUME, ("leakage",)), faults=["leakage1"])
    row = _row(outcome, "leakage1")
    g = SHORT_FACTOR / R_LINE
    # steady pressure with the leak: q0 / (1/R + a*g); the volume settles in V/(K*(1/R + g)) << the run
    assert row.at_1 == pytest.approx(Q0 / (1 / R_LINE + g), rel=2e-2)
    assert row.nominal == pytest.approx(Q0 * R_LINE, rel=1e-6)
    assert row.maximal and row.sensitive and row.passed


def test_loose_contact_opens_and_halves_as_documented():
    outcome = scale_model(augmented(DIVIDER, ("loose_contact",)), faults=["looseContact6"])
    row = _row(outcome, "looseContact6")
    scale = R2  # the loop resistance: added (scale*a)/(1 - a) in series with R1 + R2
    for a, measured in ((0.1, row.at_01),):
        r_added = scale * a / (1 - a)
        assert measured == pytest.approx(V0 / (R1 + R2 + r_added), rel=1e-3)
    # open: only the contact's insulation conductance (if it has one) carries V0 / (R1 + R2 + 1/G_open)
    assert row.at_1 <= V0 * open_conductance("faults.electrical.LooseContact") + 1e-12 and row.maximal
    half = run(with_all_outputs(outcome.netlist), {"looseContact6.intensity": 0.5})
    assert _settled(half, half["R2.n.i"]) == pytest.approx(V0 / (R1 + R2 + scale), rel=1e-3)


def test_accuracy_loss_of_a_sine_from_its_range():
    """Offset: y - u = a*scale exactly; quantisation with a step of 1.8 ranges rounds the whole
    sine to 0, so the error is |u| itself, at most the amplitude."""
    from scale_models import AMPLITUDE, SINE_LAG

    outcome = scale_model(augmented(SINE_LAG, ("offset", "quantisation"), ("signal",)))
    offset, quant = _row(outcome, "offset1"), _row(outcome, "quantisation1")
    span = 2 * AMPLITUDE
    assert offset.scale == pytest.approx(span, rel=1e-3)
    assert offset.at_1 == pytest.approx(offset.scale, rel=1e-9)
    assert offset.at_01 == pytest.approx(0.1 * offset.scale, rel=1e-9)
    assert quant.scale == pytest.approx(1.8 * span, rel=1e-3)
    assert quant.at_1 == pytest.approx(AMPLITUDE, rel=1e-3)
    assert offset.passed and quant.passed


def test_short_at_an_lc_node_is_corrected_to_the_dc_resistance_behind_the_inductor():
    # the nominal amplitudes at the L-C node see about sqrt(L/C); the settled level under a short is
    # set by the resistance behind the inductor, R_LC: V0 * 1/(1 + G*R_LC) once the short holds, so
    # the claims (below 1 % at G, at least 1 % at G/10) ask 99/R_LC < G <= 990/R_LC
    outcome = scale_model(augmented(LC_STAGE, ("short_to_ground",)), faults=["shortToGround3"])
    (est,) = [e for e in outcome.estimates if e.fault == "shortToGround3"]
    row = _row(outcome, "shortToGround3")
    assert est.figures["resistance"] > 2 * R_LC  # the amplitude estimate alone misses 1 %
    assert est.figures["level_at_1"] > MAX_FRACTION and est.figures["runs"] >= 1
    assert 99.0 / R_LC < est.scale <= 990.0 / R_LC
    assert row.at_1 == pytest.approx(row.nominal / (1 + est.scale * R_LC), rel=0.03)
    assert row.maximal and row.sensitive and row.passed
    shorted = run(with_all_outputs(outcome.netlist), {"shortToGround3.intensity": 1.0})
    assert row.at_1 == pytest.approx(_settled_mean(shorted, shorted["L1.n.v"]), rel=1e-6)
    assert next(f for f in outcome.netlist.faults if f.name == "shortToGround3").scale == est.scale