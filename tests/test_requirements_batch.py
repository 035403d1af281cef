"""Requirements evaluated on many runs at once (RequirementSet.evaluate_many, features_batch)
give every run the outcomes of its single evaluation, to the last bit: values, margins, what
decided and the reasons, on runs that fulfil, violate, leave features undefined (no crossing, a
time past the end), jump (two samples at one time), differ in their grids, or failed."""

import numpy as np
import pytest

from sra_aug.analysis import features_batch as FB
from sra_aug.analysis import features as F
from sra_aug.analysis.requirements import compile_requirements
from sra_aug.netlist.model import Requirement
from sra_aug.sim.result import Result


def _runs(count: int, seed: int = 1) -> list[Result]:
    """Damped step responses with a jump at t = 1 (both sides of it sampled), amplitudes,
    rates and grids varying per run: some cross 0.5 and come back, some never reach it."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(count):
        grid = np.sort(np.concatenate([np.linspace(0.0, 3.0, 61), rng.uniform(0.0, 3.0, 3)]))
        t = np.insert(grid, np.searchsorted(grid, 1.0), [1.0, 1.0])
        amp, rate = rng.uniform(0.2, 1.4), rng.uniform(0.5, 4.0)
        u = np.where(t > 1.0, 1.0, 0.0)
        u[np.searchsorted(t, 1.0) + 1] = 1.0  # the sample after the jump
        y = amp * u * (1.0 - np.exp(-rate * np.maximum(t - 1.0, 0.0))) * (1.0 + 0.3 * np.sin(5.0 * t))
        out.append(Result(t, {"u": u, "y": y}))
    return out


REQUIREMENTS = [
    Requirement(name="reach", assertions=['cross(y, 0.5, after=0.5) < 1.8', 'max(y, t0=1, t1=3) > 0.6']),
    Requirement(name="late", assertions=['at(y, cross(u, 0.5) + 1.2) > 0.4 and final(y) < 1.2'],
                validity='max(u) > 0'),
    Requirement(name="band", assertions=['min(y, t0=1.5) > 0.1 - initial(y)', 'abs(at(y, 2.9) - 0.7) < q(300, "mm")'],
                combine="any"),
    Requirement(name="fall", assertions=['cross(y, 0.45, "falling", 0.01) > 2', 'cross(y, 0.45, "either") < 2']),
    Requirement(name="past", assertions=['at(y, cross(y, 0.3) + 1.6) > 0.2']),  # past the end in some runs
    Requirement(name="both", of=["reach", "band"], combine="none"),
    Requirement(name="gate", assertions=['max(y) < 1'], validity='max(y) - 1.2'),  # not applicable where small
]


def test_evaluate_many_gives_every_run_its_single_outcomes(monkeypatch):
    runs = _runs(60)
    runs.insert(7, Result(np.zeros(0), {}, status="failed", message="step size underflow"))
    checks = compile_requirements(REQUIREMENTS)
    single = [checks.evaluate(r) for r in runs]
    alone = []
    evaluate = checks._evaluate_one
    monkeypatch.setattr(checks, "_evaluate_one", lambda r, ctx, done: alone.append(r.name) or evaluate(r, ctx, done))
    many = checks.evaluate_many(runs)
    assert many == single
    # the undecided requirements of a run alone, the rest together (and the failed run alone)
    assert 0 < alone.count("past") < 60 and 0 < alone.count("reach") < 60 and "gate" not in alone
    values = {name: {out[k].value for out in many} for k, name in enumerate(checks.names)}
    assert values["reach"] >= {0, 1} and values["late"] >= {0, 1} and values["band"] >= {1}
    assert -1 in values["past"] and -1 in values["gate"]


def test_a_requirement_set_with_a_feature_without_a_batched_version_is_evaluated_run_by_run():
    runs = _runs(5)
    checks = compile_requirements([Requirement(name="energy", assertions=["integral(y ** 2) < 1"])])
    assert not checks._batched
    assert checks.evaluate_many(runs) == [checks.evaluate(r) for r in runs]


@pytest.mark.parametrize("t0, t1", [(None, None), (1.0, None), (0.3, 1.0), (1.0, 1.0), (2.95, 3.0)])
def test_windowed_features_equal_the_single_ones_bit_for_bit(t0, t1):
    runs = _runs(12, seed=3)
    t, y = np.stack([r.time for r in runs]), np.stack([r["y"] for r in runs])
    for many, one in ((FB.maximum, F.maximum), (FB.minimum, F.minimum)):
        values, bad = many(t, y, t0, t1)
        assert not bad.any()
        assert values.tolist() == [one(r.time, r["y"], t0, t1) for r in runs]
    at = 1.0 if t0 is None else t0
    values, bad = FB.value_at(t, y, np.full((len(runs), 1), at))
    assert values.tolist() == [F.value_at(r.time, r["y"], at) for r in runs] and not bad.any()
