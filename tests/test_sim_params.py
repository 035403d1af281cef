"""Compile once, simulate many times: runtime parameters, start values, the structure cache."""

from __future__ import annotations

import numpy as np
import pytest

from sim_fixtures import comp, model, rc_step
from sra_aug.errors import InputError
from sra_aug.library.components import electrical as el
from sra_aug.sim.compile import compile_model


def test_resimulating_with_other_values_equals_compiling_afresh():
    base = compile_model(rc_step(R=1000.0, C=1e-4))
    again = base.simulate({"R1.R": 2500.0, "C1.C": 3e-4, "src.V": 4.0})
    fresh = compile_model(rc_step(R=2500.0, C=3e-4, V=4.0)).simulate()
    np.testing.assert_array_equal(again.time, fresh.time)
    for n in fresh.names:
        np.testing.assert_allclose(again[n], fresh[n], rtol=1e-12, atol=1e-15)
    # and it really is another run: the time constant changed
    tau = 2500.0 * 3e-4
    t = again.time
    exact = np.where(t >= 0.1, 4.0 * (1 - np.exp(-(t - 0.1) / tau)), 0.0)
    assert np.max(np.abs(again["C1.v"] - exact)) < 1e-4 * 4.0


def test_structure_cache_hits_for_same_structure_and_misses_for_another():
    a = compile_model(rc_step(R=10.0))
    b = compile_model(rc_step(R=20.0))
    assert b.cache_hit and b.structure is a.structure
    other = model([comp("src", el.StepVoltage), comp("R1", el.Resistor), comp("G", el.Ground)],
                  [[("src", "p"), ("R1", "p")], [("src", "n"), ("R1", "n"), ("G", "p")]])
    c = compile_model(other)
    assert c.structure is not a.structure


def test_start_values_are_runtime_parameters():
    cm = compile_model(rc_step(t_start=10.0, t_end=0.5))  # the step never comes: pure discharge
    r = cm.simulate({"C1.v.start": 3.0})
    np.testing.assert_allclose(r["C1.v"], 3.0 * np.exp(-r.time / 0.1), atol=1e-5)


def test_steady_initialisation_starts_at_equilibrium():
    cm = compile_model(rc_step(V=2.0, t_start=0.0))
    r = cm.simulate(init="steady")
    np.testing.assert_allclose(r["C1.v"], 2.0, atol=1e-9)
    np.testing.assert_allclose(r["R1.i"], 0.0, atol=1e-12)


def test_unknown_parameter_names_the_closest_one():
    cm = compile_model(rc_step())
    with pytest.raises(InputError, match="did you mean 'R1.R'"):
        cm.simulate({"R1.r": 2.0})


def test_generated_code_is_the_same_in_every_process(tmp_path):
    import subprocess
    import sys

    from test_sim_cli import RC

    model = tmp_path / "rc.yaml"
    model.write_text(RC)
    prog = ("import sys; from sra_aug.netlist.io import load; from sra_aug.netlist.resolve import resolve; "
            "from sra_aug.sim.compile import compile_model; "
            "sys.stdout.write(compile_model(resolve(load(sys.argv[1]))).emit('code'))")
    outs = {subprocess.run([sys.executable, "-c", prog, str(model)], capture_output=True, text=True, check=True,
                           env={"PYTHONHASHSEED": seed, "PATH": ""}).stdout for seed in ("1", "2")}
    assert len(outs) == 1 and "def rest" in outs.pop()


def test_table_parameters_are_runtime_lookups():
    from sra_aug import expr as ex
    from sra_aug.library.types import Parameter, Variable, define

    lookup = define("test.Lookup", "y = tab(time), z with der(z) = slope of tab",
                    parameters=(Parameter("tab", "", ((0.0, 0.0), (1.0, 2.0), (2.0, 2.0)), "rows", kind="table"),),
                    variables=(Variable("y", "", "value"), Variable("z", "", "integral of y")),
                    equations=lambda s: [s.y - s.table("tab", s.time), ex.der(s.z) - s.y])
    cm = compile_model(model([comp("L", lookup)], [], t_end=2.0, interval=0.25))
    r = cm.simulate()
    t = r.time
    np.testing.assert_allclose(r["L.y"], np.interp(t, [0, 1, 2], [0, 2, 2]), atol=1e-12)
    np.testing.assert_allclose(r["L.z"], np.where(t < 1, t ** 2, 1 + 2 * (t - 1)), atol=1e-5)
    other = cm.simulate({"L.tab": [[0.0, 1.0], [2.0, 1.0]]})
    np.testing.assert_allclose(other["L.y"], 1.0)
