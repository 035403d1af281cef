"""Plots, the HTML report and the FMEA draft of a sweep of the hand-computable toy model."""

import csv
import re

import numpy as np
import pytest

from sra_aug.report.fmea import fmea_csv, fmea_lines
from sra_aug.report.html import html_report
from sra_aug.report.plots import (
    figure_bytes,
    grid_pairs,
    overlay_figure,
    save_figure,
    single_fault_series,
    sweep_figures,
)
from sra_aug.sim.result import Result
from sra_aug.sweep.evaluate import FunctionModel
from sra_aug.sweep.execute import run_sweep
from sra_aug.sweep.plan import make_plan, parse_fault_option
from sra_aug.sweep.runner_local import LocalRunner
from sra_aug.sweep.table import read_manifest
from sweep_toy import P_S, toy

REQS = ("pressure", "supply")


def _sweep(tmp_path, mode, *specs, **kw):
    plan = make_plan([parse_fault_option(s) for s in specs], mode)
    with LocalRunner(1) as runner:
        return run_sweep(FunctionModel(toy, REQS, **kw), plan, tmp_path / "s.csv", runner)


@pytest.fixture
def table(tmp_path):
    from sra_aug.sweep.table import read_table

    _sweep(tmp_path, "one-at-a-time", "leak=0:1:0.1", "clog=0:1:0.25", "stuck.active")
    return read_table(tmp_path / "s.csv")


def test_single_fault_series_keeps_others_nominal(table):
    s = single_fault_series(table, "clog.intensity")
    assert s.x == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert all(dict(r.values)["leak.intensity"] == 0.0 and not dict(r.values)["stuck.active"] for r in s.rows)


def test_figures_are_valid_png_and_svg(table, tmp_path):
    figs = sweep_figures(table)
    assert [stem for stem, _, _ in figs] == ["effect_leak.intensity", "effect_clog.intensity", "effect_stuck.active"]
    paths = save_figure(figs[0][2], tmp_path / "plots" / figs[0][0])
    png, svg = (p.read_bytes() for p in paths)
    assert png.startswith(b"\x89PNG\r\n\x1a\n") and b"<svg" in svg[:400]
    # the margin panel draws the table's margins of each requirement over the fault's values
    ax_check, ax_margin = figs[0][2].axes
    s = single_fault_series(table, "leak.intensity")
    for line, req in zip(ax_margin.get_lines()[:2], REQS):
        assert list(line.get_xdata()) == s.x
        assert list(line.get_ydata()) == [r.margin(req) for r in s.rows]


def test_heatmap_only_for_full_two_fault_grids(tmp_path):
    from sra_aug.sweep.table import read_table

    _sweep(tmp_path, "grid", "leak=0:1:0.5", "clog=0,0.5")
    t = read_table(tmp_path / "s.csv")
    assert grid_pairs(t) == [("leak.intensity", "clog.intensity")]
    stems = [stem for stem, _, _ in sweep_figures(t)]
    assert "heatmap_pressure_leak.intensity_clog.intensity" in stems


def test_overlay_of_signals_against_nominal():
    t = np.linspace(0, 1, 11)
    nominal = Result(t, {"p": P_S * np.ones_like(t)})
    runs = {"s1": Result(t, {"p": 0.5 * P_S * np.ones_like(t)})}
    fig = overlay_figure(nominal, runs, ["p"])
    (ax,) = fig.axes
    assert [line.get_label() for line in ax.get_lines()] == ["nominal", "s1"]
    assert np.allclose(ax.get_lines()[1].get_ydata(), 0.5 * P_S)
    assert figure_bytes(fig, "png").startswith(b"\x89PNG")


def test_fmea_lines_from_hand_computed_thresholds(table):
    lines = {(ln.fault, ln.requirement): ln for ln in fmea_lines(table)}
    # leak: pressure violated from 0.5 (5/12 < 0.5), supply from 0.8 (3/4 < 0.8, 0.75 not swept)
    assert lines[("leak", "pressure")].violated_from == 0.5
    assert lines[("leak", "supply")].violated_from == 0.8
    # clog on a 0.25 grid: pressure from 0.5 (5/12), supply from 0.75 (p = 50 bar exactly: margin 0 violates)
    assert lines[("clog", "pressure")].violated_from == 0.5
    assert lines[("clog", "supply")].violated_from == 0.75
    # stuck makes supply undecided, never violated
    st = lines[("stuck", "supply")]
    assert st.violated_from is None and st.undecided_from == 1.0
    # largest margin loss = nominal margin - margin at the strongest effect, by hand
    p1 = P_S / (1 + 1.25)
    assert lines[("leak", "pressure")].largest_margin_loss == pytest.approx((P_S / 1.25 - p1) / 60e5, rel=1e-12)
    rows = list(csv.DictReader(fmea_csv(list(lines.values())).splitlines()))
    assert {"severity", "occurrence", "detection"} <= set(rows[0])


def test_html_report_is_self_contained_and_escaped(table, tmp_path):
    images = [(title, figure_bytes(fig, "png")) for _, title, fig in sweep_figures(table)]
    manifest = read_manifest(tmp_path / "s.csv")
    manifest["model"]["name"] = "<b>x</b>"
    page = html_report("sweep <test>", table, manifest, images=images, fmea=fmea_lines(table))
    assert "sweep &lt;test&gt;" in page and "&lt;b&gt;x&lt;/b&gt;" in page
    assert not re.search(r"(src|href)\s*=\s*['\"]?(https?:)?//", page)  # nothing fetched
    assert page.count("data:image/png;base64,") == len(images)
    # one table row per scenario, coloured by result
    assert page.count("<tr>") >= len(table.rows) + 1
    assert 'class="c0"' in page and 'class="cu"' in page


def _same_results(values):
    """Two requirements with identical results everywhere (as the drivetrain's slip and general)."""
    ok = 1 if values["leak.intensity"] < 0.5 else 0
    return [("general", ok, 0.5 - values["leak.intensity"]), ("slip", ok, 0.5 - values["leak.intensity"])]


def test_requirements_with_identical_results_stay_visible(tmp_path):
    from sra_aug.report.plots import CHECK_SPREAD, fault_effect_figure
    from sra_aug.sweep.table import read_table

    plan = make_plan([parse_fault_option("leak=0:1:0.25")], "one-at-a-time")
    with LocalRunner(1) as runner:
        run_sweep(FunctionModel(_same_results, ("general", "slip")), plan, tmp_path / "s.csv", runner)
    fig = fault_effect_figure(read_table(tmp_path / "s.csv"), "leak.intensity")
    ax_check, ax_margin = fig.axes
    general, slip = ax_check.get_lines()[:2]
    # the result lines are apart by CHECK_SPREAD, the margin lines (equal data) by marker and dash
    assert np.allclose(np.asarray(slip.get_ydata()) - np.asarray(general.get_ydata()), CHECK_SPREAD)
    g, s = ax_margin.get_lines()[:2]  # the zero line comes after them
    assert list(g.get_ydata()) == list(s.get_ydata())
    assert (g.get_marker(), g.get_linestyle()) != (s.get_marker(), s.get_linestyle())


def test_overlay_axes_carry_units():
    from pathlib import Path

    from sra_aug.netlist.io import load
    from sra_aug.report.plots import signal_units

    netlist = load(Path(__file__).resolve().parents[1] / "examples/models/oscillators_fig1.yaml")
    units = signal_units(netlist, ["C1.v", "mass.s", "volume.p", "pipe.q", "C1.p.i"])
    assert units == {"C1.v": "V", "mass.s": "m", "volume.p": "Pa", "pipe.q": "m3/s", "C1.p.i": "A"}
    t = np.linspace(0.0, 1.0, 5)
    res = Result(t, {"C1.v": t, "mass.s": 2 * t})
    fig = overlay_figure(res, {"s1": res}, ["C1.v", "mass.s"], units)
    assert [ax.get_ylabel() for ax in fig.axes] == ["C1.v [V]", "mass.s [m]"]
    assert fig.axes[-1].get_xlabel() == "time [s]"
