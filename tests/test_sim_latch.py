"""A latch (a relation with memory, ``expr.latch``) in the compiled model: it sets where its set
condition holds, resets where its reset condition holds and holds in between, in the single
run and in the batched integrator alike."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim_fixtures import comp, model
from sra_aug import expr as ex
from sra_aug.library.types import Variable, define
from sra_aug.sim import compile_model
from sra_aug.sim.batch import simulate_batch

# y is 1 from where sin(2*pi*x) rises through 0.5 until it falls through -0.5; x = time (a state;
# der(x) = 1 is integrated exactly, so max_step keeps the solver from stepping over a crossing)
Latch = define(
    "test.Latch", "hysteresis of sin(2*pi*x) between -0.5 and 0.5 by a latch",
    variables=(Variable("x", "s", "clock"), Variable("u", "", "sin(2*pi*x)"), Variable("y", "", "latch")),
    equations=lambda s: [ex.der(s.x) - 1.0, s.u - ex.sin(2 * math.pi * s.x),
                         s.y - ex.ifelse(ex.latch(s.u - 0.5, -s.u - 0.5), 1.0, 0.0)],
)


def _expected(t):
    """1 on [k + 1/12, k + 7/12), else 0."""
    phase = np.mod(t, 1.0)
    return ((phase >= 1 / 12) & (phase < 7 / 12)).astype(float)


def test_latch_holds_between_its_conditions():
    res = compile_model(model([comp("L", Latch)], [], t_end=2.0, interval=0.01, max_step=0.05)).simulate()
    assert res.ok, res.message
    t, y = res.time, res["L.y"]
    away = np.abs(np.mod(t, 0.5) - 1 / 12) > 1e-6  # off the switching instants (both sides are recorded there)
    assert np.array_equal(y[away], _expected(t[away]))
    # at t = 0.5 sin is 0, inside the band: a plain relation would not say 1 there
    assert y[np.argmin(np.abs(t - 0.5))] == 1.0 and y[np.argmin(np.abs(t - 1.0))] == 0.0
    switches = sorted(e[0] for e in res.events)
    assert switches == pytest.approx([1 / 12, 7 / 12, 13 / 12, 19 / 12], abs=1e-7)


def test_latch_in_the_batched_integrator():
    compiled = compile_model(model([comp("L", Latch)], [], t_end=2.0, interval=0.01, max_step=0.05))
    for res in simulate_batch(compiled, [None, None], t_end=2.0, outputs=["L.y"]):
        t, y = res.time, res["L.y"]
        away = np.abs(np.mod(t, 0.5) - 1 / 12) > 1e-3
        assert np.array_equal(y[away], _expected(t[away]))


def test_latch_reads_as_its_conditions():
    g = ex.latch([[ex.sym("v"), ex.sym("a")], ex.sym("w")], -1.0 * ex.sym("v"))
    assert ex.to_str(g) == "latch(set max(min(v, a), w) > 0, reset -v > 0)"
    assert ex.diff(ex.ifelse(g, ex.sym("v"), 0.0), ex.sym("v")) is not None
