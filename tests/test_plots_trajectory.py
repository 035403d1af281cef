"""The Figure-15 trajectory plot: the data it draws against hand calculations and a simulation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from sra_aug.netlist.io import load
from sra_aug.report.plots import Cones, cones_of, save_figure, trajectory_data, trajectory_figure
from sra_aug.sim.result import Result

ROOT = Path(__file__).resolve().parents[1]
W, FRONT, REAR = 1.61, 2.0, 2.5
ISO = Cones("cones", "iso3888-1", W, 3.5, FRONT, REAR)


def straight_run(speed=10.0, t_end=15.0, n=1501) -> Result:
    t = np.linspace(0.0, t_end, n)
    return Result(t, {"car.x": speed * t - 5.0, "car.y": 0.0 * t, "car.yaw": 0.0 * t})


def test_gates_are_the_iso_3888_1_lanes_by_hand():
    # lane 1: 1.1*w + 0.25 wide, centred on 0; lane 3's right row 3.5 m left of lane 1's;
    # lanes 5-6 (one gate of 30 m) on lane 1's right row, 1.3*w + 0.25 wide
    d = trajectory_data({"a": straight_run()}, "car.x", "car.y", cones=ISO)
    r1 = -(1.1 * W + 0.25) / 2
    expected = [(0, 15, r1, -r1), (45, 70, r1 + 3.5, r1 + 3.5 + 1.2 * W + 0.25), (95, 125, r1, r1 + 1.3 * W + 0.25)]
    assert np.allclose(d.gates, expected, atol=1e-12)


def test_straight_run_hits_lane_three_by_the_hand_computed_margin():
    res = straight_run()
    d = trajectory_data({"straight": res}, "car.x", "car.y", "car.yaw", ISO, pose_every=5.0)
    (run,) = d.runs
    assert np.array_equal(run.x, res["car.x"]) and np.array_equal(run.y, res["car.y"])
    # driving straight at y = 0 the lower corners are w/2 below lane 3's right row at 2.4895 m
    assert run.worst.margin == pytest.approx(-(3.5 - (1.1 * W + 0.25) / 2 + W / 2), abs=1e-9)
    # ... reached as soon as a corner is inside lane 3's stretch
    assert any(45.0 <= cx <= 70.0 and cy == pytest.approx(-W / 2) for cx, cy in run.worst.corners)
    # yaw = 0: the corners are the CG shifted by front/rear along x and w/2 across
    for pose in run.poses:
        xc = 10.0 * pose.time - 5.0
        expected = [(xc + FRONT, W / 2), (xc + FRONT, -W / 2), (xc - REAR, W / 2), (xc - REAR, -W / 2)]
        assert np.allclose(pose.corners, expected, atol=1e-12)
    # one outline every 5 m of the 125 m track, the car on it at each
    assert len(run.poses) == 26
    assert all(0.0 <= 10.0 * p.time - 5.0 <= 125.0 for p in run.poses)


def test_without_yaw_or_cones_only_the_paths_are_drawn():
    d = trajectory_data({"a": straight_run()}, "car.x", "car.y")
    assert d.gates == () and d.runs[0].poses == () and d.runs[0].worst is None


def test_simulated_paths_and_the_cone_check_agree(tmp_path):
    from sra_aug.scenario import run as run_scenario

    netlist = load(ROOT / "examples/models/vehicle_dlc.yaml")
    cones = cones_of(netlist)
    assert cones == Cones("cones", "iso3888-1", 1.61, 3.5, 2.0, 2.5)
    nominal = run_scenario(netlist, {})
    slow = run_scenario(netlist, {"driver.v_entry": 70 / 3.6})
    d = trajectory_data({"nominal": nominal, "70 km/h": slow}, "car.x", "car.y", "car.yaw", cones)
    for run, res in zip(d.runs, (nominal, slow)):
        assert np.array_equal(run.x, res["car.x"]) and np.array_equal(run.y, res["car.y"])
        # the plot's worst pose is the minimum the compiled cone check computed from the same signals
        assert run.worst.margin == pytest.approx(float(np.min(res["cones.margin"])), abs=1e-9)
        assert run.worst.time == pytest.approx(float(res.time[np.argmin(res["cones.margin"])]))
    fig = trajectory_figure(d)
    lines = [ln for ln in fig.axes[0].lines if ln.get_label() in ("nominal", "70 km/h")]
    assert [ln.get_label() for ln in lines] == ["nominal", "70 km/h"]
    assert np.array_equal(lines[0].get_xdata(), nominal["car.x"]) and np.array_equal(lines[1].get_ydata(), slow["car.y"])
    cone_rows = {round(float(y), 6) for ln in fig.axes[0].lines if ln.get_marker() == "^" for y in ln.get_ydata()}
    assert cone_rows == {round(v, 6) for g in d.gates for v in (g[2], g[3])}
    png, svg = save_figure(fig, tmp_path / "trajectory")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert etree.parse(str(svg)).getroot().tag.endswith("svg")
