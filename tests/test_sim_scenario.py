"""sra_aug.scenario.run: overrides with units, start values, and the shared compilation."""

from __future__ import annotations

import numpy as np
import pytest

from sra_aug.errors import InputError
from sra_aug.netlist.io import loads
from sra_aug.scenario import run
from test_sim_cli import RC


def _rc():
    return loads(RC, "yaml", "rc.yaml")


def test_quantity_override_is_converted_to_si():
    r = run(_rc(), {"R1.R": "2 kOhm"}, outputs=["C1.v"])
    t = r.time
    exact = np.where(t >= 0.1, 10 * (1 - np.exp(-(t - 0.1) / 0.2)), 0.0)
    assert np.max(np.abs(r["C1.v"] - exact)) < 1e-3


def test_start_value_override_and_runs_share_one_structure():
    from sra_aug.sim.compile import compile_model
    from sra_aug.netlist.resolve import resolve

    a = run(_rc(), {"C1.v.start": "5 V", "V1.t_start": 5.0}, t_end=0.3)
    np.testing.assert_allclose(a["C1.v"], 5 * np.exp(-a.time / 0.1), atol=2e-4)
    assert compile_model(resolve(_rc())).cache_hit


def test_unknown_component_is_an_input_error():
    with pytest.raises(InputError, match="no component 'R2'.*did you mean 'R1'"):
        run(_rc(), {"R2.R": 1.0})


LAG = """\
sra: 1
model: lag
types:
  - name: Lag
    extends: signal.SISO
    parameters: {T: {unit: s, default: 0.5}}
    equations: ["der(y) = (u - y)/T"]
components:
  - {name: zero, type: signal.Constant, params: {k: 0}}
  - {name: lag, type: Lag}
connections:
  - [zero.y, lag.u]
experiment: {t_end: 1}
"""


def test_start_value_override_of_a_signal_port_state():
    """A state that is a signal port (a block's output ``y``, the vehicle's ``vx``) takes
    ``NAME.start`` like a variable: y(t) = y0*exp(-t/T) with the input at 0."""
    r = run(loads(LAG, "yaml", "lag.yaml"), {"lag.y.start": 2.0}, outputs=["lag.y"])
    np.testing.assert_allclose(r["lag.y"], 2.0 * np.exp(-r.time / 0.5), atol=1e-3)
    with pytest.raises(InputError, match="no variable 'x'"):
        run(loads(LAG, "yaml", "lag.yaml"), {"lag.x.start": 2.0})
