"""Activation profiles: each shape at hand-picked times, seeded randomness reproducible."""

import numpy as np
import pytest

from faults_evaluate import evaluate
from sra_aug import expr as ex
from sra_aug.library.faults.profiles import (
    NEVER, effective_level, onset_time, periodic_switches, random_switches, schedule_rows, shape,
)

PARAMS = {"t_on": 1.0, "t_start": 2.0, "t_end": 4.0, "duration": 0.5}
#: intermittent from t_on = 1 with period 2 s and duty 0.25, over a run ending at 8 s
SIZE, ROWS = schedule_rows(periodic_switches(1.0, 2.0, 0.25, 8.0))


def at(kind, t, tables=None, u=None, switches=SIZE):
    values = {**PARAMS, "time": t}
    e = shape(kind, ex.sym, ex.TIME, signal=ex.sym("u") if u is not None else None,
              table=lambda n, x: ex.table(n, x), switches=switches)
    if u is not None:
        values["u"] = u
    return evaluate(e, values, tables or {"schedule": ROWS})


@pytest.mark.parametrize("kind,t,expected", [
    ("constant", 0.0, 1.0), ("constant", 9.0, 1.0),
    ("step", 0.999, 0.0), ("step", 1.0, 1.0), ("step", 5.0, 1.0),
    ("ramp", 1.9, 0.0), ("ramp", 2.0, 0.0), ("ramp", 3.0, 0.5), ("ramp", 3.5, 0.75), ("ramp", 4.0, 1.0), ("ramp", 8.0, 1.0),
    ("pulse", 0.9, 0.0), ("pulse", 1.2, 1.0), ("pulse", 1.49, 1.0), ("pulse", 1.5, 0.0), ("pulse", 3.0, 0.0),
    # on for duty*period = 0.5 s of every 2 s from t_on = 1
    ("intermittent", 0.5, 0.0), ("intermittent", 1.1, 1.0), ("intermittent", 1.49, 1.0), ("intermittent", 1.51, 0.0),
    ("intermittent", 2.9, 0.0), ("intermittent", 3.2, 1.0), ("intermittent", 3.6, 0.0),
])
def test_shapes_at_hand_picked_times(kind, t, expected):
    assert at(kind, t) == pytest.approx(expected, abs=1e-12)


def test_intermittent_schedule_is_the_periodic_switching():
    assert periodic_switches(1.0, 2.0, 0.25, 8.0) == [1.0, 1.5, 3.0, 3.5, 5.0, 5.5, 7.0, 7.5]
    assert SIZE == 8 and [r[0] for r in ROWS] == list(range(8))
    size, rows = schedule_rows([1.0, 2.0, 3.0])
    assert size == 4 and rows[-1] == [3.0, NEVER]


def test_every_switching_is_a_relation_of_time_alone():
    """Switchings must be time events (time minus parameters), never zero crossings of an
    oscillating function that a long solver step could jump over twice."""
    e = shape("intermittent", ex.sym, ex.TIME, table=lambda n, x: ex.table(n, x), switches=8)
    rels = [n for n in ex.topological([e]) if n.kind == "rel"]
    assert len(rels) == 8
    for r in rels:
        assert ex.free_symbols(r.args[1]) == {ex.TIME}
        assert ex.linear_coefficient(r.args[1], ex.TIME)[0] is ex.ONE


def test_signal_profile_is_the_clamped_input():
    assert [at("signal", 0.0, u=u) for u in (-0.5, 0.3, 1.7)] == [0.0, 0.3, 1.0]


def test_random_schedule_is_reproducible_and_switches_where_it_says():
    times = random_switches(7, 1.0, 0.4, 0.3, 10.0)
    assert times == random_switches(7, 1.0, 0.4, 0.3, 10.0) != random_switches(8, 1.0, 0.4, 0.3, 10.0)
    assert times[0] == 1.0 and times[-1] <= 10.0 and all(b > a for a, b in zip(times, times[1:]))
    size, rows = schedule_rows(times)
    tables = {"schedule": rows}
    assert at("random", 0.5, tables, switches=size) == 0.0
    for k in range(len(times) - 1):
        mid = 0.5 * (times[k] + times[k + 1])
        assert at("random", mid, tables, switches=size) == (1.0 if k % 2 == 0 else 0.0)


def test_random_on_fraction_approaches_duty():
    times = np.array(random_switches(3, 0.0, 0.2, 0.3, 2000.0))
    on = np.diff(times)[::2].sum()
    assert on / times[-1] == pytest.approx(0.3, abs=0.03)


def test_onset_time_is_seeded_and_exponential():
    assert onset_time(5, 0.0, rate=0.5) == onset_time(5, 0.0, mttf=2.0)
    draws = np.array([onset_time(s, 1.0, mttf=3.0) for s in range(1500)])
    assert draws.min() >= 1.0
    assert draws.mean() - 1.0 == pytest.approx(3.0, rel=0.08)  # 3 standard errors
    with pytest.raises(ValueError):
        onset_time(1, 0.0)


def test_discrete_level_is_zero_or_one():
    lvl = effective_level(ex.sym("active"), True, ex.sym("shape"))
    assert evaluate(lvl, {"active": 1.0, "shape": 1.0}) == 1.0
    assert evaluate(lvl, {"active": 1.0, "shape": 0.4}) == 0.0
    assert evaluate(lvl, {"active": 0.0, "shape": 1.0}) == 0.0
    assert ex.subs(effective_level(ex.sym("intensity"), False, ex.sym("shape")), {ex.sym("intensity"): ex.ZERO}) is ex.ZERO
