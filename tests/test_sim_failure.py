"""Solver failures are errors that name the time, the variables and the components involved."""

from __future__ import annotations

import pytest

from sim_fixtures import BlowUp, NoRoot, comp, model
from sra_aug.errors import SimulationError
from sra_aug.sim.compile import compile_model


def test_blow_up_keeps_the_partial_result_and_names_the_state():
    cm = compile_model(model([comp("b", BlowUp)], [], t_end=2.0))
    with pytest.raises(SimulationError) as err:
        cm.simulate()
    e = err.value
    assert 0.9 < e.time <= 1.0 + 1e-6           # x = 1/(1 - t) leaves every bound at t = 1
    assert "b.x" in e.message and "component 'b'" in e.message
    part = e.partial
    assert part.status == "failed" and part.time[-1] <= 1.0
    # the kept part is right: x = 1/(1 - t)
    t = part.time[part.time < 0.9]
    assert abs(part["b.x"][len(t) - 1] - 1 / (1 - t[-1])) < 1e-3 * (1 / (1 - t[-1]))


def test_nonconverging_algebraic_loop_names_its_unknowns():
    cm = compile_model(model([comp("n", NoRoot)], [], t_end=1.0))
    with pytest.raises(SimulationError, match=r"does not converge.*n\.y"):
        cm.simulate()
