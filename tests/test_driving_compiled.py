"""The compiled driving components: braking, cornering and driving checks through the compiler.

Models are written as netlists here (brakes from the rotational library, signal blocks for the
inputs) and simulated by the equation compiler; the references are closed forms and the linear
single-track model, as in tests/test_driving_vehicle.py.
"""

import math

import numpy as np
import pytest

from sra_aug.library.driving import vehicle
from sra_aug.netlist.io import load, loads
from sra_aug.scenario import run

V100 = 100 / 3.6
W0 = V100 / 0.344


def _car(init_v: float) -> str:
    w = init_v / 0.344
    return (f"  - {{name: car, type: driving.CompactCar, params: {{Cw: 0, f_roll: 0, camber_f: 0, camber_r: 0}}, "
            f"init: {{vx: {init_v!r}, w_fl: {w!r}, w_fr: {w!r}, w_rl: {w!r}, w_rr: {w!r}}}}}\n")


def _braking_model(normal_forces: dict[str, float]) -> str:
    """The car with a rotational.RegularisedBrake on every hub, each pressed by a constant normal force."""
    text = "sra: 1\nmodel: stop\ncomponents:\n" + _car(V100)
    conns = []
    for w in vehicle.WHEELS:
        text += (f"  - {{name: brake_{w}, type: rotational.RegularisedBrake, params: {{mu: 0.4, r_eff: 0.1, nSurfaces: 2, "
                 f"w_eps: 0.5}}}}\n  - {{name: housing_{w}, type: rotational.Fixed}}\n"
                 f"  - {{name: force_{w}, type: signal.Constant, params: {{k: {normal_forces.get(w, 0.0)!r}}}}}\n")
        conns += [f"[car.hub_{w}, brake_{w}.flange_a]", f"[brake_{w}.flange_b, housing_{w}.flange]",
                  f"[force_{w}.y, brake_{w}.u]"]
    text += "connections:\n" + "".join(f"  - {c}\n" for c in conns)
    return text + "outputs: [car.x, car.y, car.yaw, car.vx]\nexperiment: {t_end: 7.0, interval: 0.001, solver: LSODA, rtol: 1e-6, atol: 1e-8}\n"


def test_straight_stop_from_100_kmh_against_the_brake_torque():
    forces = {"fl": 8000.0, "fr": 8000.0, "rl": 3500.0, "rr": 3500.0}
    r = run(loads(_braking_model(forces), "yaml"))
    p = vehicle.CompactCar
    m, J, R = (p.parameter(n).default for n in ("m", "J_wheel", "R_wheel"))
    torque = sum(0.4 * 0.1 * 2 * f for f in forces.values())
    a = torque / R / (m + 4 * J / R**2)
    vx = r["car.vx"]
    stop = np.argmax(vx < 0.05)
    assert stop > 0
    assert r["car.x"][stop] == pytest.approx(V100**2 / (2 * a), rel=0.03)
    mid = (vx < 0.8 * V100) & (vx > 0.2 * V100)
    assert -np.polyfit(r.time[mid], vx[mid], 1)[0] == pytest.approx(a, rel=0.03)  # (event times repeat)
    assert np.abs(r["car.y"]).max() < 0.1


def _hydraulic_braking_model(pressure: float, areas: dict[str, float], radii: dict[str, float]) -> str:
    """The car braked by the study's brake chain: pressure source -> line -> caliper -> cylinder -> pads."""
    text = "sra: 1\nmodel: stop\ncomponents:\n" + _car(V100)
    text += (f"  - {{name: demand, type: signal.Constant, params: {{k: {pressure!r}}}}}\n"
             "  - {name: master, type: hydraulic.SignalPressureSource}\n")
    conns = ["[demand.y, master.u]", "[master.port, " + ", ".join(f"line_{w}.port_a" for w in vehicle.WHEELS) + "]"]
    for w in vehicle.WHEELS:
        text += (f"  - {{name: line_{w}, type: hydraulic.LaminarResistance, params: {{R: 3.75e12}}}}\n"
                 f"  - {{name: caliper_{w}, type: hydraulic.Volume, params: {{V: 2e-5, K: 1.5e9}}, init: {{p: 0}}}}\n"
                 f"  - {{name: cylinder_{w}, type: hydraulic.Cylinder, params: {{A: {areas[w]!r}}}}}\n"
                 f"  - {{name: mount_{w}, type: translational.Fixed}}\n  - {{name: clamp_{w}, type: translational.ForceSensor}}\n"
                 f"  - {{name: brake_{w}, type: rotational.RegularisedBrake, params: {{mu: 0.38, r_eff: {radii[w]!r}, nSurfaces: 2, "
                 f"w_eps: 0.5}}}}\n  - {{name: housing_{w}, type: rotational.Fixed}}\n")
        conns += [f"[line_{w}.port_b, caliper_{w}.port, cylinder_{w}.port]", f"[cylinder_{w}.flange, clamp_{w}.flange_a]",
                  f"[clamp_{w}.flange_b, mount_{w}.flange]", f"[clamp_{w}.y, brake_{w}.u]",
                  f"[car.hub_{w}, brake_{w}.flange_a]", f"[brake_{w}.flange_b, housing_{w}.flange]"]
    text += "connections:\n" + "".join(f"  - {c}\n" for c in conns)
    return text + "outputs: [car.x, car.vx]\nexperiment: {t_end: 3.0, interval: 0.001, solver: LSODA, rtol: 1e-6, atol: 1e-8}\n"


def test_braking_deceleration_from_pressure_piston_area_pad_friction_and_radius():
    # 40 bar on the study's wheel cylinders and discs: clamp force p*A, torque mu*r_eff*2*p*A per wheel
    pressure = 40e5
    areas = {"fl": 1.49e-3, "fr": 1.49e-3, "rl": 7.0e-4, "rr": 7.0e-4}
    radii = {"fl": 0.11, "fr": 0.11, "rl": 0.10, "rr": 0.10}
    r = run(loads(_hydraulic_braking_model(pressure, areas, radii), "yaml"))
    # by hand: front 0.38 * 0.11 m * 2 * (40e5 Pa * 1.49e-3 m2) = 498.256 N.m, rear 0.38 * 0.10 * 2 * 2800 = 212.8
    torque = 2 * 498.256 + 2 * 212.8
    p = vehicle.CompactCar
    m, J, R = (p.parameter(n).default for n in ("m", "J_wheel", "R_wheel"))
    a = torque / R / (m + 4 * J / R**2)  # 3.59 m/s2: no wheel near its friction limit
    late = r.time > 0.5  # the lines fill with a time constant R_line*V/K = 0.05 s
    assert -np.polyfit(r.time[late], r["car.vx"][late], 1)[0] == pytest.approx(a, rel=0.01)


def test_one_sided_brake_yaws_the_compiled_car_toward_the_braked_side():
    r = run(loads(_braking_model({"fr": 8000.0, "rr": 3500.0}), "yaml"), t_end=3.0)
    assert r["car.yaw"][-1] < -0.01 and r["car.y"][-1] < 0.0  # right wheels braked: turns right


def _cornering_model(v: float, steer: float) -> str:
    """Constant steering-wheel angle; a proportional drive torque on the rear hubs holds the speed."""
    return (
        "sra: 1\nmodel: corner\ncomponents:\n" + _car(v)
        + f"  - {{name: wheel, type: signal.Constant, params: {{k: {steer!r}}}}}\n"
        + f"  - {{name: target, type: signal.Constant, params: {{k: {v!r}}}}}\n"
        + "  - {name: error, type: signal.Feedback}\n"
        + "  - {name: gain, type: signal.Gain, params: {k: 3000}}\n"
        + "  - {name: drive_rl, type: rotational.Torque}\n  - {name: drive_rr, type: rotational.Torque}\n"
        + "connections:\n  - [wheel.y, car.steer]\n  - [target.y, error.u1]\n  - [car.vx, error.u2]\n"
        + "  - [error.y, gain.u]\n  - [gain.y, drive_rl.u, drive_rr.u]\n"
        + "  - [drive_rl.flange, car.hub_rl]\n  - [drive_rr.flange, car.hub_rr]\n"
        + "outputs: [car.vx, car.vy, car.yaw_rate, car.a_y]\n"
        + "experiment: {t_end: 6.0, interval: 0.01, solver: LSODA, rtol: 1e-7, atol: 1e-9}\n"
    )


@pytest.mark.parametrize("v, steer", [(15.0, 0.4), (25.0, 0.2)])
def test_compiled_steady_state_cornering_matches_the_linear_single_track_model(v, steer):
    from driving_numeric import vehicle_params
    from test_driving_vehicle import linear_single_track

    r = run(loads(_cornering_model(v, steer), "yaml"))
    p = vehicle_params(camber_f=0.0, camber_r=0.0)
    speed = math.hypot(r["car.vx"][-1], r["car.vy"][-1])
    yaw_rate = linear_single_track(p, speed)[0] * steer / p.i_steer
    assert r["car.yaw_rate"][-1] == pytest.approx(yaw_rate, rel=0.03)
    assert r["car.a_y"][-1] == pytest.approx(speed * yaw_rate, rel=0.03)


def _driver_model(track: str, v: float, y0: float = 0.0, kind: str = "driving.Driver", extra: str = "") -> str:
    w = v / 0.344
    return (
        "sra: 1\nmodel: drive\ncomponents:\n"
        + f"  - {{name: car, type: driving.CompactCar, init: {{y: {y0!r}, vx: {v!r}, w_fl: {w!r}, w_fr: {w!r}, "
        + f"w_rl: {w!r}, w_rr: {w!r}}}}}\n"
        + f"  - {{name: driver, type: {kind}, params: {{track: {track}, v_entry: {v!r}{extra}}}}}\n"
        + "  - {name: throttle, type: signal.Gain, params: {k: 750}}\n"
        + "  - {name: drive_fl, type: rotational.Torque}\n  - {name: drive_fr, type: rotational.Torque}\n"
        + "connections:\n  - [car.x, driver.x]\n  - [car.y, driver.y]\n  - [car.yaw, driver.yaw]\n"
        + "  - [car.v, driver.v]\n  - [car.s, driver.s]\n  - [car.curvature, driver.curvature]\n"
        + "  - [driver.steer, car.steer]\n  - [driver.gas, throttle.u]\n  - [throttle.y, drive_fl.u, drive_fr.u]\n"
        + "  - [drive_fl.flange, car.hub_fl]\n  - [drive_fr.flange, car.hub_fr]\n"
        + "outputs: [car.x, car.y, car.yaw_rate, car.v]\n"
        + "experiment: {t_end: 10.0, interval: 0.01, solver: LSODA, rtol: 1e-6, atol: 1e-8}\n"
    )


@pytest.mark.parametrize("kind", ["driving.Driver", "driving.PurePursuitDriver"])
def test_compiled_driver_returns_to_the_straight_line(kind):
    r = run(loads(_driver_model("straight", 20.0, y0=0.5, kind=kind), "yaml"))
    y = r["car.y"]
    assert np.abs(y).max() <= 0.5 + 1e-6
    assert np.abs(y[r.time > 5.0]).max() < 0.05
    assert r["car.v"][-1] == pytest.approx(20.0, abs=0.5)


@pytest.mark.parametrize("kind", ["driving.Driver", "driving.PurePursuitDriver"])
def test_compiled_driver_follows_a_user_track_from_points(kind):
    rows = "[[0, 0], [30, 0], [70, 2], [400, 2]]"  # a 2 m lane shift over 40 m, joined by straight lines
    r = run(loads(_driver_model("table", 15.0, kind=kind, extra=f", path: {rows}"), "yaml"))
    x, y = r["car.x"], r["car.y"]
    assert np.abs(y[x < 25]).max() < 0.1
    assert np.abs(y[x > 110] - 2.0).max() < 0.05
    assert y.max() < 2.3  # bounded overshoot


def test_compiled_driver_holds_the_iso4138_circle():
    r = run(loads(_driver_model("iso4138", 12.0), "yaml"))
    offset = 40.0 - np.hypot(r["car.x"], r["car.y"] - 40.0)
    assert np.abs(offset).max() < 0.35
    late = r.time > 5.0
    assert np.ptp(offset[late]) < 0.05
    assert r["car.yaw_rate"][late].mean() == pytest.approx(r["car.v"][late].mean() / 40.0, rel=0.03)


def test_study_model_passes_nominally_and_faults_flip_its_requirements():
    from sra_aug.analysis import compile_requirements

    net = load("examples/models/vehicle_dlc.yaml")
    checks = compile_requirements(net.requirements)
    r = run(net)
    outcome = {o.name: o.value for o in checks.evaluate(r)}
    assert outcome == {"displ": 1, "slip": 1, "general": 1}
    assert r["car.v"].min() < 9.0  # it brakes inside the maneuver
    slippery = {o.name: o.value for o in checks.evaluate(run(net, {"car.mu": 0.5}))}
    assert slippery["displ"] == 0 and slippery["general"] == 0
