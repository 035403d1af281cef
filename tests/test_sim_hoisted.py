"""Linear algebraic blocks whose matrix depends on parameters only are inverted once per
parameter set (sra_aug/sim/compile.py, solve.bind_parameters): closed forms single and batched,
blocks whose matrix depends on a mode or a state keep their solve, a singular matrix is an error."""

from __future__ import annotations

import numpy as np
import pytest

from sra_aug.errors import SimulationError
from sra_aug.netlist.io import loads
from sra_aug.netlist.resolve import resolve
from sra_aug.sim.batch import simulate_batch
from sra_aug.sim.compile import compile_model

# the capacitor charges through two resistors in series: the node between them is a 2x2
# linear loop whose matrix holds only the resistances
SERIES = """
sra: 1
model: series_rc
components:
  - {name: V, type: electrical.ConstantVoltage, params: {V: 10}}
  - {name: R1, type: electrical.Resistor, params: {R: 1000}}
  - {name: R2, type: electrical.Resistor, params: {R: 1000}}
  - {name: C, type: electrical.Capacitor, params: {C: 1e-3}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
connections:
  - [V.p, R1.p]
  - [R1.n, R2.p]
  - [R2.n, C.p]
  - [C.n, V.n, G.p]
outputs: [C.v, R1.i]
experiment: {t_end: 4.0, rtol: 1e-9, atol: 1e-12}
"""

# the same with a switch instead of R2, closed at t = 0.5 s: the loop's matrix holds the mode
SWITCHED = """
sra: 1
model: switched_rc
components:
  - {name: V, type: electrical.ConstantVoltage, params: {V: 10}}
  - {name: R1, type: electrical.Resistor, params: {R: 1000}}
  - {name: S, type: electrical.Switch, params: {Ron: 1, Goff: 1e-3}}
  - {name: u, type: signal.Step, params: {height: 1, start_time: 0.5}}
  - {name: C, type: electrical.Capacitor, params: {C: 1e-3}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
connections:
  - [V.p, R1.p]
  - [R1.n, S.p]
  - [S.n, C.p]
  - [u.y, S.u]
  - [C.n, V.n, G.p]
outputs: [C.v]
experiment: {t_end: 3.0, rtol: 1e-9, atol: 1e-12}
"""

# e = 1 - x*(2 e) with the integrator's state x = t: a 2x2 loop whose matrix holds a state
STATE_LOOP = """
sra: 1
model: state_loop
components:
  - {name: r, type: signal.Constant, params: {k: 1}}
  - {name: one, type: signal.Constant, params: {k: 1}}
  - {name: I, type: signal.Integrator, params: {k: 1}}
  - {name: fb, type: signal.Feedback}
  - {name: K, type: signal.Gain, params: {k: 2}}
  - {name: P, type: signal.Product}
connections:
  - [r.y, fb.u1]
  - [fb.y, K.u]
  - [K.y, P.u1]
  - [I.y, P.u2]
  - [P.y, fb.u2]
  - [one.y, I.u]
outputs: [fb.y, I.y]
experiment: {t_end: 2.0, rtol: 1e-9, atol: 1e-12}
"""


def _compiled(text: str, name: str):
    return compile_model(resolve(loads(text, "yaml", f"{name}.yaml")))


def _series_closed_form(t, r1, r2, c=1e-3, v=10.0):
    tau = (r1 + r2) * c
    return v * (1.0 - np.exp(-t / tau)), v / (r1 + r2) * np.exp(-t / tau)


def test_constant_block_is_hoisted_and_gives_the_closed_form():
    cm = _compiled(SERIES, "series")
    assert cm.structure.linear_sizes == [2]
    assert "_linsolve" not in cm.structure.source  # no solve left in any generated function
    res = cm.simulate()
    vc, i = _series_closed_form(res.time, 1000.0, 1000.0)
    assert np.max(np.abs(res["C.v"] - vc)) < 1e-6 * 10.0
    assert np.max(np.abs(res["R1.i"] - i)) < 1e-6 * 5e-3


def test_batched_scenarios_each_get_their_own_inverse():
    cm = _compiled(SERIES, "series")
    pairs = [(1000.0, 1000.0), (500.0, 250.0), (3000.0, 10.0)]
    results = simulate_batch(cm, [{"R1.R": a, "R2.R": b} for a, b in pairs])
    for (r1, r2), res in zip(pairs, results):
        assert res.ok and res.stats["batched"] == 1.0
        vc, i = _series_closed_form(res.time, r1, r2)
        # the batch's order-3 method meets the closed form to a small multiple of its tolerance
        assert np.max(np.abs(res["C.v"] - vc)) < 1e-5 * 10.0, (r1, r2)
        assert np.max(np.abs(res["R1.i"] - i)) < 1e-5 * 10.0 / (r1 + r2), (r1, r2)


def test_mode_dependent_block_keeps_its_solve_and_the_closed_form():
    cm = _compiled(SWITCHED, "switched")
    assert cm.structure.linear_sizes == []
    assert "_linsolve" in cm.structure.source
    c, v, r1, ts = 1e-3, 10.0, 1000.0, 0.5
    tau_open, tau_closed = (r1 + 1.0 / 1e-3) * c, (r1 + 1.0) * c
    v_ts = v * (1.0 - np.exp(-ts / tau_open))

    def closed_form(t):
        return np.where(t <= ts, v * (1.0 - np.exp(-t / tau_open)), v + (v_ts - v) * np.exp(-(t - ts) / tau_closed))

    res = cm.simulate()
    assert np.max(np.abs(res["C.v"] - closed_form(res.time))) < 1e-6 * v
    (batched,) = simulate_batch(cm, [None])
    assert batched.ok and np.max(np.abs(batched["C.v"] - closed_form(batched.time))) < 1e-4 * v


def test_state_dependent_block_keeps_its_solve_and_the_closed_form():
    cm = _compiled(STATE_LOOP, "loop")
    assert cm.structure.linear_sizes == []
    res = cm.simulate()
    assert np.max(np.abs(res["I.y"] - res.time)) < 1e-9
    assert np.max(np.abs(res["fb.y"] - 1.0 / (1.0 + 2.0 * res.time))) < 1e-8


def test_singular_constant_matrix_is_a_clear_error():
    cm = _compiled(SERIES, "series")
    # R1 + R2 = 0: the node between the resistors is undetermined
    with pytest.raises(SimulationError, match=r"linear algebraic loop is singular.*R1\.v"):
        cm.simulate({"R2.R": -1000.0})


def test_singular_scenario_fails_alone_in_a_batch():
    cm = _compiled(SERIES, "series")
    good, bad, other = simulate_batch(cm, [{"R2.R": 1000.0}, {"R2.R": -1000.0}, {"R2.R": 250.0}])
    assert bad.status == "failed" and "singular" in bad.message
    for res, r2 in ((good, 1000.0), (other, 250.0)):
        assert res.ok
        vc, _ = _series_closed_form(res.time, 1000.0, r2)
        assert np.max(np.abs(res["C.v"] - vc)) < 1e-5 * 10.0


def test_parameter_only_subexpressions_are_computed_once_per_parameter_set():
    """A function of the states reads its parameter-only subexpressions from slots after the
    parameters (codegen.Hoist); ``hoisted`` fills them, and the values are those of the
    expression evaluated directly."""
    from sra_aug import expr as ex
    from sra_aug.sim import codegen, runtime
    from sra_aug.sim.build import _function

    x, a, b = ex.sym("x"), ex.sym("a"), ex.sym("b")
    names = {x: "x[0]", a: "p[0]", b: "p[1]"}
    value = ex.sin(x) * (a + b) / (b * b) + ex.exp(a * b) * x
    pre = codegen.Hoist(names, {}, 2)
    src = _function("f", "t, x, p, tb, m, g", [], [value], names, {}, hoist=pre)
    src += _function("hoisted", "p, tb", [], pre.nodes, names, {})
    body = src.split("def hoisted")[0]
    assert "p[0]" not in body and "p[1]" not in body  # only slots and the state
    assert len(pre.nodes) == 2  # (a + b)/b^2 and exp(a b)
    ns = runtime.namespace()
    exec(compile(src, "<test>", "exec"), ns)
    for av, bv, xv in ((0.3, 1.7, 0.4), (-2.0, 0.5, 3.0)):
        p = [av, bv] + list(ns["hoisted"]([av, bv], {}))
        got = ns["f"](0.0, [xv], p, {}, [], [])[0]
        assert got == pytest.approx(np.sin(xv) * (av + bv) / bv**2 + np.exp(av * bv) * xv, rel=1e-14)


def _many_gains(n: int) -> str:
    """der(x) = -x^2 * (k_1 + ... + k_n): one state, n + 2 (n - 1) parameters in its derivative."""
    comps = [f"  - {{name: c{i}, type: signal.Constant, params: {{k: {0.01 * (i + 1)}}}}}" for i in range(n)]
    comps += [f"  - {{name: a{i}, type: signal.Add}}" for i in range(n - 1)]
    conns = ["  - [c0.y, a0.u1]", "  - [c1.y, a0.u2]"]
    conns += [f"  - [a{i - 1}.y, a{i}.u1]\n  - [c{i + 1}.y, a{i}.u2]" for i in range(1, n - 1)]
    conns += [f"  - [a{n - 2}.y, P2.u2]", "  - [I.y, P1.u1, P1.u2]", "  - [P1.y, P2.u1]", "  - [P2.y, G.u]",
              "  - [G.y, I.u]"]
    return ("sra: 1\nmodel: many_gains\ncomponents:\n" + "\n".join(comps) + "\n"
            "  - {name: P1, type: signal.Product}\n  - {name: P2, type: signal.Product}\n"
            "  - {name: G, type: signal.Gain, params: {k: -1}}\n"
            "  - {name: I, type: signal.Integrator, params: {k: 1}, init: {y: 2}}\n"
            "connections:\n" + "\n".join(conns) + "\noutputs: [I.y]\n"
            "experiment: {t_end: 1.0, solver: BDF, rtol: 1e-9, atol: 1e-12}\n")


def test_parameters_do_not_count_against_the_analytic_jacobian():
    """A derivative of one state and 118 parameters keeps its analytic Jacobian (only states,
    unknowns and time count against the composition limit), and the run meets the closed form
    x(t) = x0 / (1 + x0 S t)."""
    n = 40
    cm = _compiled(_many_gains(n), "gains")
    assert cm.structure.analytic_jac and cm.structure.jac_rows.size == 1
    res = cm.simulate()
    total = sum(0.01 * (i + 1) for i in range(n))
    assert np.max(np.abs(res["I.y"] - 2.0 / (1.0 + 2.0 * total * res.time))) < 1e-7
