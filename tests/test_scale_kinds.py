"""Scale estimates and verification rows of gain error, delay, loose coupling, backlash, fouling
and pad friction loss, against hand calculations, closed forms and separate runs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scale_models import (AMPLITUDE, BRAKED_FLYWHEEL, F_PUSH, G_FILM, G_WALL, H_STEP, HEATED_WALL,
                          HEATED_WALL_PARAMETER, MASS, MU,
                          PUSHED_MASS, R_EFF, SINE_LAG, STEP_SIGNAL, T_COLD, T_HOT, U_PRESS, augmented)
from sra_aug.scale import scale_model
from sra_aug.scale.estimate import DELAY_FLOOR, SHORT_FACTOR, lag_state
from sra_aug.scale.nominal import with_all_outputs
from sra_aug.scale.verify import MAX_FRACTION
from sra_aug.scenario import run

C_REG = 1e8  # N/m: the translational elements' default regularisation stiffness


def _only(outcome, name):
    est = next(e for e in outcome.estimates if e.fault == name)
    row = next((c for c in outcome.checks if c.fault == name), None)
    return est, row


def _deviation(netlist, element, overrides):
    r = run(with_all_outputs(netlist), overrides)
    return float(np.max(np.abs(r[f"{element}.y"] - r[f"{element}.u"])))


def test_lag_state_is_exact_for_a_ramp_on_an_uneven_grid_with_an_event_time():
    # tau*x' = u - x, u = 2t, x(0) = 0: x = 2*(t - tau*(1 - exp(-t/tau)))
    t = np.array([0.0, 0.01, 0.05, 0.05, 0.2, 0.7, 1.0])
    tau = 0.1
    x = lag_state(t, 2.0 * t, tau)
    assert x == pytest.approx(2.0 * (t - tau * (1.0 - np.exp(-t / tau))), rel=1e-12, abs=1e-15)


def test_gain_error_deviation_is_the_sine_range_at_intensity_1():
    outcome = scale_model(augmented(SINE_LAG, ("gain_error",), ("signal",)))
    est, row = _only(outcome, "gainError1")
    span = 2 * AMPLITUDE
    # y - u = a*scale*u: the range (2A) at a = 1 needs scale = 2A/A
    assert est.scale == pytest.approx(span / AMPLITUDE, rel=1e-3)
    assert row.at_1 == pytest.approx(est.scale * AMPLITUDE, rel=1e-3)
    assert row.at_01 == pytest.approx(0.1 * row.at_1, rel=1e-9)
    assert row.at_1 == pytest.approx(_deviation(outcome.netlist, "gainError1", {"gainError1.intensity": 1.0}))
    assert row.passed


def test_gain_error_of_a_zero_signal_is_kept():
    quiet = STEP_SIGNAL.replace(f"height: {H_STEP}", "height: 0.0")
    outcome = scale_model(augmented(quiet, ("gain_error",), ("signal",)), check=False)
    est, _ = _only(outcome, "gainError1")
    assert est.scale is None and "zero throughout" in est.rule


def _sine_lag_deviation(delay, t):
    """2|x - u| of the Pade delay of A*sin(wt) in closed form, x(0) = 0, tau = delay/2."""
    w, tau = 2 * math.pi * 2.0, 0.5 * delay
    u = AMPLITUDE * np.sin(w * t)
    x = AMPLITUDE / (1 + (w * tau) ** 2) * (np.sin(w * t) - w * tau * np.cos(w * t) + w * tau * np.exp(-t / tau))
    return float(np.max(2 * np.abs(x - u)))


def test_delay_of_a_sine_is_the_shortest_whose_deviation_reaches_the_range():
    outcome = scale_model(augmented(SINE_LAG, ("delay",), ("signal",)))
    est, row = _only(outcome, "delay1")
    span, dense = 2 * AMPLITUDE, np.linspace(0.0, 1.0, 200001)
    assert DELAY_FLOOR < est.scale < 1.0
    assert _sine_lag_deviation(est.scale, dense) == pytest.approx(span, rel=5e-3)
    assert _sine_lag_deviation(0.97 * est.scale, dense) < span
    assert row.at_1 == pytest.approx(span, rel=1e-2)
    assert row.at_01 == pytest.approx(0.1 * row.at_1, rel=1e-6)
    assert row.passed


def test_delay_of_a_step_is_the_floor_and_deviates_by_twice_the_step():
    outcome = scale_model(augmented(STEP_SIGNAL, ("delay",), ("signal",)))
    est, row = _only(outcome, "delay1")
    assert est.scale == pytest.approx(DELAY_FLOOR * 1.0)
    # the Pade state is continuous: right after the step y - u = 2(x - u) = -2H
    assert row.at_1 == pytest.approx(2 * H_STEP, rel=1e-2)
    assert row.at_01 == pytest.approx(0.2 * H_STEP, rel=1e-2)
    assert row.passed


def test_loose_coupling_deflects_by_the_travel_at_1_and_a_tenth_at_0_1():
    outcome = scale_model(augmented(PUSHED_MASS, ("loose_coupling",)), faults=["looseCoupling2"])
    est, row = _only(outcome, "looseCoupling2")
    travel = 0.5 * F_PUSH / MASS * 1.0 ** 2
    assert est.figures["range"] == pytest.approx(travel, rel=1e-6)
    assert est.scale == pytest.approx(F_PUSH / travel / C_REG, rel=1e-3)
    # a massless source pushes through the coupling: deflection F/c with the compliance
    # (1 + a*(1/scale - 1))/c_reg, settled within d_reg/c_reg = 0.1 ms
    for a, measured in ((1.0, row.at_1), (0.1, row.at_01)):
        assert measured == pytest.approx(F_PUSH * (1 + a * (1 / est.scale - 1)) / C_REG, rel=1e-3)
    assert row.passed


def test_backlash_opens_a_play_of_twice_the_travel():
    outcome = scale_model(augmented(PUSHED_MASS, ("backlash",)), faults=["backlash2"])
    est, row = _only(outcome, "backlash2")
    travel = 0.5 * F_PUSH / MASS
    assert est.scale == pytest.approx(2 * travel, rel=1e-3)
    # the massless source crosses the half play and presses on the spring with F
    for a, measured in ((1.0, row.at_1), (0.1, row.at_01)):
        assert measured == pytest.approx(0.5 * a * est.scale + F_PUSH / C_REG, rel=1e-3)
    assert row.passed


@pytest.mark.parametrize("model", [HEATED_WALL, HEATED_WALL_PARAMETER], ids=["input Gc", "parameter Gc"])
def test_fouling_adds_short_factor_own_resistances_in_series(model):
    outcome = scale_model(augmented(model, ("fouling",), ("component",)))
    r_wall, r_film, drive = 1 / G_WALL, 1 / G_FILM, T_HOT - T_COLD
    for name, own, other in (("wall.fouling", r_wall, r_film), ("film.fouling", r_film, r_wall)):
        est, row = _only(outcome, name)
        assert row.nominal == pytest.approx(drive / (own + other), rel=1e-6)
        for a, measured in ((1.0, row.at_1), (0.1, row.at_01)):
            assert measured == pytest.approx(drive / (own + other + a * est.scale), rel=1e-6)
        assert row.sensitive and row.passed
    # the wall dominates the loop: its fouling SHORT_FACTOR x R leaves (R_o + R)/(R_o + 201 R) < 1 %
    wall, _ = _only(outcome, "wall.fouling")
    assert wall.scale == pytest.approx(SHORT_FACTOR * r_wall, rel=1e-3) and "level_at_1" not in wall.figures
    # the film is a tenth of the loop: SHORT_FACTOR x its own resistance left 5 %, so the search
    # corrected it into the window the claims allow, 99 (R + R_o) < scale <= 990 (R + R_o)
    film, _ = _only(outcome, "film.fouling")
    assert film.figures["conductance"] == pytest.approx(G_FILM)
    loop = r_wall + r_film
    assert film.figures["level_at_1"] == pytest.approx(loop / (loop + SHORT_FACTOR * r_film), rel=1e-3)
    assert film.figures["level_at_1"] > MAX_FRACTION
    assert 99.0 * loop < film.scale <= 990.0 * loop


def test_pad_friction_loss_releases_the_sliding_brake():
    outcome = scale_model(augmented(BRAKED_FLYWHEEL, ("pad_friction_loss",), ("component",)))
    est, row = _only(outcome, "brake.pad_friction_loss")
    sliding = MU * R_EFF * 2 * U_PRESS  # the flywheel slides through the whole run
    assert est.scale == 1.0
    assert row.nominal == pytest.approx(sliding, rel=1e-6)
    assert row.at_1 == pytest.approx(0.0, abs=1e-9)
    assert row.at_01 == pytest.approx(0.9 * sliding, rel=1e-6)
    braked = run(with_all_outputs(outcome.netlist), {"brake.pad_friction_loss.intensity": 0.1})
    assert float(np.max(np.abs(braked["brake.flange_a.tau"]))) == pytest.approx(0.9 * sliding, rel=1e-6)
    assert row.passed


def test_couplings_at_a_fixed_flange_are_kept():
    outcome = scale_model(augmented(BRAKED_FLYWHEEL, ("loose_coupling", "backlash")), check=False)
    at_housing = [e for e in outcome.estimates if e.figures.get("range") == 0.0]
    assert {e.kind for e in at_housing} == {"loose_coupling", "backlash"}
    assert all(e.scale is None and "does not move" in e.rule for e in at_housing)


def test_base_unit_keeps_a_loose_coupling_and_gives_a_play_of_one_unit():
    # a loose coupling's scale is the fraction of its stiffness left: 1 would be the intact coupling
    outcome = scale_model(augmented(PUSHED_MASS, ("loose_coupling", "backlash")), method="base-unit", check=False)
    by_kind = {e.kind: e for e in outcome.estimates if e.fault.endswith("2")}
    assert by_kind["loose_coupling"].scale is None and "intact" in by_kind["loose_coupling"].rule
    assert by_kind["backlash"].scale == 1.0
