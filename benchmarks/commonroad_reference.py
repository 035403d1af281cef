"""The CommonRoad reference for examples/models/vehicle_commonroad_dlc.yaml, and the comparison.

The reference is CommonRoad's multi-body model of vehicle 2 (BMW 320i; ``vehicle_dynamics_mb``
and ``parameters_vehicle2`` of the ``commonroad-vehicle-models`` package, with its own MF 5.2 tyre)
driven, independently of sra's code, by the same driver on the same path:

- path: ISO 3888-1 for a 1.61 m wide car, the lane centres joined by half-cosine ramps over
  x = 10 ... 50 m and 65 ... 100 m;
- pure pursuit from the rear axle: target on the path at L_d = max(3 m, 0.3 s * v) from the rear
  axle, road-wheel command ``delta_c = l * 2*sin(angle to target)/L_d``, actuator
  ``der(delta) = 0.4*tanh((delta_c - delta)/(0.4*0.05))`` (rate limit 0.4 rad/s, lag 0.05 s);
- speed hold: acceleration command ``1/s * (v_entry - v)``; no air drag or rolling resistance
  (the multi-body model has none);
- ``displ``: all four body corners (4.508 m x 1.61 m, centred on the wheelbase) inside every gate.

"Peak friction x0.6, slope unchanged" is ``p_dx1``, ``p_dy1`` x 0.6 in the reference (its slip
stiffnesses ``p_kx1*Fz``, ``p_ky1*Fz`` do not depend on them) and ``car.LMUX = car.LMUY = 0.6`` in
sra. Usage (needs ``pip install commonroad-vehicle-models``, which is not a dependency of sra)::

    python benchmarks/commonroad_reference.py            # the comparison table (markdown)

Each side is scanned in 5 km/h steps; the pass speed is the highest entry speed below the first
failure.
"""

from __future__ import annotations

import copy
import math
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

MODEL = Path(__file__).resolve().parent.parent / "examples" / "models" / "vehicle_commonroad_dlc.yaml"
WIDTH, LENGTH = 1.61, 4.508
RATE_MAX, T_LAG, K_V = 0.4, 0.05, 1.0
L_MIN, T_LOOK = 3.0, 0.3
SPEEDS_KMH = tuple(range(30, 105, 5))


def gates():
    """ISO 3888-1 lanes (x_start, x_end, right, left) for the car's width: lane 1 centred on y = 0."""
    w1, w3, w5 = 1.1 * WIDTH + 0.25, 1.2 * WIDTH + 0.25, 1.3 * WIDTH + 0.25
    r1 = -0.5 * w1
    return ((0.0, 15.0, r1, r1 + w1), (45.0, 70.0, r1 + 3.5, r1 + 3.5 + w3), (95.0, 125.0, r1, r1 + w5))


def path_y(x):
    """Desired path: lane centres joined by half-cosine ramps over 10-50 m and 65-100 m."""
    (_, _, r1, l1), (_, _, r3, l3), (_, _, r5, l5) = gates()
    c1, c3, c5 = 0.5 * (r1 + l1), 0.5 * (r3 + l3), 0.5 * (r5 + l5)

    def ramp(x0, x1):
        t = np.clip((x - x0) / (x1 - x0), 0.0, 1.0)
        return 0.5 * (1.0 - np.cos(np.pi * t))

    return c1 + (c3 - c1) * ramp(10.0, 50.0) + (c5 - c3) * ramp(65.0, 100.0)


def _path(x: float) -> tuple[float, float]:
    """(y, dy/dx) of the desired path at one x (math, for the integrator's many calls)."""
    (_, _, r1, l1), (_, _, r3, l3), (_, _, r5, l5) = gates()
    c1, c3, c5 = 0.5 * (r1 + l1), 0.5 * (r3 + l3), 0.5 * (r5 + l5)
    y, slope = c1, 0.0
    for x0, x1, dy in ((10.0, 50.0, c3 - c1), (65.0, 100.0, c5 - c3)):
        t = min(max((x - x0) / (x1 - x0), 0.0), 1.0)
        y += dy * 0.5 * (1.0 - math.cos(math.pi * t))
        if 0.0 < t < 1.0:
            slope += dy * 0.5 * math.pi / (x1 - x0) * math.sin(math.pi * t)
    return y, slope


def target(xa, ya, look):
    """Path point at straight-line distance ``look`` ahead of (xa, ya): Newton's method on
    ``(x - xa)^2 + (y(x) - ya)^2 - look^2`` from ``x = xa + look``."""
    x = xa + look
    for _ in range(20):
        y, slope = _path(x)
        g = (x - xa) ** 2 + (y - ya) ** 2 - look * look
        step = g / (2.0 * (x - xa) + 2.0 * (y - ya) * slope)
        x -= step
        if abs(step) < 1e-10:
            break
    return x, _path(x)[0]


def pursuit(x_rear, y_rear, yaw, v, wheelbase):
    """Road-wheel angle command of pure pursuit from the rear axle."""
    look = max(L_MIN, T_LOOK * v)
    xt, yt = target(x_rear, y_rear, look)
    alpha = math.atan2(yt - y_rear, xt - x_rear) - yaw
    return wheelbase * 2.0 * math.sin(alpha) / look


def corners_margin(x, y, yaw, front, rear):
    """Smallest distance of the four body corners inside the gate they are in (negative: outside)."""
    c, s = math.cos(yaw), math.sin(yaw)
    margin = math.inf
    for along, across in ((front, WIDTH / 2), (front, -WIDTH / 2), (-rear, WIDTH / 2), (-rear, -WIDTH / 2)):
        cx, cy = x + along * c - across * s, y + along * s + across * c
        for x0, x1, right, left in gates():
            if x0 <= cx <= x1:
                margin = min(margin, cy - right, left - cy)
    return margin


def body_extent(a, b):
    """(front, rear) of the body from the centre of gravity, the body centred on the wheelbase."""
    centre = 0.5 * (a - b)
    return 0.5 * LENGTH + centre, 0.5 * LENGTH - centre


def reference_run(v_kmh: float, lmu: float = 1.0) -> dict:
    """The CommonRoad multi-body vehicle 2 through the lane change at ``v_kmh`` entry speed."""
    from vehiclemodels.init_mb import init_mb
    from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
    from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

    p = parameters_vehicle2()
    p.tire = copy.copy(p.tire)
    p.tire.p_dx1 *= lmu
    p.tire.p_dy1 *= lmu
    v0 = v_kmh / 3.6
    wheelbase = p.a + p.b
    front, rear = body_extent(p.a, p.b)

    def rhs(t, x):
        xr, yr = x[0] - p.b * math.cos(x[4]), x[1] - p.b * math.sin(x[4])
        speed = math.hypot(x[3], x[10])
        command = pursuit(xr, yr, x[4], speed, wheelbase)
        rate = RATE_MAX * math.tanh((command - x[2]) / (RATE_MAX * T_LAG))
        return vehicle_dynamics_mb(list(x), [rate, K_V * (v0 - speed)], p)

    t_end = 130.0 / v0 + 0.5
    x0 = init_mb([0.0, 0.0, 0.0, v0, 0.0, 0.0, 0.0], p)
    t = np.arange(0.0, t_end, 0.01)
    sol = solve_ivp(rhs, (0.0, t_end), x0, method="LSODA", t_eval=t, rtol=1e-6, atol=1e-8)
    x, y, yaw, vx, vy = sol.y[0], sol.y[1], sol.y[4], sol.y[3], sol.y[10]
    ay = np.array([vehicle_dynamics_mb(list(sol.y[:, k]), [0.0, 0.0], p)[10] for k in range(len(t))]) + sol.y[5] * vx
    return _judge(sol.t, x, y, yaw, ay, front, rear)


def _judge(t, x, y, yaw, ay, front, rear) -> dict:
    inside = x < 125.0
    margin = min(corners_margin(x[k], y[k], yaw[k], front, rear) for k in np.flatnonzero(inside))
    return {"pass": bool(margin > 0.0 and x[-1] > 125.0), "margin": float(margin),
            "ay_peak": float(np.abs(ay[inside]).max()), "dev_peak": float(np.abs(y - path_y(x))[inside].max())}


def sra_run(v_kmh: float, lmu: float = 1.0) -> dict:
    """sra's example model at ``v_kmh`` entry speed (overrides driver.v_entry, car.LMUX, car.LMUY)."""
    from sra_aug.netlist.io import load
    from sra_aug.scenario import run

    net = load(str(MODEL))  # driver.v_entry starts the car at that speed, its wheels rolling
    r = run(net, {"driver.v_entry": v_kmh / 3.6, "car.LMUX": lmu, "car.LMUY": lmu}, t_end=130.0 / (v_kmh / 3.6) + 0.5)
    car = {c.name: c for c in net.components}["car"]
    a, b = float(car.params.get("a", 1.156)), float(car.params.get("b", 1.4227))
    front, rear = body_extent(a, b)
    return _judge(r.time, r["car.x"], r["car.y"], r["car.yaw"], r["car.a_y"], front, rear)


def pass_speed(runner, lmu: float) -> tuple[float | None, dict]:
    """Highest entry speed [km/h] of the scan that passes before the first failure, and all runs."""
    runs, best = {}, None
    for v in SPEEDS_KMH:
        runs[v] = runner(v, lmu)
        if not runs[v]["pass"]:
            break
        best = v
    return best, runs


def main() -> int:
    rows = []
    for lmu in (1.0, 0.6):
        ref_v, ref_runs = pass_speed(reference_run, lmu)
        sra_v, sra_runs = pass_speed(sra_run, lmu)
        v = ref_v if ref_v is not None else SPEEDS_KMH[0]
        ref, own = ref_runs[v], sra_run(v, lmu) if v not in sra_runs else sra_runs[v]
        rows.append((lmu, ref_v, sra_v, v, ref, own))
    print("| LMUX = LMUY | pass speed CommonRoad MB [km/h] | pass speed sra [km/h] | at [km/h] | "
          "a_y peak MB / sra [m/s2] | path deviation peak MB / sra [m] |")
    print("|---|---|---|---|---|---|")
    for lmu, ref_v, sra_v, v, ref, own in rows:
        print(f"| {lmu:g} | {ref_v} | {sra_v} | {v} | {ref['ay_peak']:.2f} / {own['ay_peak']:.2f} "
              f"({100 * (own['ay_peak'] / ref['ay_peak'] - 1):+.1f} %) | {ref['dev_peak']:.3f} / {own['dev_peak']:.3f} "
              f"({100 * (own['dev_peak'] / ref['dev_peak'] - 1):+.1f} %) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
