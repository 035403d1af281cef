"""The registered driving components state the library's laws: residuals vanish on the numeric laws.

Each component's equations are evaluated by substituting numbers for every symbol (parameters,
states, port variables) and the numeric rates of the same laws for the derivatives; every
residual must vanish. This checks the wiring of ports, parameters and states without a compiler.
"""

from types import SimpleNamespace

import numpy as np
import pytest

from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.library.driving import checks, driver, maneuvers, tyre, vehicle


def _evaluate(residuals, values: dict[str, float], rates: dict[str, float]):
    mapping = {ex.sym(k): ex.const(v) for k, v in values.items()}
    mapping.update({ex.sym(k, 1): ex.const(v) for k, v in rates.items()})
    out = []
    for r in ex.substitute(residuals, mapping):
        assert ex.is_const(r), f"unresolved symbols {sorted(s.args[0] for s in ex.free_symbols(r))}"
        out.append(ex.value(r))
    return out


def _defaults(ctype):
    return {p.name: p.default for p in ctype.parameters if not p.structural and p.kind != "table"}


@pytest.mark.parametrize("type_name, structural", [
    ("driving.CompactCar", {"road": "wet"}),
    ("driving.StationWagon", {"susp_rear": "rigid", "engine": "longitudinal"}),
    ("driving.SUV", {"susp_front": "rigid", "steering": "wheels"}),
])
def test_vehicle_equations_are_the_two_track_laws(type_name, structural):
    ctype = registry()[type_name]
    p = SimpleNamespace(**{**_defaults(ctype), "m_load": 80.0, "x_load": -0.9, "y_load": 0.3, "tyre_fr.LMUY": 0.7,
                            "tyre_rl.pressure_loss": 0.3, "tyre_rr.tread_wear": 0.5})
    cfg = vehicle.config({**{k: ctype.parameter(k).default for k in vehicle.CHOICES}, **structural})
    q = SimpleNamespace(x=3.0, y=-0.4, yaw=0.05, vx=21.0, vy=0.3, yaw_rate=0.12, z=-0.01, vz=0.02, roll=0.03,
                        roll_rate=-0.1, pitch=0.01, pitch_rate=0.05, s=3.1,
                        w={"fl": 62.0, "fr": 61.0, "rl": 60.5, "rr": 61.5})
    hub = {"fl": 120.0, "fr": 100.0, "rl": -300.0, "rr": -250.0}
    inputs = {"steer": 0.6, "angle_fl": 0.05, "angle_fr": 0.04}
    angles = vehicle.road_wheel_angles(p, cfg, inputs["steer"], {"fl": 0.05, "fr": 0.04})
    shared = {}

    def named(name, value):
        shared[f"car.{name}"] = value
        return value

    out = vehicle.two_track(p, cfg, q, angles, hub, 35.0, named)
    values = {f"car.{k}": v for k, v in vars(p).items()}
    values.update({f"car.{k}": getattr(q, k) for k in vehicle.STATES})
    values.update({f"car.w_{w}": q.w[w] for w in vehicle.WHEELS})
    values.update({f"car.hub_{w}.tau": hub[w] for w in vehicle.WHEELS})
    values.update({f"car.hub_{w}.phi": 1.0 for w in vehicle.WHEELS})
    values.update({f"car.{k}": v for k, v in inputs.items()})
    values.update({"car.mount.tau": 35.0, "car.mount.phi": q.roll if cfg.engine == "longitudinal" else q.pitch})
    values.update({"car.v": out.speed, "car.a_x": out.ax, "car.a_y": out.ay, "car.curvature": out.curvature,
                   "car.delta": out.delta})
    values.update(shared)  # Fz, kappa, alpha, Fx, Fy of each wheel
    assert len(shared) == 5 * 4
    rates = {f"car.{k}": getattr(out, f"d{k}") for k in vehicle.STATES}
    rates.update({f"car.w_{w}": out.dw[w] for w in vehicle.WHEELS})
    rates.update({f"car.hub_{w}.phi": q.w[w] for w in vehicle.WHEELS})
    residuals = ctype.equations("car", structural=structural)
    assert max(abs(r) for r in _evaluate(residuals, values, rates)) < 1e-9


def test_donges_driver_equations_are_its_laws():
    ctype = registry()["driving.Driver"]
    d = SimpleNamespace(**{**_defaults(ctype), "s_brake": 40.0, "decel": 4.0, "v_end": 5.0})
    view = SimpleNamespace(x=30.0, y=1.2, yaw=0.1, v=21.0, curvature=0.004)
    track = maneuvers.iso3888_1(d.width, d.offset, d.blend)
    ff, fb = driver.donges_command(d, track, view)
    gas, brake = driver.speed_control(d, view.v, 45.0)
    steer, delta_fb = 0.3, 0.01
    values = {f"drv.{k}": v for k, v in vars(d).items()}
    values.update({"drv.x": view.x, "drv.y": view.y, "drv.yaw": view.yaw, "drv.v": view.v,
                   "drv.curvature": view.curvature, "drv.s": 45.0, "drv.steer": steer,
                   "drv.delta_fb": delta_fb, "drv.gas": gas, "drv.brake": brake})
    rates = {"drv.delta_fb": (fb - delta_fb) / d.T_react,
             "drv.steer": d.rate_max * np.tanh((ff + d.i_steer * delta_fb - steer) / (d.rate_max * d.T_steer))}
    residuals = ctype.equations("drv", structural={"track": "iso3888-1"})
    assert max(abs(r) for r in _evaluate(residuals, values, rates)) < 1e-9
    assert brake > 0.0 and gas == 0.0  # inside the braking stretch


def test_cone_check_equation_is_the_corner_margin():
    ctype = registry()["driving.ConeCheck"]
    values = {f"cc.{k}": v for k, v in _defaults(ctype).items()}
    values.update({"cc.x": 50.0, "cc.y": 3.3, "cc.yaw": 0.08})
    track = maneuvers.iso3888_1(values["cc.width"])
    expected = checks.corners_margin(track, checks.body_corners(50.0, 3.3, 0.08, values["cc.front"],
                                                                values["cc.rear"], values["cc.width"]))
    values["cc.margin"] = expected
    (r,) = _evaluate(ctype.equations("cc", structural={"track": "iso3888-1"}), values, {})
    assert abs(r) < 1e-12
    assert -1.0 < expected < 1.0


def test_unknown_lane_track_is_named():
    with pytest.raises(ValueError, match="known: iso3888-1"):
        maneuvers.lane_track("slalom")
