"""The powertrain through the compiler: engine torque curve, ratios, open differential, mount reaction."""

import numpy as np
import pytest

from sra_aug.library.driving import powertrain
from sra_aug.netlist.io import loads
from sra_aug.scenario import run


def _model(drive: str, throttle: float, steer: float = 0.0, engine: str = "transverse") -> str:
    v = 15.0
    w = v / 0.344
    flanges = powertrain.DRIVES[drive]
    return (
        "sra: 1\nmodel: pt\ncomponents:\n"
        f"  - {{name: car, type: driving.CompactCar, params: {{Cw: 0, f_roll: 0, engine: {engine}}}, "
        f"init: {{vx: {v!r}, w_fl: {w!r}, w_fr: {w!r}, w_rl: {w!r}, w_rr: {w!r}}}}}\n"
        f"  - {{name: pt, type: driving.Powertrain, params: {{drive: {drive}, i_gear: 1.5, i_final: 3.4}}}}\n"
        f"  - {{name: pedal, type: signal.Constant, params: {{k: {throttle!r}}}}}\n"
        f"  - {{name: wheel, type: signal.Constant, params: {{k: {steer!r}}}}}\n"
        "connections:\n  - [pedal.y, pt.throttle]\n  - [wheel.y, car.steer]\n  - [pt.support, car.mount]\n"
        + "".join(f"  - [pt.flange_{f}, car.hub_{f}]\n" for f in flanges)
        + "outputs: [car.vx, car.w_fl, car.w_fr, car.w_rl, car.w_rr, car.pitch, car.roll, pt.w_engine, pt.T_engine]\n"
        "experiment: {t_end: 3.0, interval: 0.01, solver: LSODA, rtol: 1e-7, atol: 1e-9}\n"
    )


def test_rear_drive_accelerates_by_the_engine_torque_through_the_ratios():
    r = run(loads(_model("rear", 0.5), "yaml"))
    w_engine = r["pt.w_engine"]
    ratio = 1.5 * 3.4
    assert w_engine == pytest.approx(ratio * 0.5 * (r["car.w_rl"] + r["car.w_rr"]), rel=1e-9)
    curve = np.array(powertrain.TORQUE_CURVE)
    torque = 0.5 * np.interp(w_engine, curve[:, 0], curve[:, 1])
    assert r["pt.T_engine"] == pytest.approx(torque, rel=1e-6)
    # drive force ratio*eta*T/R accelerates the car and the spin of all four wheels
    late = r.time > 1.0
    m, J, R = 1093.3, 1.7, 0.344
    a = ratio * 0.95 * torque[late] / R / (m + 4 * J / R**2)
    assert np.gradient(r["car.vx"], r.time)[late].mean() == pytest.approx(a.mean(), rel=0.02)
    # the housing's reaction i_gear*T_engine pitches the transverse-engine car (nose up under drive)
    assert r["car.pitch"][-1] < 0.0


def test_open_differential_splits_the_torque_equally_while_the_wheels_turn_at_different_speeds():
    r = run(loads(_model("front", 0.3, steer=1.5), "yaml"))
    # in the left turn the unloaded inner (left) wheel takes the same torque on less load: it spins up
    assert r["car.w_fl"][-1] > 1.2 * r["car.w_fr"][-1]
    assert r["pt.w_engine"][-1] == pytest.approx(1.5 * 3.4 * 0.5 * (r["car.w_fl"][-1] + r["car.w_fr"][-1]), rel=1e-9)


def test_all_wheel_drive_and_a_longitudinal_engine_roll_the_body():
    r = run(loads(_model("all", 0.5, engine="longitudinal"), "yaml"))
    assert r["pt.w_engine"][-1] == pytest.approx(
        1.5 * 3.4 * 0.25 * sum(r[f"car.w_{w}"][-1] for w in ("fl", "fr", "rl", "rr")), rel=1e-9)
    # the body rolls against the housing's reaction -i_gear*T_engine on its roll stiffness
    k_roll = 0.5 * 24453.0 * 1.387**2 + 6914.9 + 0.5 * 19635.5 * 1.364**2 + 2643.6 - 1093.3 * 9.80665 * 0.575
    assert r["car.roll"][-1] == pytest.approx(-1.5 * r["pt.T_engine"][-1] / k_roll, rel=0.03)
