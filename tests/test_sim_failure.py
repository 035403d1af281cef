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


def test_a_run_past_its_evaluation_budget_stops_with_the_partial_result(monkeypatch):
    # an RC low-pass (tau = 0.1 s) over a horizon of 1e30 s: BDF would crawl for minutes; the budget
    # stops it with a SimulationError that says where (LSODA, the automatic choice for so small a
    # model, reaches the end within the budget: BDF is asked for by name)
    import sra_aug.sim.solve as solve
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve

    monkeypatch.setattr(solve, "MAX_EVALUATIONS", 2000)
    rc = load("examples/models/rc_lowpass.yaml")  # tau = R*C = 0.1 s
    rc = rc.model_copy(update={"experiment": rc.experiment.model_copy(update={"t_end": 1e30})})
    cm = compile_model(resolve(rc))
    with pytest.raises(SimulationError, match="more than 2000 right-hand-side evaluations") as err:
        cm.simulate(solver="BDF")
    # it names where it stopped: far past the 0.1 s dynamics, far short of the horizon
    assert 1.0 < err.value.time < 1e30
    assert err.value.partial.status == "failed"
