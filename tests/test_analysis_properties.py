"""Properties: features are functionals of the interpolant; results agree with their margins."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sra_aug.analysis import features as F
from sra_aug.analysis import evaluate_requirements
from sra_aug.analysis.requirements import kleene
from sra_aug.netlist.model import Requirement
from sra_aug.sim.result import Result


@st.composite
def signals(draw):
    n = draw(st.integers(5, 40))
    steps = draw(st.lists(st.floats(0.01, 1.0), min_size=n - 1, max_size=n - 1))
    t = np.concatenate(([0.0], np.cumsum(steps)))
    x = np.array(draw(st.lists(st.floats(-5, 5), min_size=n, max_size=n)))
    return t, x


def refined(t, x, rng):
    """The same interpolant on a finer grid: extra samples lying on it."""
    extra = rng.uniform(t[0], t[-1], 3 * t.size)
    t2 = np.union1d(t, extra)
    return t2, np.interp(t2, t, x)


@settings(max_examples=60, deadline=None)
@given(signals(), st.integers(0, 2**31))
def test_adding_samples_on_the_interpolant_changes_no_feature(sig, seed):
    t, x = sig
    t2, x2 = refined(t, x, np.random.default_rng(seed))
    a, b = t[0] + 0.3 * (t[-1] - t[0]), t[0] + 0.8 * (t[-1] - t[0])
    for f in (
        lambda t, x: F.integral(t, x, a, b),
        lambda t, x: F.mean(t, x, a, b),
        lambda t, x: F.rms(t, x, a, b),
        lambda t, x: F.minimum(t, x, a, b),
        lambda t, x: F.maximum(t, x, a, b),
        lambda t, x: F.value_at(t, x, b),
        lambda t, x: F.band_margin(t, x, -1.0, 2.0, a, b),
    ):
        assert np.isclose(f(t, x), f(t2, x2), rtol=1e-9, atol=1e-9)
    for direction in ("rising", "falling", "either"):
        try:
            first = F.crossing_time(t, x, 0.5, direction, hysteresis=0.25)
        except F.FeatureUndefined:
            continue
        assert np.isclose(first, F.crossing_time(t2, x2, 0.5, direction, hysteresis=0.25), atol=1e-9)
    try:
        settled = F.settling_time(t, x, 1.0, final_value=0.0)
    except F.FeatureUndefined:
        settled = None
    if settled is not None:
        assert np.isclose(settled, F.settling_time(t2, x2, 1.0, final_value=0.0), atol=1e-9)
    assert np.allclose(F.pulses(t, x, 1.0), F.pulses(t2, x2, 1.0), atol=1e-9)


margins = st.one_of(st.floats(-10, -1e-3), st.floats(1e-3, 10), st.just(None))


@settings(max_examples=80, deadline=None)
@given(st.lists(margins, min_size=1, max_size=4), st.sampled_from(["all", "any", "none"]))
def test_a_decided_result_has_the_sign_of_its_margin(items, combine):
    t = np.linspace(0, 1, 3)
    # an assertion with margin m, or an undecided one (a time past the end of the run)
    texts = [f"{m!r}" if m is not None else "at(time, 5) > 0" for m in items]
    (out,) = evaluate_requirements([Requirement(name="r", **{"assert": texts}, combine=combine)], Result(t, {}))
    values = [(1 if m > 0 else 0) if m is not None else -1 for m in items]
    assert out.value == kleene(combine, values)
    if out.value != -1:
        assert (out.value == 1) == (out.margin > 0)
    else:
        assert out.margin is None


@given(st.lists(st.sampled_from([1, 0, -1]), min_size=1, max_size=5))
def test_none_is_all_of_the_negations_de_morgan(values):
    negated = [{1: 0, 0: 1, -1: -1}[v] for v in values]
    assert kleene("none", values) == kleene("all", negated)
    assert kleene("all", values) == kleene("all", list(reversed(values)))
