"""Nonlinear loops whose first tearing divides by a coefficient that the parameter values make
zero (a bridge fault kept in place at intensity 0): the strict tearing solves them, checked
against hand-built scipy references (docs/compiler.md, "Strict tearing").

The circuit: a source, R1 = 100 Ohm, the exponential Diode from node 1 to node 2 and a load
RL = 1 kOhm from node 2 to ground; beside the diode a branch of a Short fault S (conductance
G = intensity*scale) in series with R2 = 50 Ohm. Its first tearing solves the short's law for
the voltage between S and R2, dividing by G.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from sim_fixtures import LoopWithoutRoot, comp, model
from sra_aug import expr as ex
from sra_aug.errors import SimulationError
from sra_aug.sim.compile import compile_model
from test_sim_newton import _diode_current

R1, RL, R2 = 100.0, 1000.0, 50.0


def _circuit(source: str, params: dict, intensity: float):
    m = model([
        comp("V1", source, params),
        comp("R1", "electrical.Resistor", {"R": R1}),
        comp("D1", "electrical.Diode"),
        comp("S", "faults.electrical.Short", {"intensity": intensity}),
        comp("R2", "electrical.Resistor", {"R": R2}),
        comp("RL", "electrical.Resistor", {"R": RL}),
        comp("G", "electrical.Ground"),
    ], [[("V1", "p"), ("R1", "p")], [("R1", "n"), ("D1", "p"), ("S", "p")], [("S", "n"), ("R2", "p")],
        [("D1", "n"), ("R2", "n"), ("RL", "p")], [("RL", "n"), ("V1", "n"), ("G", "p")]], t_end=1.0)
    m.outputs[:] = ["RL.v", "R2.i"]
    return m


def _reference(vs: float, conductance: float) -> tuple[float, float]:
    """(load voltage, current through R2) by hand: node 1 at v1, the load at v2 = RL*(vs - v1)/R1;
    the source current (vs - v1)/R1 splits into the diode's and the branch's (v1 - v2)/(R2 + 1/G)."""
    branch = 0.0 if conductance == 0.0 else 1.0 / (R2 + 1.0 / conductance)

    def h(v1):
        v2 = RL * (vs - v1) / R1
        return (vs - v1) / R1 - _diode_current(v1 - v2) - branch * (v1 - v2)

    v1 = brentq(h, -abs(vs) - 1.0, abs(vs) + 1.0, xtol=1e-15)
    v2 = RL * (vs - v1) / R1
    return v2, branch * (v1 - v2)


def test_a_neutral_short_kept_in_place_is_solved_by_the_strict_tearing():
    """Before: 'a nonlinear algebraic loop does not converge' at t = 0 (the first tearing's
    residuals are NaN at every point, 0/0). Now the neutral short carries nothing and the load
    sees the diode circuit without the branch."""
    cm = compile_model(_circuit("electrical.ConstantVoltage", {"V": 5.0}, 0.0))
    assert "where that fails, strictly torn on" in cm.emit("blt")
    r = cm.simulate()
    v2, _ = _reference(5.0, 0.0)
    np.testing.assert_allclose(r["RL.v"], v2, rtol=1e-9)
    assert np.max(np.abs(r["R2.i"])) <= 1e-12


@pytest.mark.parametrize("intensity", [0.0, 0.5])
def test_one_compiled_loop_follows_a_sine_at_either_intensity(intensity):
    """The same compiled structure (as a sweep of the short's intensity uses it): at 0.5 the
    first tearing solves it, at 0 the strict one, at every point of a 5 V sine."""
    cm = compile_model(_circuit("electrical.SineVoltage", {"V": 5.0, "f": 1.0}, 0.0))
    r = cm.simulate({"S.intensity": intensity})
    scale = cm.values["S.scale"]
    ref = np.array([_reference(5.0 * math.sin(2 * math.pi * t), intensity * scale) for t in r.time])
    spans = (float(np.ptp(ref[:, 0])), float(np.ptp(ref[:, 0])) / RL)  # currents on the load current's scale
    for j, name in enumerate(("RL.v", "R2.i")):
        assert np.max(np.abs(r[name] - ref[:, j])) <= 1e-6 * spans[j], name
    if intensity:
        assert np.ptp(r["R2.i"]) > 1e-3  # the branch carries current: the short acts


def test_a_loop_that_neither_tearing_solves_names_time_unknowns_and_components():
    """k*z = y and z^2 + c + y - k*z = 0: no real solution for c > 0. The first tearing divides
    by k (0 here), the strict one tears y and z; both fail, and the error is the loop's."""
    cm = compile_model(model([comp("n", LoopWithoutRoot, {"k": 0.0})], [], t_end=1.0))
    assert "strictly torn on n.y, n.z" in cm.emit("blt")
    with pytest.raises(SimulationError, match=r"t = 0: a nonlinear algebraic loop does not converge; unknowns and "
                                              r"equations: n\.y, n\.z \| .* \| components 'n'"):
        cm.simulate()


# the drivetrain with all four fault classes, every fault element kept in place -------------------
FOUR_CLASSES = ("component", "connector", "bridge", "signal")


def _value(e, env: dict, memo: dict) -> float:
    """e evaluated at the values env (symbol -> float), relations as they are at that point: an
    evaluator of the expression tree of its own, not the compiler's generated code."""
    if e in memo:
        return memo[e]
    k, a = e.kind, e.args
    if k == "rel" and a[0] == "latch":  # at the start a latch (a backlash's play) holds where its set condition does
        memo[e] = _value(ex.latch_parts(e)[0], env, memo) > 0
        return memo[e]
    sub = [_value(c, env, memo) for c in ex.children(e)] if k not in ("const", "sym", "bool") else []
    if k == "const" or k == "bool":
        v = a[0]
    elif k == "sym":
        v = env[e]
    elif k == "add":
        v = a[0] + sum(coef * x for (coef, _), x in zip(a[1], sub))
    elif k == "mul":
        v = math.prod(sub)
    elif k == "pow":
        v = sub[0] ** sub[1]
    elif k == "fn":
        v = {"abs": abs, "min": min, "max": max, "sign": np.sign, "exp": math.exp, "sqrt": math.sqrt,
             "tanh": math.tanh}[a[0]](*sub)
    elif k == "rel":
        v = sub[0] > 0 if a[0] == ">" else sub[0] >= 0
    elif k == "if":
        v = sub[1] if sub[0] else sub[2]
    elif k in ("and", "or", "not"):
        v = {"and": lambda p, q: p and q, "or": lambda p, q: p or q, "not": lambda p: not p}[k](*sub)
    else:
        raise TypeError(f"no evaluation of {k} nodes in this test")
    memo[e] = v
    return v


def test_the_drivetrains_loop_of_44_unknowns_matches_scipy_on_its_own_equations():
    """The loop that failed at t = 0 (44 unknowns: the brake, the connector faults' relative
    motions, the couplings) solved again by scipy (MINPACK's Levenberg-Marquardt from zero) on the
    block's equations as the structural analysis gave them, evaluated here, with the states,
    parameters and inputs of the loop at t = 0: sra's solution is scipy's."""
    from scipy.optimize import root

    from sra_aug.scenario.prepare import prepare
    from sra_aug.sim.blt import Newton
    from sra_aug.sim.build import analyse_model
    from test_modelica_export import _as_written, _with_faults

    model, _ = _with_faults("drivetrain_brake", FOUR_CLASSES)
    resolved, params = prepare(*_as_written(model))
    a = analyse_model(resolved, None)
    block = max((b for b in a.blocks if isinstance(b, Newton)), key=lambda b: len(b.vars))
    assert len(block.vars) == 44 and block.fallback is not None
    unknowns = list(block.vars)
    sys = a.system
    eqs = [e for i, e in enumerate(sys.equations) if sys.unknowns[sys.match[i]] in set(unknowns)]
    # every other symbol of the loop is a parameter or a signal named by a variable of the model
    named = {}
    for n in a.flat.variables:
        e = a.table.value(ex.sym(n))
        if e.kind == "sym":
            named.setdefault(e, n)
    outside = sorted({s for e in eqs for s in ex.free_symbols(e)} - set(unknowns) - {ex.TIME}, key=ex.to_str)
    signals = [s for s in outside if not a.flat.is_parameter(s)]
    compared = [v for v in unknowns if v in named]  # the torques, forces and relative speeds
    assert len(compared) >= 30
    cm = compile_model(resolved, sorted({named[s] for s in signals} | {named[v] for v in compared}))
    r = cm.simulate(params, t_end=1e-4)
    env = {s: float(cm.values[s.args[0]] if s.args[0] not in params else params[s.args[0]])
           for s in outside if a.flat.is_parameter(s)}
    env.update({s: float(r[named[s]][0]) for s in signals})
    env[ex.TIME] = 0.0

    def residuals(z):
        point = {**env, **dict(zip(unknowns, z))}
        memo: dict = {}
        return [float(_value(e, point, memo)) for e in eqs]

    # Levenberg-Marquardt: with the acting backlash's play open (d_gap, 1e-4 of the contact's
    # damping) the hybrid method stalls from zero
    sol = root(residuals, np.zeros(len(unknowns)), method="lm", options={"xtol": 1e-13})
    assert sol.success, sol.message
    theirs = dict(zip(unknowns, sol.x))
    for v in compared:
        assert r[named[v]][0] == pytest.approx(theirs[v], rel=1e-8, abs=1e-8), named[v]
