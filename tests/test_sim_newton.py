"""Nonlinear algebraic loops far from their start values: damped Newton, continuation along the
output grid and the trajectory, source stepping at the start (docs/compiler.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from sim_fixtures import comp, model
from sra_aug.sim.compile import compile_model

IDS, VT, RPAR = 1e-6, 0.04, 1e8  # the library Diode's defaults


def _diode_current(v):
    """The library Diode's law (the exponential continued by its tangent above 15*Vt)."""
    x = v / VT
    e = math.exp(15.0) * (1.0 + x - 15.0) if x > 15.0 else math.exp(x)
    return IDS * (e - 1.0) + v / RPAR


def _load_voltage(vs: float) -> float:
    """scipy reference: the diode voltage v solves (vs - v)/1100 = i_D(v); the load has 1000*i."""
    v = brentq(lambda v: _diode_current(v) - (vs - v) / 1100.0, -abs(vs) - 1.0, abs(vs) + 1.0, xtol=1e-15)
    return 1000.0 * (vs - v) / 1100.0


def _rectifier(source, params, t_end):
    return model([
        comp("V1", source, params),
        comp("R1", "electrical.Resistor", {"R": 100.0}),
        comp("D1", "electrical.Diode"),
        comp("RL", "electrical.Resistor", {"R": 1000.0}),
        comp("G", "electrical.Ground"),
    ], [[("V1", "p"), ("R1", "p")], [("R1", "n"), ("D1", "p")], [("D1", "n"), ("RL", "p")],
        [("RL", "n"), ("V1", "n"), ("G", "p")]], t_end=t_end)


@pytest.mark.parametrize("amplitude", [5.0, 50.0])
def test_diode_behind_a_sine_matches_a_per_step_root_solve(amplitude):
    m = _rectifier("electrical.SineVoltage", {"V": amplitude, "f": 1.0}, t_end=1.0)
    m.outputs[:] = ["RL.v"]
    r = compile_model(m).simulate()
    ref = np.array([_load_voltage(amplitude * math.sin(2 * math.pi * t)) for t in r.time])
    span = ref.max() - ref.min()
    assert np.max(np.abs(r["RL.v"] - ref)) <= 1e-4 * span


def test_source_stepping_solves_a_loop_that_newton_cannot_start():
    # 50 V constant: from 0 A the diode's residual holds exp(1250) (not finite): plain and damped
    # Newton have nowhere to start; stepping the source from 0 V reaches the solution
    m = _rectifier("electrical.ConstantVoltage", {"V": 50.0}, t_end=1.0)
    m.outputs[:] = ["RL.v"]
    r = compile_model(m).simulate()
    np.testing.assert_allclose(r["RL.v"], _load_voltage(50.0), rtol=1e-9)


def test_charging_through_a_diode_is_followed_along_the_trajectory():
    # a 1 uF capacitor across the load: its voltage rises by tens of volts within one output
    # interval; the output grid is solved by walking the trajectory (bisecting where needed)
    m = _rectifier("electrical.ConstantVoltage", {"V": 50.0}, t_end=0.01)
    cap = comp("C1", "electrical.Capacitor", {"C": 1e-6}, init={"v": 0.0})
    m.components["C1"] = cap
    m.nodes[2].append(("C1", "p"))
    m.nodes[3].append(("C1", "n"))
    m.outputs[:] = ["RL.v", "C1.v"]
    r = compile_model(m).simulate()
    assert r["C1.v"][0] == 0.0
    # the end is the steady state of the resistive circuit
    assert abs(r["RL.v"][-1] - _load_voltage(50.0)) < 1e-6 * 50.0


def test_a_loop_without_solution_names_time_unknowns_and_components():
    from sim_fixtures import NoRoot
    from sra_aug.errors import SimulationError

    with pytest.raises(SimulationError, match=r"t = 0: a nonlinear algebraic loop does not converge; unknowns and "
                                              r"equations: n\.y \| .* \| components 'n'"):
        compile_model(model([comp("n", NoRoot)], [], t_end=1.0)).simulate()


def test_per_scenario_starts_broadcast_against_residuals_over_times_and_scenarios():
    """A batch's outputs: the start values are one column per scenario (n, B), the residuals run
    over the output grid and the scenarios (T, B); each grid point starts from its scenario's
    column (this used to be a broadcasting error)."""
    from sra_aug.sim.runtime import newton

    c = np.array([[1.0, 4.0, 9.0], [2.0, 5.0, 10.0], [3.0, 6.0, 11.0], [4.0, 7.0, 12.0]])  # (T=4, B=3)
    z0 = np.array([[1.0, 2.0, 3.0]])  # one unknown, a start per scenario
    z = newton(lambda z: ([z[0] * z[0] - c], [[2.0 * z[0]]]), z0, 0, 0.0)
    np.testing.assert_allclose(z[0], np.sqrt(c), rtol=1e-12)
