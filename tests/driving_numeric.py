"""A hand-written numeric model of vehicle + driver for the driving tests (no compiler involved).

It integrates the driving library's laws (``vehicle.two_track``, ``driver.*``) evaluated on floats
with scipy, with hub torques from simple closures, so the physics can be checked against closed
forms independently of the equation compiler, and the compiled model can be checked against it.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
from scipy.integrate import solve_ivp

from sra_aug.library.driving import driver, vehicle

W = vehicle.WHEELS
STATES = (*vehicle.STATES, *(f"w_{w}" for w in W))
#: The vehicle type's default structural choices.
CONFIG = vehicle.config({k: vehicle.CompactCar.parameter(k).default for k in vehicle.CHOICES})


def vehicle_params(ctype=vehicle.CompactCar, **overrides) -> SimpleNamespace:
    """A vehicle type's default parameters (the compact car's unless given), with overrides."""
    values = {p.name: p.default for p in ctype.parameters if not p.structural and p.kind != "table"}
    values.update(overrides)
    return SimpleNamespace(**values)


def driver_params(**overrides) -> SimpleNamespace:
    values = {p.name: p.default for p in driver.Driver.parameters if not p.structural}
    values.update(overrides)
    return SimpleNamespace(**values)


def simulate_vehicle(p, hub_torque, steer, v0, t_end, extra=None, t_eval=None, start=None, cfg=CONFIG):
    """Integrate the vehicle alone: ``hub_torque(t, q, ze)`` -> {wheel: tau}, ``steer(t, q, ze)``
    (the steering-wheel angle, turned by the ratio ``i_steer``).

    ``extra`` = (n, rates(t, q, z_extra, out) -> list) adds controller states after the vehicle's;
    ``start`` overrides initial values of vehicle states by name.
    Returns (solution, state-name -> row index).
    """
    n_extra = extra[0] if extra else 0

    def rates(t, z):
        q = SimpleNamespace(**dict(zip(STATES, z)))
        q.w = {w: getattr(q, f"w_{w}") for w in W}
        ze = z[len(STATES):]
        angles = vehicle.road_wheel_angles(p, cfg, steer(t, q, ze))
        out = vehicle.two_track(p, cfg, q, angles, hub_torque(t, q, ze), 0.0)
        base = [getattr(out, f"d{k}") for k in vehicle.STATES] + [out.dw[w] for w in W]
        return base + (list(extra[1](t, q, ze, out)) if extra else [])

    w0 = v0 / p.R_wheel
    z0 = [v0 if k == "vx" else 0.0 for k in vehicle.STATES] + [w0] * 4 + [0.0] * n_extra
    for name, value in (start or {}).items():
        z0[STATES.index(name)] = value
    sol = solve_ivp(rates, (0.0, t_end), z0, method="LSODA", rtol=1e-5, atol=1e-7, t_eval=t_eval, max_step=0.05)
    assert sol.status == 0, sol.message
    return sol, {name: i for i, name in enumerate(STATES)}


def closed_loop(p, d, track, v0, t_end, drive_max=1500.0, brake_max=None, start=None, t_eval=None):
    """Vehicle + Donges driver on ``track``: gas drives the front hubs, brake torques all four.

    States after the vehicle's: the driver's lagged compensatory angle and the steering-wheel angle.
    """
    brake_max = brake_max or {"fl": 1200.0, "fr": 1200.0, "rl": 500.0, "rr": 500.0}

    def pedals(q):
        return driver.speed_control(d, np.hypot(q.vx, q.vy), q.s)

    def hub_torque(t, q, ze):
        gas, brake = pedals(q)
        return {w: (0.5 * drive_max * gas if w[0] == "f" else 0.0) - brake * brake_max[w] * np.clip(q.w[w] / 0.5, -1, 1)
                for w in W}

    def steer(t, q, ze):
        return ze[1]

    def controller(t, q, ze, out):
        view = SimpleNamespace(x=q.x, y=q.y, yaw=q.yaw, v=out.speed, curvature=out.curvature)
        ff, fb = driver.donges_command(d, track, view)
        cmd = ff + d.i_steer * ze[0]
        return [(fb - ze[0]) / d.T_react, d.rate_max * np.tanh((cmd - ze[1]) / (d.rate_max * d.T_steer))]

    return simulate_vehicle(p, hub_torque, steer, v0, t_end, extra=(2, controller), t_eval=t_eval, start=start)
