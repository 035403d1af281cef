"""MSL's CombiTimeTable and TimeTable (signal.CombiTimeTable, signal.TimeTable) against values
computed by hand from the table rows: interpolation, jumps, offsets, start/shift/scale of time,
the extrapolations, and integrals that are exact only where every breakpoint is an event."""

from __future__ import annotations

import numpy as np
import pytest

from sra_aug.errors import InputError, ModelStructureError
from sra_aug.netlist.io import loads
from sra_aug.scenario import run


def _run(components: str, t_end: float, connections: str = "", interval: float = 0.01):
    text = (f"sra: 1\nmodel: tables\ncomponents:\n{components}"
            + (f"connections:\n{connections}" if connections else "")
            + f"experiment: {{t_end: {t_end}, interval: {interval}}}\n")
    return run(loads(text, "yaml", "tables.yaml"), {})


def _at(result, name: str, t: float, side: str = "right") -> float:
    """The value at t (after an event at t with side='right', before it with 'left'; an event
    located by its crossing lies within 1e-9 s of t)."""
    (near,) = np.nonzero(np.abs(result.time - t) < 1e-9)
    assert near.size
    return float(result[name][near[-1] if side == "right" else near[0]])


def test_periodic_constant_segments_hold_the_previous_row_in_every_period():
    # MSL's Motor loss table: 100 W on [0, 360) and 1000 W on [360, 600) of every 600 s period
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 100, 500], [360, 1000, 500], "
             "[600, 100, 500]], smoothness: ConstantSegments, extrapolation: Periodic}}\n"
             "  - {name: energy, type: signal.Integrator}\n", 2000.0, "  - [tab.y1, energy.u]\n", interval=1.0)
    for t, value in ((0, 100), (359, 100), (360, 1000), (599, 1000), (600, 100), (1199, 1000), (1200, 100),
                     (1560, 1000), (1990, 100)):
        assert _at(r, "tab.y1", t) == value
        assert _at(r, "tab.y2", t) == 500
    assert _at(r, "tab.y1", 1200.0, side="left") == 1000  # the left limit before the wrap
    # three full periods of 100*600 + 900*240, then 200 s at 100 W
    assert r["energy.y"][-1] == pytest.approx(3 * (100 * 600 + 900 * 240) + 100 * 200, rel=1e-12)


def test_linear_segments_with_a_jump_offset_scaled_and_shifted_time_and_last_two_points():
    # x = (time - 0.1)/2 on rows (0, 0), (1, 1), (1, 3), (2, 2); y = 0.5 + table(x) from time 0.2 on
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 0], [1, 1], [1, 3], [2, 2]], "
             "offset: [0.5], startTime: 0.2, shiftTime: 0.1, timeScale: 2}}\n", 6.0)
    assert _at(r, "tab.y1", 0.1) == 0.5  # before startTime: the offset
    assert _at(r, "tab.y1", 0.2, side="left") == 0.5
    assert _at(r, "tab.y1", 0.2) == pytest.approx(0.5 + 0.05, abs=1e-12)
    assert _at(r, "tab.y1", 1.1) == pytest.approx(0.5 + 0.5, abs=1e-12)
    assert _at(r, "tab.y1", 2.1, side="left") == pytest.approx(0.5 + 1.0, abs=1e-12)  # the jump at x = 1
    assert _at(r, "tab.y1", 2.1) == pytest.approx(0.5 + 3.0, abs=1e-12)
    assert _at(r, "tab.y1", 3.1) == pytest.approx(0.5 + 2.5, abs=1e-12)
    # beyond the last row: the line through the last two, slope -1 per unit of x
    assert _at(r, "tab.y1", 6.0) == pytest.approx(0.5 + 2.0 - (2.95 - 2.0), abs=1e-12)


def test_hold_last_point_before_and_after_the_rows_and_two_columns():
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[1, 4, -1], [2, 6, -3]], "
             "columns: [3, 2], offset: [1, 10], extrapolation: HoldLastPoint}}\n", 3.0)
    assert _at(r, "tab.y1", 0.5) == 1 - 1 and _at(r, "tab.y2", 0.5) == 10 + 4
    assert _at(r, "tab.y1", 1.5) == pytest.approx(1 - 2) and _at(r, "tab.y2", 1.5) == pytest.approx(10 + 5)
    assert _at(r, "tab.y1", 3.0) == 1 - 3 and _at(r, "tab.y2", 3.0) == 10 + 6
    assert np.all(r["tab.y3"] == 0.0)  # unused outputs


def test_periodic_linear_segments_repeat_the_span_and_jump_back_at_its_end():
    # span 2 s: 0 -> 4 on [0, 1), 4 -> 0 on [1, 2); integral per period 4
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 0], [1, 4], [2, 0]], "
             "extrapolation: Periodic}}\n  - {name: area, type: signal.Integrator}\n", 7.0,
             "  - [tab.y1, area.u]\n")
    for t, value in ((0.5, 2.0), (2.5, 2.0), (3.25, 3.0), (4.0, 0.0), (5.0, 4.0), (6.75, 3.0)):
        assert _at(r, "tab.y1", t) == pytest.approx(value, abs=1e-9)
    assert r["area.y"][-1] == pytest.approx(3 * 4 + 2, rel=1e-5)  # a ramp: within the solver tolerance


def test_time_table_extrapolates_through_the_first_and_last_two_rows():
    r = _run("  - {name: tt, type: signal.TimeTable, params: {table: [[0, 0], [1, 2], [2, 1]], offset: 1, "
             "shiftTime: -1}}\n  - {name: area, type: signal.Integrator}\n", 4.0, "  - [tt.y, area.u]\n")
    # x = time + 1: 2 at t = 0 ... 1 at t = 1, then on the last line, slope -1
    assert _at(r, "tt.y", 0.0) == pytest.approx(1 + 2)
    assert _at(r, "tt.y", 0.5) == pytest.approx(1 + 1.5)
    assert _at(r, "tt.y", 4.0) == pytest.approx(1 + 1 - 3)
    # integral of 1 + (2 - t) over [0, 4]: 4 + 8 - 8 = 4, the rows are events, so within the solver tolerance
    assert r["area.y"][-1] == pytest.approx(4.0, rel=1e-6)


def test_continuous_derivative_is_akimas_spline_and_extrapolates_with_its_end_slopes():
    # rows (0, 0), (1, 0), (2, 1), (3, 1): divided differences 0, 1, 0, continued as MSL does to
    # -2, -1 | 0, 1, 0 | -1, -2; Akima's slopes -0.5, 0.5, 0.5, -0.5; the Hermite cubic through
    # (0, 0) and (1, 0) with slopes -0.5 and 0.5 is -0.125 at 0.5
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 0], [1, 0], [2, 1], [3, 1]], "
             "smoothness: ContinuousDerivative, shiftTime: 1}}\n", 5.0)
    for time, value in ((0.0, 0.5), (1.5, -0.125), (2.0, 0.0), (2.5, 0.5), (3.5, 1.125), (4.0, 1.0), (5.0, 0.5)):
        assert _at(r, "tab.y1", time) == pytest.approx(value, abs=1e-12), time  # abscissa: time - 1
    # a continuous derivative at the inner rows (one-sided difference quotients agree)
    h = 0.01  # the output interval
    for row in (2.0, 3.0):
        left = (_at(r, "tab.y1", row, "left") - _at(r, "tab.y1", row - h)) / h
        right = (_at(r, "tab.y1", row + h) - _at(r, "tab.y1", row)) / h
        assert left == pytest.approx(right, abs=2e-2) and right == pytest.approx(0.5, abs=2e-2)


def test_constant_segments_extrapolate_through_the_last_two_rows():
    # MSL: LastTwoPoints is the line through the end rows whatever the smoothness
    r = _run("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 1], [1, 2]], "
             "smoothness: ConstantSegments}}\n", 3.0)
    assert _at(r, "tab.y1", 0.5) == 1.0 and _at(r, "tab.y1", 1.0) == 2.0
    assert _at(r, "tab.y1", 3.0) == pytest.approx(4.0, abs=1e-12)


@pytest.mark.parametrize("params,message", [
    ("{table: [[0, 1], [1, 2]], columns: [3]}", "columns \\[3.0\\]: each must be a column 2 .. 2"),
    ("{table: [[0, 1], [1, 2]], offset: [1, 2, 3]}", "offset has 3 entries"),
    ("{table: [[1, 1]], extrapolation: Periodic}", "Periodic extrapolation needs"),
    ("{table: [[0, 1], [1, 2], [1, 3]], smoothness: ContinuousDerivative}", "ContinuousDerivative needs increasing"),
])
def test_bad_combi_time_tables_are_located_errors(params, message):
    with pytest.raises(ModelStructureError, match=message) as err:
        _run(f"  - {{name: tab, type: signal.CombiTimeTable, params: {params}}}\n", 1.0)
    assert err.value.pos is not None and err.value.pos.line == 4


def test_time_table_needs_two_columns_and_a_first_time_of_zero():
    with pytest.raises(ModelStructureError, match="first time of the table must be 0"):
        _run("  - {name: tt, type: signal.TimeTable, params: {table: [[1, 1], [2, 2]]}}\n", 1.0)
    with pytest.raises(ModelStructureError, match="has 3 columns"):
        _run("  - {name: tt, type: signal.TimeTable, params: {table: [[0, 1, 2], [2, 2, 2]]}}\n", 1.0)


def test_table_size_is_bounded_before_any_work():
    rows = ", ".join(f"[{k}, {k}]" for k in range(5001))
    with pytest.raises(InputError, match="more than 10000 entries"):
        _run(f"  - {{name: tab, type: signal.CombiTimeTable, params: {{table: [{rows}]}}}}\n", 1.0)


NO_EXTRAPOLATION = ("  - {name: tab, type: signal.CombiTimeTable, params: {table: [[0, 0], [2, 4]], "
                    "extrapolation: NoExtrapolation, startTime: 0.5, shiftTime: SHIFT}}\n"
                    "  - {name: area, type: signal.Integrator}\n")


def test_no_extrapolation_stops_the_run_where_time_leaves_the_table():
    """MSL's NoExtrapolation: y = 2*(time - shiftTime) inside [shiftTime, shiftTime + 2]; from
    startTime on, a time outside that range is an error naming the block and the time, with the
    result up to it (the area under y, (t - shiftTime)^2 from startTime = shiftTime)."""
    from sra_aug.errors import SimulationError

    inside = _run(NO_EXTRAPOLATION.replace("SHIFT", "0.5"), 2.5, "  - [tab.y1, area.u]\n", interval=0.1)
    assert _at(inside, "area.y", 2.5) == pytest.approx(4.0, abs=1e-6)
    with pytest.raises(SimulationError) as err:  # past the end: stops at 2.5 exactly
        _run(NO_EXTRAPOLATION.replace("SHIFT", "0.5"), 5.0, "  - [tab.y1, area.u]\n", interval=0.1)
    assert err.value.time == pytest.approx(2.5) and "component 'tab'" in str(err.value)
    assert "NoExtrapolation" in str(err.value)
    partial = err.value.partial
    assert partial.time[-1] == pytest.approx(2.5) and partial["area.y"][-1] == pytest.approx(4.0, abs=1e-6)
    with pytest.raises(SimulationError) as err:  # startTime 0.5 before the range's start at 1
        _run(NO_EXTRAPOLATION.replace("SHIFT", "1"), 2.0, "  - [tab.y1, area.u]\n", interval=0.1)
    assert err.value.time == pytest.approx(0.5)
