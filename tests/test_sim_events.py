"""Events: time events split the integration exactly; state events are located and switch modes."""

from __future__ import annotations

import numpy as np

from sim_fixtures import Timer, comp, model, rc_step
from sra_aug.library.components import electrical as el
from sra_aug.sim.compile import compile_model


def test_step_source_is_a_time_event_and_rc_matches_the_closed_form():
    cm = compile_model(rc_step(t_start=0.1, rtol=1e-6))
    assert cm.structure.time_relations and not cm.structure.state_relations
    r = cm.simulate()
    assert [t for t, _ in r.events] == [0.1]
    t = r.time
    exact = np.where(t >= 0.1, 1 - np.exp(-(t - 0.1) / 0.1), 0.0)
    # both sides of the step are in the result, in order
    k = np.flatnonzero(t == 0.1)
    assert len(k) == 2 and r["src.v"][k[0]] == 0.0 and r["src.v"][k[1]] == 1.0
    v = r["C1.v"]
    assert np.max(np.abs(v - exact)) <= 1e-4 * np.ptp(exact)


def test_state_event_is_located_and_the_mode_switches():
    # a current source charging C until its own clock z passes t_off: z is a state, so the
    # relation z > t_off is a zero-crossing function, not a time event
    I, C, t_off = 2.0, 0.5, 0.37
    m = model([comp("src", Timer, {"I": I, "t_off": t_off}), comp("C1", el.Capacitor, {"C": C}), comp("G", el.Ground)],
              [[("src", "p"), ("C1", "p")], [("src", "n"), ("C1", "n"), ("G", "p")]], t_end=1.0)
    cm = compile_model(m)
    assert cm.structure.state_relations
    r = cm.simulate()
    assert len(r.events) == 1
    assert abs(r.events[0][0] - t_off) < 1e-8
    t = r.time
    np.testing.assert_allclose(r["C1.v"], I / C * np.minimum(t, t_off), atol=1e-7)
    assert r["src.i"][-1] == 0.0


def test_re_simulating_with_a_later_step_moves_the_event():
    cm = compile_model(rc_step(t_start=0.1))
    r = cm.simulate({"src.t_start": 0.6})
    assert [t for t, _ in r.events] == [0.6]
    assert np.all(r["C1.v"][r.time < 0.6] == 0.0)
