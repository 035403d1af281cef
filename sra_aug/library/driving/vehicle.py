"""Planar two-track vehicle: body in x, y, yaw with four spinning wheels on Magic Formula tyres.

States: position ``x``, ``y`` and ``yaw`` in the ground frame; body-frame velocities ``vx``, ``vy``
and ``yaw_rate`` at the centre of gravity; four wheel speeds ``w_<wheel>``; the travelled distance
``s``; and the two accelerations ``ax_load``, ``ay_load`` that set the load transfer.

Body (ISO 8855 axes: x forward, y left, z up)::

    m*(der(vx) - yaw_rate*vy) = sum Fx_i - F_drag,     F_drag = rho/2*Cw*A*vx*|vx|
    m*(der(vy) + yaw_rate*vx) = sum Fy_i
    Iz*der(yaw_rate)          = sum (x_i*Fy_i - y_i*Fx_i)

Wheels sit at (a, +-track/2) and (-b, +-track/2); the front wheels are steered by the road-wheel
angle ``delta = steer / i_steer`` (same angle left and right: no Ackermann geometry). Each wheel's
inertia is part of this component: ``J_wheel*der(w) = hub.tau - R_wheel*Fx_tyre``, and its hub is a
rotational flange (``hub.phi`` turns with ``w``), so drive and brake torques from the rotational
library connect there and act on the wheel directly.

Normal loads are quasi-static load transfer from the CG height ``h_cg``, driven by the body
accelerations passed through a first-order lag ``T_load`` (standing in for pitch and roll of the
suspension). The lag also keeps the loads from depending algebraically on the tyre forces they
produce, which would make a nonlinear algebraic loop of every tyre.
"""

from __future__ import annotations

from types import SimpleNamespace

from sra_aug import expr as ex
from sra_aug.library.driving import ops, presets, tyre
from sra_aug.library.types import Parameter, Port, Variable, define, register

GRAVITY = 9.80665
WHEELS = ("fl", "fr", "rl", "rr")
#: Speed below which the travelled-distance rate is regularised (keeps its Jacobian finite at rest).
_V_DISTANCE = 1e-3


def wheel_positions(p) -> dict[str, tuple]:
    """Contact-point coordinates (x, y) of each wheel in the body frame."""
    half = 0.5 * p.track
    return {"fl": (p.a, half), "fr": (p.a, -half), "rl": (-p.b, half), "rr": (-p.b, -half)}


def normal_loads(p, ax, ay) -> dict[str, object]:
    """Quasi-static wheel loads [N] at body accelerations ax, ay (never negative: a wheel lifts)."""
    wheelbase = p.a + p.b
    long = p.m * ax * p.h_cg / wheelbase
    front = 0.5 * (p.m * GRAVITY * p.b / wheelbase - long)
    rear = 0.5 * (p.m * GRAVITY * p.a / wheelbase + long)
    lat_front = p.m * ay * p.h_cg * p.b / (wheelbase * p.track)
    lat_rear = p.m * ay * p.h_cg * p.a / (wheelbase * p.track)
    loads = {"fl": front - lat_front, "fr": front + lat_front, "rl": rear - lat_rear, "rr": rear + lat_rear}
    return {k: ops.maximum(v, 0.0) for k, v in loads.items()}


def two_track(p, road: tyre.Road, q, steer, hub_tau) -> SimpleNamespace:
    """The vehicle's laws: state rates and signal outputs.

    ``p`` has the parameters as attributes, ``q`` the states (x, y, yaw, vx, vy, yaw_rate,
    w_<wheel>, ax_load, ay_load); ``steer`` is the steering-wheel angle and ``hub_tau`` maps each
    wheel to the torque applied at its hub. Works on numbers and on symbolic expressions.
    """
    delta = steer / p.i_steer
    cd, sd = ops.cos(delta), ops.sin(delta)
    fz = normal_loads(p, q.ax_load, q.ay_load)
    fx_sum, fy_sum, mz_sum = 0.0, 0.0, 0.0
    out = SimpleNamespace(kappa={}, alpha={}, dw={})
    for wheel, (xi, yi) in wheel_positions(p).items():
        vxi = q.vx - q.yaw_rate * yi
        vyi = q.vy + q.yaw_rate * xi
        c, s = (cd, sd) if wheel[0] == "f" else (1.0, 0.0)
        vxw = vxi * c + vyi * s
        vyw = -vxi * s + vyi * c
        kappa, alpha = tyre.slips(vxw, vyw, q.w[wheel], p.R_wheel, p.v_eps)
        peak = tyre.peak_force(fz[wheel], road, p.mu, p.p_Dz, p.Fz_nom)
        fxw, fyw = tyre.combined_forces(kappa, alpha, peak, road)
        out.dw[wheel] = (hub_tau[wheel] - p.R_wheel * fxw) / p.J_wheel
        fxw = fxw - p.f_roll * fz[wheel] * ops.tanh(vxw / p.v_eps)
        fxb = fxw * c - fyw * s
        fyb = fxw * s + fyw * c
        fx_sum, fy_sum = fx_sum + fxb, fy_sum + fyb
        mz_sum = mz_sum + xi * fyb - yi * fxb
        out.kappa[wheel], out.alpha[wheel] = kappa, alpha
    drag = 0.5 * p.rho_air * p.Cw * p.A_front * q.vx * ops.absolute(q.vx)
    ax = (fx_sum - drag) / p.m
    ay = fy_sum / p.m
    cy, sy = ops.cos(q.yaw), ops.sin(q.yaw)
    speed2 = q.vx * q.vx + q.vy * q.vy
    out.dx = q.vx * cy - q.vy * sy
    out.dy = q.vx * sy + q.vy * cy
    out.dyaw = q.yaw_rate
    out.dvx = ax + q.yaw_rate * q.vy
    out.dvy = ay - q.yaw_rate * q.vx
    out.dyaw_rate = mz_sum / p.Iz
    out.ds = ops.sqrt(speed2 + _V_DISTANCE**2) - _V_DISTANCE
    out.dax_load = (ax - q.ax_load) / p.T_load
    out.day_load = (ay - q.ay_load) / p.T_load
    out.ax, out.ay, out.delta = ax, ay, delta
    out.speed = ops.sqrt(speed2 + _V_DISTANCE**2) - _V_DISTANCE
    out.curvature = ay / (speed2 + p.v_eps * p.v_eps)
    return out


def _signal_out(name: str, doc: str) -> Port:
    return Port(name, "signal", doc, causality="output")


_STATE_PORTS = (
    ("x", "x position of the centre of gravity in the ground frame [m]"),
    ("y", "y position of the centre of gravity in the ground frame [m]"),
    ("yaw", "yaw angle [rad]"),
    ("vx", "longitudinal velocity in the body frame [m/s]"),
    ("vy", "lateral velocity in the body frame [m/s]"),
    ("yaw_rate", "yaw rate [rad/s]"),
    ("s", "travelled distance [m]"),
)
_OUTPUT_PORTS = (
    ("v", "speed over ground [m/s]"),
    ("a_x", "longitudinal acceleration in the body frame [m/s2]"),
    ("a_y", "lateral acceleration in the body frame [m/s2]"),
    ("curvature", "path curvature a_y / v^2 [1/m]"),
    ("delta", "road-wheel steering angle of the front wheels [rad]"),
) + tuple((f"kappa_{w}", f"longitudinal slip of wheel {w}") for w in WHEELS) + tuple(
    (f"alpha_{w}", f"slip angle of wheel {w} [rad]") for w in WHEELS
)


def _equations(s) -> list:
    road = tyre.ROADS[s.param("road")]
    q = SimpleNamespace(
        vx=s.vx, vy=s.vy, yaw=s.yaw, yaw_rate=s.yaw_rate, ax_load=s.ax_load, ay_load=s.ay_load,
        w={w: s[f"w_{w}"] for w in WHEELS},
    )
    out = two_track(s, road, q, s.steer, {w: s[f"hub_{w}.tau"] for w in WHEELS})
    eqs = [
        ex.der(s.x) - out.dx, ex.der(s.y) - out.dy, ex.der(s.yaw) - out.dyaw,
        ex.der(s.vx) - out.dvx, ex.der(s.vy) - out.dvy, ex.der(s.yaw_rate) - out.dyaw_rate,
        ex.der(s.s) - out.ds, ex.der(s.ax_load) - out.dax_load, ex.der(s.ay_load) - out.day_load,
        s.v - out.speed, s.a_x - out.ax, s.a_y - out.ay, s.curvature - out.curvature, s.delta - out.delta,
    ]
    for w in WHEELS:
        eqs += [
            ex.der(s[f"w_{w}"]) - out.dw[w],
            ex.der(s[f"hub_{w}.phi"]) - s[f"w_{w}"],
            s[f"kappa_{w}"] - out.kappa[w],
            s[f"alpha_{w}"] - out.alpha[w],
        ]
    return eqs


def _parameters(v: dict[str, float]) -> tuple[Parameter, ...]:
    """The vehicle's parameters with the preset's values as defaults.

    Only the tyre-road friction factor ``mu`` (worn tread, wrong tyre pressure) and the mass
    (payload) are faultable: the other figures describe the design, not something that fails.
    """
    def P(name, unit, default, doc, faultable=False, **bounds):
        return Parameter(name, unit, default, doc, faultable=faultable, **bounds)

    pos = {"min": 0.0, "min_inclusive": False}
    return (
        P("m", "kg", v["m"], "vehicle mass", faultable=True, **pos),
        P("Iz", "kg.m2", v["Iz"], "yaw moment of inertia", **pos),
        P("a", "m", v["a"], "distance from the centre of gravity to the front axle", **pos),
        P("b", "m", v["b"], "distance from the centre of gravity to the rear axle", **pos),
        P("track", "m", v["track"], "track width (front and rear)", **pos),
        P("h_cg", "m", v["h_cg"], "height of the centre of gravity", min=0.0),
        P("J_wheel", "kg.m2", v["J_wheel"], "spin inertia of one wheel", **pos),
        P("R_wheel", "m", v["R_wheel"], "rolling radius", **pos),
        P("width", "m", v["width"], "body width (for the track and the cone check)", **pos),
        P("length", "m", v["length"], "body length", **pos),
        P("Cw", "", v["Cw"], "air drag coefficient", min=0.0),
        P("A_front", "m2", v["A_front"], "frontal area", min=0.0),
        P("rho_air", "kg/m3", v["rho_air"], "air density", min=0.0),
        P("i_steer", "", v["i_steer"], "steering ratio: steering-wheel angle / road-wheel angle", **pos),
        P("f_roll", "", v["f_roll"], "rolling resistance coefficient", min=0.0),
        P("mu", "", 1.0, "tyre-road friction factor on the road's peak friction (worn tread, tyre pressure)",
          faultable=True, min=0.0),
        P("p_Dz", "", -0.1, "load sensitivity of the tyre friction (MF pDx2, pDy2)", max=0.0),
        P("Fz_nom", "N", 4000.0, "nominal tyre load of the load sensitivity", **pos),
        P("v_eps", "m/s", 0.5, "low-speed regularisation speed of the slips", **pos),
        P("T_load", "s", 0.05, "time constant of the load transfer (pitch and roll response)", **pos),
        P("road", "", "dry", "road surface: Magic Formula set", kind="choice", choices=tuple(tyre.ROADS)),
    )


TwoTrackVehicle = define(
    "driving.TwoTrackVehicle",
    "Planar two-track vehicle with Magic Formula tyres, load transfer, air drag and wheel hubs.",
    ports=(
        Port("steer", "signal", "steering-wheel angle [rad]", causality="input", default=0.0),
        *(Port(f"hub_{w}", "rotational", f"hub flange of wheel {w} (drive and brake torques)") for w in WHEELS),
        *(_signal_out(n, d) for n, d in _STATE_PORTS + _OUTPUT_PORTS),
    ),
    parameters=_parameters(presets.COMPACT_CAR.values),
    variables=(
        *(Variable(f"w_{w}", "rad/s", f"spin speed of wheel {w}") for w in WHEELS),
        Variable("ax_load", "m/s2", "lagged longitudinal acceleration for the load transfer"),
        Variable("ay_load", "m/s2", "lagged lateral acceleration for the load transfer"),
    ),
    equations=_equations,
    abstract=True,
)


def _vehicle(preset: presets.Preset):
    return register(define(
        preset.type_name,
        f"Two-track vehicle, {preset.label}. Source: {preset.source}.",
        extends=(TwoTrackVehicle,),
        parameters=_parameters(preset.values),
    ))


CompactCar, StationWagon, SUV = (_vehicle(p) for p in presets.PRESETS)
