"""Threshold search against hand-computed critical intensities of the leaking pressure node."""

import pytest

from sra_aug.sweep.evaluate import FunctionModel
from sra_aug.sweep.execute import run_sweep
from sra_aug.sweep.plan import Axis, make_plan, parse_fault_option
from sra_aug.sweep.runner_local import LocalRunner
from sra_aug.sweep.table import read_table, sidecar
from sra_aug.sweep.threshold import read_thresholds, search_thresholds
from sweep_toy import P_S, toy

REQS = ("pressure", "supply")


def crit_leak(limit):
    # p = P_S / (1 + (0.25 + leak)) = limit, by hand
    return P_S / limit - 1.25


def crit_clog(limit):
    # p = P_S / (1 + 0.25 (1 + 4 clog)) = limit
    return ((P_S / limit - 1) / 0.25 - 1) / 4


@pytest.mark.parametrize("tol", [1e-2, 1e-4])
def test_bisection_finds_the_hand_computed_threshold(tmp_path, tol):
    model = FunctionModel(toy, REQS)
    plan = make_plan([parse_fault_option("leak=0:1:0.1"), parse_fault_option("clog=0,1")], "one-at-a-time")
    with LocalRunner(1) as runner:
        out = run_sweep(model, plan, tmp_path / "s.csv", runner, threshold_tol=tol)
    found = {(t.fault, t.requirement): t for t in out.thresholds}
    exact = {
        ("leak", "pressure"): crit_leak(60e5),
        ("leak", "supply"): crit_leak(50e5),
        ("clog", "pressure"): crit_clog(60e5),
        ("clog", "supply"): crit_clog(50e5),
    }
    for key, x in exact.items():
        t = found[key]
        assert t.lower < x <= t.upper and t.upper - t.lower <= tol
        assert abs(t.critical - x) <= tol / 2
        assert (t.below, t.above) == ("1", "0")
    # the 0.1 grid brackets leak/pressure in [0.4, 0.5]: bisection to tol needs ceil(log2(0.1/tol)) runs
    import math

    assert found[("leak", "pressure")].runs == math.ceil(math.log2(0.1 / tol))
    assert found[("leak", "pressure")].reused == 11
    # every run the search made is a row of the table; the thresholds file reads back equal
    rows = read_table(tmp_path / "s.csv").rows
    assert len(rows) == len(plan.scenarios) + out.computed - len(plan.scenarios)
    assert read_thresholds(sidecar(tmp_path / "s.csv", "thresholds.csv")) == out.thresholds


def test_undecided_and_failed_runs_are_outcomes_of_their_own():
    # a fault whose effect is "the run fails above 0.3" and "stuck makes supply undecided"
    model = FunctionModel(toy, REQS, (("fail_above", 0.3),))
    axes = [Axis("leak", "intensity", (0.0, 1.0))]
    rows = {}

    def evaluate(scenarios):
        from sra_aug.sweep.evaluate import evaluate_chunk

        for r in evaluate_chunk(model, scenarios):
            rows[tuple(r.values)] = r

    ts = search_thresholds(axes, REQS, rows, evaluate, tol=1e-3)
    for t in ts:
        # the pressure limit (5/12) lies above the failure onset: the first change is to 'failed'
        assert (t.below, t.above) == ("1", "failed")
        assert t.lower <= 0.3 < t.upper and t.upper - t.lower <= 1e-3


def test_no_flip_in_range_reports_the_whole_bracket():
    model = FunctionModel(toy, REQS)
    rows = {}

    def evaluate(scenarios):
        from sra_aug.sweep.evaluate import evaluate_chunk

        for r in evaluate_chunk(model, scenarios):
            rows[tuple(r.values)] = r

    (t,) = search_thresholds([Axis("leak", "intensity", (0.0, 0.3))], ("supply",), rows, evaluate, tol=1e-3)
    assert t.critical is None and (t.lower, t.upper) == (0.0, 0.3) and t.below == t.above == "1"
    assert t.runs == 2


def _undecided_above(values):
    """pressure as the toy's; supply undecided above leak 0.4 (the measurement saturates)."""
    leak = values["leak.intensity"]
    (pressure, _supply) = toy(values)
    return [pressure, ("supply", -1, None, "sensor saturated") if leak > 0.4 else ("supply", 1, 0.1)]


def test_a_flip_to_undecided_is_no_critical_intensity(tmp_path):
    from sra_aug.sweep.evaluate import evaluate_chunk
    from sra_aug.sweep.threshold import thresholds_csv

    model = FunctionModel(_undecided_above, REQS)
    rows = {}

    def evaluate(scenarios):
        for r in evaluate_chunk(model, scenarios):
            rows[tuple(r.values)] = r

    press, supply = search_thresholds([Axis("leak", "intensity", (0.0, 1.0))], REQS, rows, evaluate, tol=1e-3)
    assert press.becomes == "violated" and abs(press.violated_at - 5 / 12) <= 1e-3
    assert supply.becomes == "undecided" and supply.violated_at is None and abs(supply.critical - 0.4) <= 1e-3
    lines = thresholds_csv([press, supply]).splitlines()
    assert lines[0].startswith("fault,requirement,critical_intensity,flip_intensity,becomes,")
    assert lines[2].startswith("leak,supply,,0.3999") and ",undecided," in lines[2]  # no critical intensity


HEADER = "fault,requirement,critical_intensity,flip_intensity,becomes,lower,upper,below,above,runs,reused\n"


@pytest.mark.parametrize(
    "text, where, what",
    [
        # the format before flip_intensity and becomes existed: refused as a whole file
        ("fault,requirement,critical_intensity,lower,upper,below,above,runs,reused\nleak,p,0.4,0.3,0.5,1,0,3,1\n",
         ":1:1:", "no column flip_intensity"),
        (HEADER + "leak,p,,,,0.0,1.0,1,1,0,3\nleak,p,0.4,0.4,violated,0.3,zero,1,0,3,1\n", ":3:29:", "upper: not a finite number: 'zero'"),
        (HEADER + "leak,p,0.4,nan,violated,0.3,0.5,1,0,3,1\n", ":2:12:", "flip_intensity: not a finite number"),
        (HEADER + "leak,p,0.4,0.4,violated,0.3,0.5,1,maybe,3,1\n", ":2:35:", "above: not an outcome"),
        (HEADER + "leak,p,0.4,0.4,violated,0.3,0.5,1,0,-3,1\n", ":2:37:", "runs: not a count"),
        (HEADER + "leak,p,0.4,0.4\n", ":2:1:", "row has 4 cells, no lower"),
    ],
)
def test_a_bad_thresholds_file_is_a_located_input_error(tmp_path, text, where, what):
    from sra_aug.errors import InputError

    path = tmp_path / "s.thresholds.csv"
    path.write_text(text)
    with pytest.raises(InputError) as err:
        read_thresholds(path)
    assert err.value.exit_code == 2 and str(err.value).startswith(f"{path}{where} ") and what in str(err.value)
