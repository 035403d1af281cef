"""Regression tests of reported compiler bugs, each against a closed form or a hand calculation."""

from __future__ import annotations

import numpy as np
import pytest

from sim_fixtures import ConstantVoltage, comp, model
from sra_aug import expr as ex
from sra_aug.library.components import electrical as el
from sra_aug.library.types import Parameter, Port, Variable, define
from sra_aug.sim.compile import compile_model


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


def test_ideal_diode_rectifier_without_states_switches_at_the_zero_crossings():
    # half-wave rectifier: sine source, ideal diode, load resistor; no state at all
    V, f, R, Ron, Goff = 10.0, 50.0, 100.0, 1e-3, 1e-6
    m = model([comp("src", "electrical.SineVoltage", {"V": V, "f": f}),
               comp("D1", "electrical.Diode", {"Ron": Ron, "Goff": Goff}, structural={"ideal": True}),
               comp("R1", el.Resistor, {"R": R}), comp("G", el.Ground)],
              [[("src", "p"), ("D1", "p")], [("D1", "n"), ("R1", "p")], [("R1", "n"), ("src", "n"), ("G", "p")]],
              t_end=0.05)
    cm = compile_model(m)
    assert not cm.state_names and cm.structure.state_relations
    r = cm.simulate()
    t = r.time
    u = V * np.sin(2 * np.pi * f * t)
    on = r["D1.v"] > 0
    # the diode conducts exactly in the positive half-waves: i = u/(R + Ron), else u/(R + 1/Goff)
    i_exact = np.where(on, u / (R + Ron), u / (R + 1 / Goff))
    np.testing.assert_allclose(r["R1.i"], i_exact, rtol=1e-9, atol=1e-12)
    assert np.max(r["R1.i"]) > 0.99 * V / R
    # it switches at every zero of the sine: on at 0 (the relation leaves its threshold), off at 10 ms, ...
    times = [te for te, _ in r.events]
    np.testing.assert_allclose(times, [0.0, 0.01, 0.02, 0.03, 0.04], atol=1e-9)


def _two_brakes(R=1e12, V=2e-5, K=1.5e9, P=1e6, areas=(1.5e-3, 7e-4)):
    """A pressure step at t = 1 s into two calipers (pressure exactly 0 before), each pressing the
    disc brake of a spinning hub."""
    cs = [comp("pedal", "signal.Step", {"height": P, "start_time": 1.0}), comp("master", "hydraulic.SignalPressureSource")]
    nodes, mport = [[("pedal", "y"), ("master", "u")]], [("master", "port")]
    for k, A in zip("ab", areas):
        cs += [comp(f"line_{k}", "hydraulic.LaminarResistance", {"R": R}),
               comp(f"cal_{k}", "hydraulic.Volume", {"V": V, "K": K}, init={"p": 0.0}),
               comp(f"cyl_{k}", "hydraulic.Cylinder", {"A": A}), comp(f"mount_{k}", "translational.Fixed"),
               comp(f"clamp_{k}", "translational.ForceSensor"),
               comp(f"brake_{k}", "rotational.RegularisedBrake", {"mu": 0.4, "r_eff": 0.1, "w_eps": 0.5}, structural={"nSurfaces": 2}),
               comp(f"housing_{k}", "rotational.Fixed"), comp(f"hub_{k}", "rotational.Inertia", {"J": 1.0}, init={"w": 50.0})]
        mport.append((f"line_{k}", "port_a"))
        nodes += [[(f"line_{k}", "port_b"), (f"cal_{k}", "port"), (f"cyl_{k}", "port")],
                  [(f"cyl_{k}", "flange"), (f"clamp_{k}", "flange_a")], [(f"clamp_{k}", "flange_b"), (f"mount_{k}", "flange")],
                  [(f"clamp_{k}", "y"), (f"brake_{k}", "u")], [(f"hub_{k}", "flange_b"), (f"brake_{k}", "flange_a")],
                  [(f"brake_{k}", "flange_b"), (f"housing_{k}", "flange")]]
    nodes.append(mport)
    return model(cs, nodes, t_end=3.0, rtol=1e-8, atol=1e-8)


def test_brakes_whose_normal_force_rests_at_exactly_zero_engage_without_chatter():
    # both normal forces leave 0 at the same instant: each brake must engage once, at t = 1 s
    R, V, K, P, areas = 1e12, 2e-5, 1.5e9, 1e6, (1.5e-3, 7e-4)
    cm = compile_model(_two_brakes(R, V, K, P, areas))
    for solver in ("BDF", "Radau", "LSODA"):
        r = cm.simulate(solver=solver)
        assert len(r.events) <= 6, r.events
        tau = R * V / K
        for k, A in zip("ab", areas):
            gain = 0.4 * 0.1 * 2 * A * P  # brake torque at full pressure [N.m]
            t = r.time
            sel = (t > 1.0) & (t < 1.0 + 0.9 * 49.5 / gain)  # sliding, before the creep speed
            tp = t[sel] - 1.0
            w_exact = 50.0 - gain * (tp - tau * (1 - np.exp(-tp / tau)))
            np.testing.assert_allclose(r[f"hub_{k}.w"][sel], w_exact, atol=1e-3)
            # the hub comes to rest: a creep speed below w_eps
            assert abs(r[f"hub_{k}.w"][-1]) < 0.5


def _rolling(init_vehicle, init_hub, tau=30.0, m=1200.0, J=1.0, r=0.3):
    return model([comp("vehicle", "translational.Mass", {"m": m}, init=init_vehicle),
                  comp("wheel", "rotational.IdealRollingWheel", {"radius": r}),
                  comp("hub", "rotational.Inertia", {"J": J}, init=init_hub),
                  comp("drive", "rotational.ConstantTorque", {"tau": tau})],
                 [[("vehicle", "flange_a"), ("wheel", "flange_b")], [("wheel", "flange_a"), ("hub", "flange_a")],
                  [("hub", "flange_b"), ("drive", "flange")]], t_end=2.0, rtol=1e-9, atol=1e-9)


def test_an_init_on_a_variable_that_is_not_a_state_is_an_initial_equation():
    tau, m, J, r, v0 = 30.0, 1200.0, 1.0, 0.3, 10.0
    cm = compile_model(_rolling({"v": v0}, {}, tau, m, J, r))
    res = cm.simulate()
    a = tau / r / (m + J / r**2)
    np.testing.assert_allclose(res["vehicle.v"], v0 + a * res.time, rtol=1e-7)
    np.testing.assert_allclose(res["hub.w"][0], v0 / r, rtol=1e-9)
    # and the same with the start value given at run time
    res2 = cm.simulate({"vehicle.v.start": 2 * v0})
    np.testing.assert_allclose(res2["vehicle.v"], 2 * v0 + a * res2.time, rtol=1e-7)


def test_inconsistent_inits_on_rigidly_coupled_variables_are_an_error_naming_them():
    import pytest

    from sra_aug.errors import InputError

    with pytest.raises(InputError, match="over-specified.*(vehicle.v|hub.w)"):
        compile_model(_rolling({"v": 10.0}, {"w": 1.0})).simulate()
    # consistent values are accepted
    res = compile_model(_rolling({"v": 3.0}, {"w": 10.0})).simulate()
    assert abs(res["vehicle.v"][0] - 3.0) < 1e-9


def test_non_finite_derivatives_are_a_clear_error_naming_the_state():
    # R = 0 between a source and a capacitor: i = (V - v)/R is infinite at t = 0; the run must
    # name the state whose derivative is not finite, not crash
    import pytest

    from sra_aug.errors import SimulationError

    m = model([comp("V", ConstantVoltage, {"V": 12.0}), comp("R1", el.Resistor, {"R": 10.0}),
               comp("C1", el.Capacitor, {"C": 1e-3}), comp("G", el.Ground)],
              [[("V", "p"), ("R1", "p")], [("R1", "n"), ("C1", "p")], [("C1", "n"), ("V", "n"), ("G", "p")]],
              t_end=1.0)
    cm = compile_model(m)
    with pytest.raises(SimulationError, match=r"t = 0: the derivatives are not finite.*C1\.v"):
        cm.simulate({"R1.R": 0.0})
    r = cm.simulate()
    assert r["C1.v"][-1] == pytest.approx(12.0 * (1 - np.exp(-1.0 / (10.0 * 1e-3))), rel=1e-4)


def test_a_fully_open_contact_in_series_with_an_inductor_leaves_its_open_conductance():
    # at intensity 1 the contact keeps only G_open in series with the inductor, so the model stays
    # regular: the current decays to V*G_open/(1 + R*G_open) with the time constant L*G_open
    import pytest

    m = model([comp("V", ConstantVoltage, {"V": 12.0}), comp("R1", el.Resistor, {"R": 10.0}),
               comp("lc", "faults.electrical.LooseContact", {"intensity": 1.0}), comp("L1", el.Inductor, {"L": 0.5}),
               comp("G", el.Ground)],
              [[("V", "p"), ("R1", "p")], [("R1", "n"), ("lc", "p")], [("lc", "n"), ("L1", "p")],
               [("L1", "n"), ("V", "n"), ("G", "p")]], t_end=1.0)
    cm = compile_model(m)
    r = cm.simulate()
    assert r["L1.i"][-1] == pytest.approx(12.0 * 1e-9 / (1 + 10.0 * 1e-9), rel=1e-3)
    # below full intensity the same compiled model: i -> V/(R + R_closed + scale*a)*(1 - a) (+ a*G_open)
    r = cm.simulate({"lc.intensity": 0.5})
    assert r["L1.i"][-1] == pytest.approx(12.0 * 0.5 / (10.0 * 0.5 + 1e-6 + 0.5), rel=1e-3)


def test_scaling_by_a_number_gives_the_node_of_the_general_product():
    # mul(c, e) takes a shortcut for a float c; mul(e, c) and mul(const(c), e) take the general path
    from sra_aug import expr as ex

    x, y = ex.sym("x"), ex.sym("y")
    exprs = [x, ex.const(3.0), 2.0 * x + y - 1.0, ex.sin(x), ex.ifelse(ex.rel(">", x, y), x, y),
             ex.table("T", x), 0.5 * x, x + 0.0 * y, 4.0 * x + 1.0]
    for e in exprs:
        for c in (-1.0, 0.0, 1.0, 0.25, -3.0):
            assert ex.mul(c, e) is ex.mul(e, c) is ex.mul(ex.const(c), e), (c, ex.to_str(e))


def test_a_massless_body_in_the_python_api_is_a_simulation_error_not_a_crash():
    # bounds are checked on input files and --set; a parameter passed straight to the compiled
    # model is not, and m = 0 makes the solver's Jacobian non-finite: a SimulationError, with the time
    import pytest

    from sra_aug.errors import SimulationError
    from sra_aug.library.components import translational as tr

    m = model([comp("F", tr.ConstantForce, {"F": 10.0}), comp("m", tr.Mass, {"m": 1.0}),
               comp("s", tr.Spring, {"c": 100.0}), comp("W", tr.Fixed)],
              [[("F", "flange"), ("m", "flange_a")], [("m", "flange_b"), ("s", "flange_a")],
               [("s", "flange_b"), ("W", "flange")]], t_end=1.0)
    cm = compile_model(m)
    with pytest.raises(SimulationError, match="solver failed at t = "):
        cm.simulate({"m.m": 0.0})
    r = cm.simulate()
    assert r["m.s"].max() == pytest.approx(0.2, rel=1e-3)  # static 0.1 m, undamped overshoot to 2x


_Window = define(
    "test.Window", "inside = 1 while lo < phi < hi (a window of two relations under 'and'), no torque",
    ports=(Port("flange", "rotational"),),
    parameters=(Parameter("lo", "rad", 0.0, "lower edge"), Parameter("hi", "rad", 1.0, "upper edge")),
    variables=(Variable("inside", "", "1 inside the window, else 0"),),
    equations=lambda s: [s["flange.tau"], s.inside - ex.ifelse(
        ex.logical_and(ex.rel(">", s["flange.phi"], s.lo), ex.rel(">", s.hi, s["flange.phi"])), 1.0, 0.0)],
)


@pytest.mark.parametrize("phi0, expected", [(0.0, [0.25, 0.75]), (1.0, [0.25]), (-1.0, [0.75, 1.25])])
def test_a_free_inertia_through_an_and_window_fires_each_edge_once_at_its_time(phi0, expected):
    # constant speed w0 = 2 rad/s through lo = 0.5 < phi < hi = 1.5: the edges are met at
    # t = (edge - phi0)/w0, one event each (a start inside the window meets only the upper edge)
    from sim_fixtures import Inertia

    w0, lo, hi = 2.0, 0.5, 1.5
    m = model([comp("J1", Inertia, {"J": 1.0}, init={"phi": phi0, "w": w0}), comp("win", _Window, {"lo": lo, "hi": hi})],
              [[("J1", "flange_a"), ("win", "flange")]], t_end=1.5, rtol=1e-9, atol=1e-12)
    r = compile_model(m).simulate()
    times = [te for te, _ in r.events]
    np.testing.assert_allclose(times, expected, rtol=0, atol=1e-9)
    phi = phi0 + w0 * r.time
    away = (np.abs(phi - lo) > 1e-6) & (np.abs(phi - hi) > 1e-6)
    np.testing.assert_array_equal(r["win.inside"][away], ((phi > lo) & (phi < hi))[away].astype(float))
