"""The seeded noise of a signal fault, simulated end to end: its output is the interpolated samples,
the integral of it is the trapezoid rule over them (exact for a piecewise-linear signal), and the
solver's work stays within a bound per noise sample.

Why the bound is per sample: the noise here is 1001 samples (T_sample = 1 ms over 1 s), linearly
interpolated, so the signal has a
kink at every sample. BDF cannot carry its history across a kink: it rejects the step, drops to
order 2 and regrows, so the work grows with the number of samples, not with the run's dynamics
(the drivetrain example: 103 steps nominal, 4426 accepted and 1423 rejected with the noise at
intensity 1). The bound catches a regression that multiplies the work per kink (a Jacobian or a
restart per step, a rejection storm), not this cost itself, which the definition of the noise sets.
"""

import numpy as np
import pytest

from sra_aug.scenario.prepare import prepare
from sra_aug.errors import InputError
from sra_aug.library.faults.noise import NOISE_SAMPLES, noise_samples, noise_table
from sra_aug.netlist.model import Netlist
from sra_aug.sim.compile import compile_model

SEED, LEVEL, SCALE, GAIN = 4, 2.0, 0.25, 3.0
SAMPLES = 1001  # the noise table's length: T_sample = 1 ms over the 1 s run
# measured: 14.7 right-hand-side evaluations per sample; an exact kink-aware method needs about 2
RHS_PER_SAMPLE = 20


def noisy_integrator() -> Netlist:
    """A constant LEVEL through a noise fault into an integrator der(x) = GAIN*u, output at every sample."""
    return Netlist.model_validate({
        "sra": 1, "model": "noisy_integrator",
        "components": [
            {"name": "src", "type": "signal.Constant", "params": {"k": LEVEL}},
            {"name": "err1", "type": "faults.signal.Noise", "params": {"T_sample": "1 ms"}},
            {"name": "int1", "type": "signal.Integrator", "params": {"k": GAIN}},
        ],
        "connections": [["src.y", "err1.u"], ["err1.y", "int1.u"]],
        "outputs": ["err1.y", "int1.y"],
        "experiment": {"t_end": 1.0, "interval": 1.0 / (SAMPLES - 1)},
        "faults": [{"name": "err1", "class": "signal", "kind": "noise", "domain": "signal", "target": "src.y",
                    "element": "err1", "scale": SCALE, "intensity": 0.0}],
    })


def simulate(intensity: float):
    model, runtime = prepare(noisy_integrator(), {"err1.intensity": intensity, "err1.seed": SEED})
    return compile_model(model).simulate(runtime)


@pytest.fixture(scope="module")
def noisy():
    return simulate(1.0)


@pytest.fixture(scope="module")
def samples() -> np.ndarray:
    rows = np.array(noise_table(SEED, 0.0, 1.0, SAMPLES))
    assert rows.shape == (SAMPLES, 2)
    return rows


def values_at(result, name, times):
    """The result's values at exactly the given times (each must be an output time)."""
    idx = np.searchsorted(result.time, times)
    assert np.allclose(result.time[idx], times, rtol=0.0, atol=1e-12)
    return result[name][idx]


def test_noisy_signal_is_the_signal_plus_the_scaled_samples_at_every_sample_time(noisy, samples):
    y = values_at(noisy, "err1.y", samples[:, 0])
    assert np.max(np.abs(y - (LEVEL + SCALE * samples[:, 1]))) <= 1e-12 * LEVEL


def test_integral_of_the_noisy_signal_is_the_trapezoid_rule_over_the_samples(noisy, samples):
    t, n = samples[:, 0], samples[:, 1]
    u = LEVEL + SCALE * n
    exact = GAIN * np.concatenate([[0.0], np.cumsum(0.5 * (u[1:] + u[:-1]) * np.diff(t))])
    x = values_at(noisy, "int1.y", t)
    # the solver's tolerance (rtol 1e-6) accumulated over the run, against a final value of about GAIN*LEVEL
    assert np.max(np.abs(x - exact)) <= 1e-4 * GAIN * LEVEL
    # and the noise is resolved: the error is a small part of what the noise adds to the integral
    assert np.max(np.abs(x - exact)) <= 0.05 * np.max(np.abs(exact - GAIN * LEVEL * t))


def test_solver_work_of_the_noisy_run_is_bounded_per_noise_sample(noisy):
    nominal = simulate(0.0)
    assert nominal.stats["nfev"] < 50  # a constant input: the integrator is exact in a few steps
    assert noisy.stats["nfev"] <= RHS_PER_SAMPLE * SAMPLES


@pytest.mark.parametrize("t_sample, expected", [(0.0, NOISE_SAMPLES), (0.25, 5), (0.3, 5), (2.0, 2)])
def test_sample_interval_sets_the_noise_tables_length(t_sample, expected):
    # samples every T_sample from t_start, the last at or past t_end (the grid spans the run evenly)
    assert noise_samples(t_sample, 0.0, 1.0) == expected
    model = noisy_integrator()
    model.components[1].params["T_sample"] = t_sample
    _, runtime = prepare(model, {"err1.intensity": 1.0})
    table = np.array(runtime["err1.noise"])
    assert table.shape == (expected, 2)
    assert table[0, 0] == 0.0 and table[-1, 0] == 1.0


@pytest.mark.parametrize("t_sample, message", [("1e-9 s", "noise samples over the run"), ("-1 s", ">= 0"),
                                               ("2 V", "T_sample")])
def test_a_bad_sample_interval_is_an_input_error(t_sample, message):
    model = noisy_integrator()
    model.components[1].params["T_sample"] = t_sample
    with pytest.raises(InputError, match=message):
        prepare(model, {"err1.intensity": 1.0})
