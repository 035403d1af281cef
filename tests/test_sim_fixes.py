"""Regression tests of reported compiler bugs, each against a closed form or a hand calculation."""

from __future__ import annotations

import numpy as np

from sim_fixtures import ConstantVoltage, comp, model
from sra_aug.library.components import electrical as el
from sra_aug.sim.compile import compile_model


def test_state_rows_through_a_linear_block_and_affine_rows_mix():
    # C1 is charged through a resistor network that forms a linear block (its row stays code);
    # C2 through one resistor (an affine row): the offsets b(p) must still have one entry per state
    R1, R2, R3, R5, Ca, Cb, V = 1.0, 2.0, 3.0, 4.0, 0.5, 0.25, 6.0
    m = model([comp("V", ConstantVoltage, {"V": V}), comp("G", el.Ground),
               comp("R1", el.Resistor, {"R": R1}), comp("R2", el.Resistor, {"R": R2}),
               comp("R3", el.Resistor, {"R": R3}), comp("R5", el.Resistor, {"R": R5}),
               comp("C1", el.Capacitor, {"C": Ca}), comp("C2", el.Capacitor, {"C": Cb})],
              [[("V", "p"), ("R1", "p"), ("R5", "p")], [("R1", "n"), ("R2", "p"), ("R3", "p")],
               [("R3", "n"), ("C1", "p")], [("R5", "n"), ("C2", "p")],
               [("V", "n"), ("R2", "n"), ("C1", "n"), ("C2", "n"), ("G", "p")]], t_end=5.0, rtol=1e-8, atol=1e-10)
    r = compile_model(m).simulate()
    t = r.time
    # Thevenin equivalent seen by C1: V*R2/(R1+R2) behind R1||R2 + R3
    vth, rth = V * R2 / (R1 + R2), R1 * R2 / (R1 + R2) + R3
    np.testing.assert_allclose(r["C1.v"], vth * (1 - np.exp(-t / (rth * Ca))), atol=1e-6)
    np.testing.assert_allclose(r["C2.v"], V * (1 - np.exp(-t / (R5 * Cb))), atol=1e-6)


def test_state_rows_through_a_newton_block_and_affine_rows_mix():
    # a volume filled through two equal orifices in series (the middle pressure is a Newton block,
    # so the volume's row is generated code) next to two RC circuits whose rows are affine
    from scipy.integrate import solve_ivp

    from sim_fixtures import Orifice, PressureSource

    k, dtr, p0, V, K, R, C = 1e-6, 10.0, 1e6, 1.0, 1.5e9, 2.0, 0.25
    m = model([comp("ps", PressureSource, {"p": p0}), comp("o1", Orifice, {"k": k, "dp_tr": dtr}),
               comp("o2", Orifice, {"k": k, "dp_tr": dtr}), comp("vol", "hydraulic.Volume", {"V": V, "K": K},
                                                                  init={"p": 0.0}),
               comp("U", ConstantVoltage, {"V": 1.0}), comp("R1", el.Resistor, {"R": R}),
               comp("C1", el.Capacitor, {"C": C}), comp("R5", el.Resistor, {"R": 2 * R}),
               comp("C2", el.Capacitor, {"C": C}), comp("G", el.Ground)],
              [[("ps", "port"), ("o1", "port_a")], [("o1", "port_b"), ("o2", "port_a")], [("o2", "port_b"), ("vol", "port")],
               [("U", "p"), ("R1", "p"), ("R5", "p")], [("R1", "n"), ("C1", "p")], [("R5", "n"), ("C2", "p")],
               [("U", "n"), ("C1", "n"), ("C2", "n"), ("G", "p")]], t_end=1.0, rtol=1e-9, atol=1e-9)
    r = compile_model(m).simulate()

    def law(dp):
        return k * dp / (dp * dp + dtr * dtr) ** 0.25

    # equal orifices share the drop equally
    ref = solve_ivp(lambda t, p: K / V * law((p0 - p) / 2), (0.0, 1.0), [0.0], rtol=1e-10, atol=1e-6, dense_output=True)
    np.testing.assert_allclose(r["vol.p"], ref.sol(r.time)[0], rtol=1e-5, atol=1e-3 * p0 * 1e-3)
    np.testing.assert_allclose(r["C1.v"], 1 - np.exp(-r.time / (R * C)), atol=1e-7)
    np.testing.assert_allclose(r["C2.v"], 1 - np.exp(-r.time / (2 * R * C)), atol=1e-7)
