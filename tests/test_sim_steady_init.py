"""``init: steady`` settles the states without a given init and keeps the given ones fixed."""

from __future__ import annotations

import numpy as np
import pytest

from sim_fixtures import comp, model
from sra_aug.errors import SimulationError
from sra_aug.sim.compile import compile_model


def _lag_into_integrator(init_x):
    # Constant 2 -> FirstOrder (k = 1, T = 1) -> Integrator: the lag settles at 2 while the
    # integrator, whose x is given, keeps its start and ramps: y = x0 + 2*t
    return model([
        comp("c", "signal.Constant", {"k": 2.0}),
        comp("lag", "signal.FirstOrder", {"k": 1.0, "T": 1.0}),
        comp("int", "signal.Integrator", init={"x": init_x}),
    ], [[("c", "y"), ("lag", "u")], [("lag", "y"), ("int", "u")]], t_end=1.0, init="steady")


@pytest.mark.parametrize("x0", [0.0, 0.5])
def test_steady_keeps_the_given_start_and_settles_the_rest(x0):
    r = compile_model(_lag_into_integrator(x0)).simulate()
    np.testing.assert_allclose(r["lag.y"], 2.0, atol=1e-9)
    np.testing.assert_allclose(r["int.y"], x0 + 2.0 * r.time, atol=1e-6)


def test_steady_without_a_steady_state_names_the_derivative():
    # no init given: der(int.x) = lag.y and der(lag.y) = 2 - lag.y cannot both vanish (least squares
    # leaves a residual of 1 on each)
    m = _lag_into_integrator(0.0)
    m.components["int"] = comp("int", "signal.Integrator")
    with pytest.raises(SimulationError, match=r"no steady state.*largest residual 1, of der\("):
        compile_model(m).simulate()
