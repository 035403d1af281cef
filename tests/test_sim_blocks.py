"""BLT ordering and algebraic loops: linear blocks solved exactly, nonlinear ones by Newton."""

from __future__ import annotations

import networkx as nx
import numpy as np
from scipy.optimize import brentq

from sim_fixtures import ConstantVoltage, Orifice, PressureSource, comp, model
from sra_aug.library.components import electrical as el
from sra_aug.sim.blt import Linear, Newton, strongly_connected
from sra_aug.sim.compile import compile_model


def test_tarjan_matches_networkx_on_a_random_graph():
    rng = np.random.default_rng(3)
    n = 60
    succ = [sorted(set(rng.integers(0, n, size=2).tolist()) - {i}) for i in range(n)]
    comps = strongly_connected(n, succ)
    g = nx.DiGraph([(i, j) for i in range(n) for j in succ[i]])
    g.add_nodes_from(range(n))
    assert sorted(map(sorted, comps)) == sorted(map(sorted, nx.strongly_connected_components(g)))
    # dependencies first: every edge points to the same or an earlier component
    where = {v: k for k, c in enumerate(comps) for v in c}
    assert all(where[j] <= where[i] for i in range(n) for j in succ[i])


def test_resistor_ladder_is_one_linear_block_solved_exactly():
    # V -- R1 -- a -- R3 -- b ;  a -- R2 -- gnd ; b -- R4 -- gnd
    R = {"R1": 1.0, "R2": 2.0, "R3": 3.0, "R4": 4.0}
    m = model([comp("V", ConstantVoltage, {"V": 10.0}), comp("G", el.Ground)] +
              [comp(k, el.Resistor, {"R": v}) for k, v in R.items()],
              [[("V", "p"), ("R1", "p")], [("R1", "n"), ("R2", "p"), ("R3", "p")], [("R3", "n"), ("R4", "p")],
               [("V", "n"), ("R2", "n"), ("R4", "n"), ("G", "p")]], t_end=0.1)
    cm = compile_model(m)
    r = cm.simulate()
    # nodal analysis by hand: G @ [va, vb] = [10/R1, 0]
    G = np.array([[1 / 1 + 1 / 2 + 1 / 3, -1 / 3], [-1 / 3, 1 / 3 + 1 / 4]])
    va, vb = np.linalg.solve(G, [10.0, 0.0])
    np.testing.assert_allclose(r["R2.v"], va, rtol=1e-12)
    np.testing.assert_allclose(r["R4.v"], vb, rtol=1e-12)
    np.testing.assert_allclose(r["R1.i"], r["R2.i"] + r["R3.i"], rtol=1e-12)


def test_orifice_network_is_solved_by_newton_with_tearing():
    # source -> o1 -> node -> (o2 || o3) -> tank at 0
    k1, k2, k3, p0, dtr = 1e-6, 2e-6, 5e-7, 1e6, 10.0
    m = model([comp("ps", PressureSource, {"p": p0}), comp("tank", PressureSource, {"p": 0.0}),
               comp("o1", Orifice, {"k": k1, "dp_tr": dtr}), comp("o2", Orifice, {"k": k2, "dp_tr": dtr}),
               comp("o3", Orifice, {"k": k3, "dp_tr": dtr})],
              [[("ps", "port"), ("o1", "port_a")], [("o1", "port_b"), ("o2", "port_a"), ("o3", "port_a")],
               [("o2", "port_b"), ("o3", "port_b"), ("tank", "port")]], t_end=0.1)
    cm = compile_model(m)
    newton = [b for b in _blocks(cm) if isinstance(b, Newton)]
    assert len(newton) == 1 and len(newton[0].torn) < len(newton[0].vars)
    r = cm.simulate()

    def law(k, dp):
        return k * dp / (dp * dp + dtr * dtr) ** 0.25

    p_mid = brentq(lambda p: law(k1, p0 - p) - law(k2, p) - law(k3, p), 0.0, p0, xtol=1e-9)
    np.testing.assert_allclose(r["o2.dp"], p_mid, rtol=1e-8)
    np.testing.assert_allclose(r["o1.q"], law(k1, p0 - p_mid), rtol=1e-8)
    np.testing.assert_allclose(r["o1.q"], r["o2.q"] + r["o3.q"], rtol=1e-10)


def _blocks(cm):
    from sra_aug.sim.alias import eliminate_aliases
    from sra_aug.sim.blt import sort_blocks
    from sra_aug.sim.flatten import flatten
    from sra_aug.sim.structure import analyse

    flat = flatten(cm.model)
    ar = eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    sys = analyse(ar.equations, ar.origins, flat.is_parameter, str)
    return sort_blocks(sys.equations, sys.origins, sys.unknowns, sys.match, None)


def test_linear_block_kind_is_chosen_for_the_ladder():
    m = model([comp("V", ConstantVoltage, {"V": 1.0}), comp("G", el.Ground), comp("R1", el.Resistor),
               comp("R2", el.Resistor), comp("R3", el.Resistor)],
              [[("V", "p"), ("R1", "p")], [("R1", "n"), ("R2", "p"), ("R3", "p")],
               [("V", "n"), ("R2", "n"), ("R3", "n"), ("G", "p")]])
    assert any(isinstance(b, Linear) for b in _blocks(compile_model(m)))
