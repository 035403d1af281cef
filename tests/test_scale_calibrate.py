"""The run-based correction of scales: the search on synthetic level curves, and on models whose
amplitude estimate misses (a moving mass, a step into a short)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scale_models import augmented
from sra_aug.scale import scale_model
from sra_aug.scale.calibrate import CONTACT_BAND, MAX_RUNS, Curve, search_contact, search_strength
from sra_aug.scale.estimate import STICK_FACTOR, Estimate
from sra_aug.scale.nominal import rate, with_all_outputs
from sra_aug.scale.verify import MAX_FRACTION, SENSITIVE_CHANGE, SETTLE_FRACTION, Check, _settled_level
from sra_aug.scenario import run
from sra_aug.sim.result import Result

CURVES = {
    # level of a node under a conductance g against a resistance 1/g0: 1/(1 + g/g0)^n
    "power": lambda g, g0, n: (1.0 + g / g0) ** -n,
    # a level that decays exponentially with the strength (a switch-like fault)
    "exponential": lambda g, g0, n: math.exp(-n * g / g0),
}


def _check(scale: float, at_1: float | None, at_01: float | None, nominal: float = 1.0) -> Check:
    return Check("f", "kind", scale, "feature", nominal, at_1, at_01, False, None, 1.0, at_1 is not None)


def _estimate(scale: float) -> Estimate:
    return Estimate("f", "kind", "S", scale, scale, "force", "rule")


@settings(max_examples=60, deadline=None)
@given(shape=st.sampled_from(sorted(CURVES)), n=st.sampled_from([0.5, 1.0, 2.0]),
       g0=st.floats(1e-6, 1e6), start=st.floats(-4, 4))
def test_strength_search_lands_where_both_claims_hold(shape, n, g0, start):
    def level(g):
        return CURVES[shape](g, g0, n)

    crossing = g0 * (MAX_FRACTION ** (-1.0 / n) - 1.0) if shape == "power" else -g0 * math.log(MAX_FRACTION) / n
    s0 = crossing * 10.0 ** start
    runs = []

    def run_once(scale, intensity):
        runs.append(scale)
        return level(intensity * scale)

    scale, used = search_strength(_estimate(s0), _check(s0, level(s0), level(0.1 * s0)), False, run_once)
    assert used == len(runs) <= MAX_RUNS
    assert scale is not None
    assert level(scale) < MAX_FRACTION <= level(0.1 * scale)  # maximal at 1, not yet at 0.1


def test_a_discrete_fault_needs_only_the_maximal_claim():
    g0 = 2.0
    scale, _ = search_strength(_estimate(1.0), _check(1.0, 1 / (1 + 1 / g0), None), True,
                               lambda s, a: 1.0 / (1.0 + s / g0))
    assert scale is not None and 1.0 / (1.0 + scale / g0) < MAX_FRACTION


def test_runs_that_fail_above_a_strength_bound_the_search():
    # the level keeps falling, but runs above 50 fail (a stiff blow-up): the search stays below
    tried = []

    def run_once(scale, intensity):
        tried.append(scale)
        return None if intensity * scale > 50.0 else 1.0 / (1.0 + intensity * scale)

    scale, _ = search_strength(_estimate(1.0), _check(1.0, 0.5, 1 / 1.1), False, run_once)
    # crossing at g = 99 is beyond the bound: no scale can be maximal and solvable
    assert scale is None
    assert max(tried) <= 1e4 and len(tried) == MAX_RUNS


def test_the_first_row_failing_to_run_counts_as_too_strong():
    scale, _ = search_strength(_estimate(1e6), _check(1e6, None, None), False,
                               lambda s, a: None if a * s > 1e5 else 1.0 / (1.0 + a * s))
    assert scale is not None and scale <= 1e5 and 1.0 / (1.0 + scale) < MAX_FRACTION


@pytest.mark.parametrize("loop", [1e-3, 1.0, 1e4])
def test_contact_search_brings_the_flow_at_0_1_into_the_sensitive_band(loop):
    # a contact in series with a loop resistance: flow at 0.1 over nominal = loop / (loop + R_added)
    def flow(scale, intensity):
        added = (intensity * scale) / (1.0 - intensity)
        return loop / (loop + added)

    s0 = 1e-3 * loop  # far too small: 0.1 changes nothing
    scale, _ = search_contact(_estimate(s0), _check(s0, 0.0, flow(s0, 0.1)), flow)
    assert scale is not None
    level = flow(scale, 0.1)
    assert CONTACT_BAND[0] <= level < CONTACT_BAND[1]
    assert 1 - level > SENSITIVE_CHANGE and level > MAX_FRACTION  # the claim's own terms


def test_curve_interpolates_the_crossing_in_log_log():
    curve = Curve()
    curve.add(1.0, 1.0)
    curve.add(100.0, 1e-4)  # level = 1/g^2: the crossing of 1e-2 is at g = 10
    assert curve.next_strength(1e-2) == pytest.approx(10.0)
    curve.add(1e4, 0.0)  # a level of exactly zero is floored, not a log error
    lo, hi = curve.bracket(1e-2)
    assert lo == (1.0, 1.0) and hi[0] == 100.0


def test_settled_level_ignores_the_spike_an_event_leaves_on_the_grid():
    # a step into a held node: the output grid has the event twice (before, after) and the solver
    # resolved the decay far below one output interval
    t = np.array([0.0, 0.2, 0.5, 0.5, 0.6, 0.8, 1.0])
    spike = np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0])
    view = _view(t, spike)
    assert _settled_level(view, spike) == 0.0
    level = np.array([2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0])
    assert _settled_level(view, level) == pytest.approx(2.0)


def _view(t, x):
    class _Nominal:  # the verification reads only the result's time axis here
        result = Result(t, {"x": x})

    return _Nominal()


M_MOVING, V_MOVING, F_MOVING, T_MOVING = 10.0, 2.0, 50.0, 1.0  # kg, m/s, N, s
MOVING_MASS = f"""
sra: 1
model: moving_mass
components:
  - {{name: push, type: translational.ConstantForce, params: {{F: {F_MOVING}}}}}
  - {{name: mass, type: translational.Mass, params: {{m: {M_MOVING}}}, init: {{v: {V_MOVING}}}}}
connections:
  - [push.flange, mass.flange_a]
experiment: {{t_end: {T_MOVING}}}
"""


def test_sticking_a_moving_mass_is_corrected_to_stop_it_within_the_settling_time():
    # the amplitude estimate (STICK_FACTOR x the 50 N through the node) stops the 10 kg, 2 m/s mass
    # only after m*v0/(5F - F) = 0.1 s, past the settling window (5 % of 1 s). Stopping it in time
    # needs friction >= F + m*v0/(0.05 s) = 450 N; at 0.1 the mass must still be moving then, so the
    # scale is below 10 x 450 N.
    outcome = scale_model(augmented(MOVING_MASS, ("sticking",)))
    (est,) = outcome.estimates
    (row,) = outcome.checks
    assert est.figures["through"] == pytest.approx(F_MOVING, rel=1e-6)
    assert est.figures["level_at_1"] > MAX_FRACTION  # the first estimate missed
    window = SETTLE_FRACTION * T_MOVING
    needed = F_MOVING + M_MOVING * V_MOVING / window
    assert STICK_FACTOR * F_MOVING < needed <= est.scale < 10.0 * needed
    assert row.passed
    stuck = run(with_all_outputs(outcome.netlist), {"sticking1.intensity": 1.0})
    v = rate(stuck.time, stuck["mass.flange_a.s"])
    assert np.max(np.abs(v[stuck.time >= window])) < MAX_FRACTION * row.nominal


def test_a_failure_inside_the_bracket_lowers_the_search_without_repeating_a_run():
    # the level 1/(1 + g/0.3) crosses 1 % at g = 29.7; the row's runs at 100 and 10 ran, but every
    # run between 25 and 60 fails (a stiff window): the search must go below it, never rerun a point
    tried = []

    def run_once(scale, intensity):
        g = intensity * scale
        tried.append(g)
        return None if 25.0 < g < 60.0 else 1.0 / (1.0 + g / 0.3)

    level = lambda g: 1.0 / (1.0 + g / 0.3)  # noqa: E731
    search_strength(_estimate(100.0), _check(100.0, level(100.0), level(10.0)), False, run_once)
    assert len(set(tried)) == len(tried)
