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
