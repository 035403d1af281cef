"""Two-track vehicle: a sprung body in x, y, yaw, heave, roll and pitch on four spinning wheels.

States: position ``x``, ``y`` and ``yaw`` in the ground frame; body-frame velocities ``vx``, ``vy``
and ``yaw_rate`` at the centre of gravity; heave ``z``/``vz``, roll ``roll``/``roll_rate`` and
pitch ``pitch``/``pitch_rate`` of the body on its suspension (:mod:`.suspension`); four wheel speeds
``w_<wheel>``; the travelled distance ``s``.

Planar body (ISO 8855 axes: x forward, y left, z up), with ``m`` and the inertias including the
load masses::

    m*(der(vx) - yaw_rate*vy) = sum Fx_i - F_drag,     F_drag = rho/2*Cw*A*vx*|vx|
    m*(der(vy) + yaw_rate*vx) = sum Fy_i
    Iz*der(yaw_rate)          = sum (x_i*Fy_i - y_i*Fx_i)

Heave, roll and pitch of the body (inertias about the centre of gravity at height ``h``; the
tyre forces act at the ground, ``h`` below it; roll and pitch axes on the ground)::

    m*der(vz)             = sum F_susp - m*g
    Ix*der(roll_rate)     = M_susp,x + m*h*a_y + m*g*h*roll + M_mount,x
    Iy*der(pitch_rate)    = M_susp,y - m*h*a_x + m*g*h*pitch + M_mount,y

so the load transfer of braking and cornering passes through the springs, dampers and anti-roll
bars, with their dynamics, and the wheel loads follow from the suspension state (not from the tyre
forces of the same instant: no algebraic loop over the tyres). ``mount`` is a rotational flange
for the powertrain's housing: its torque reacts on the body in roll (``engine: longitudinal``) or
pitch (``engine: transverse``).

Steering (``steering``): ``ratio`` turns both front wheels by ``steer/i_steer``; ``table`` by the
road-wheel angle of the table ``steer_table`` over the steering-wheel angle (a non-linear rack);
``wheels`` takes the two front road-wheel angles directly from the inputs ``angle_fl``,
``angle_fr``. Each wheel's inertia is part of this component: ``J_wheel*der(w) = hub.tau -
R_wheel*Fx_tyre``, and its hub is a rotational flange (``hub.phi`` turns with ``w``), so drive and
brake torques from the rotational library act on the wheel directly.
"""

from __future__ import annotations

from types import SimpleNamespace

from sra_aug import expr as ex
from sra_aug.library.driving import ops, presets, suspension, tyre
from sra_aug.library.types import Parameter, Port, Variable, define, register

GRAVITY = suspension.GRAVITY
WHEELS = suspension.WHEELS
#: Speed below which the travelled-distance rate is regularised (keeps its Jacobian finite at rest).
_V_DISTANCE = 1e-3
STEERING = ("ratio", "table", "wheels")
ENGINES = ("transverse", "longitudinal")


def road_wheel_angles(p, cfg, steer, angles=None, table=None) -> dict[str, object]:
    """Front road-wheel angles [rad] by the steering choice (rear wheels are not steered)."""
    if cfg.steering == "ratio":
        delta = steer / p.i_steer
        return {"fl": delta, "fr": delta}
    if cfg.steering == "table":
        delta = table(steer)
        return {"fl": delta, "fr": delta}
    if cfg.steering == "wheels":
        return dict(angles)
    raise ValueError(f"unknown steering {cfg.steering!r} (known: {', '.join(STEERING)})")


def tyre_forces(p, road, wheel, kappa, alpha, fz):
    """(Fx, Fy, rolling radius) of one wheel's tyre."""
    scale_x = p.mu * p.LMUX * getattr(p, f"tyre_{wheel}.LMUX")
    scale_y = p.mu * p.LMUY * getattr(p, f"tyre_{wheel}.LMUY")
    peak = tyre.peak_force(fz, road, 1.0, p.p_Dz, p.Fz_nom)
    fx0 = tyre.magic_formula(kappa, road.B / scale_x, road.C, scale_x * peak, road.E)
    fy0 = tyre.magic_formula(alpha, road.B / scale_y, road.C, scale_y * peak, road.E)
    g_xa = 1.0 / ops.sqrt(1.0 + (tyre.B_XA * alpha) ** 2)
    g_yk = 1.0 / ops.sqrt(1.0 + (tyre.B_YK * kappa) ** 2)
    return fx0 * g_xa, fy0 * g_yk, p.R_wheel


def two_track(p, cfg, q, wheel_angles, hub_tau, mount_tau=0.0, road=None) -> SimpleNamespace:
    """The vehicle's laws: state rates and signal outputs.

    ``p`` has the parameters as attributes, ``cfg`` the structural choices (``susp_front``,
    ``susp_rear``, ``engine``), ``q`` the states (x, y, yaw, vx, vy, yaw_rate, z, vz, roll,
    roll_rate, pitch, pitch_rate, w_<wheel>); ``wheel_angles`` maps fl, fr to road-wheel angles,
    ``hub_tau`` each wheel to the torque at its hub and ``mount_tau`` is the powertrain mount's
    torque on the body. Works on numbers and on symbolic expressions.
    """
    g = suspension.mass_geometry(p)
    axles = suspension.axle_geometry(p, g, {"f": cfg.susp_front, "r": cfg.susp_rear})
    susp = suspension.suspension_forces(p, g, axles, q)
    fx_sum, fy_sum, mz_sum = 0.0, 0.0, 0.0
    out = SimpleNamespace(kappa={}, alpha={}, dw={}, fz=susp.fz)
    for wheel, (xi, yi) in suspension.wheel_positions(axles).items():
        vxi = q.vx - q.yaw_rate * yi
        vyi = q.vy + q.yaw_rate * xi
        if wheel in wheel_angles:
            c, s = ops.cos(wheel_angles[wheel]), ops.sin(wheel_angles[wheel])
            vxw = vxi * c + vyi * s
            vyw = -vxi * s + vyi * c
        else:
            c, s, vxw, vyw = 1.0, 0.0, vxi, vyi
        v_ref = ops.sqrt(vxw * vxw + p.v_eps * p.v_eps)
        alpha = -ops.atan(vyw / v_ref)
        fz = susp.fz[wheel]
        radius = p.R_wheel
        kappa = (q.w[wheel] * radius - vxw) / v_ref
        fxw, fyw, radius = tyre_forces(p, road, wheel, kappa, alpha, fz)
        out.dw[wheel] = (hub_tau[wheel] - radius * fxw) / p.J_wheel
        fxw = fxw - p.f_roll * fz * ops.tanh(vxw / p.v_eps)
        fxb = fxw * c - fyw * s
        fyb = fxw * s + fyw * c
        fx_sum, fy_sum = fx_sum + fxb, fy_sum + fyb
        mz_sum = mz_sum + xi * fyb - yi * fxb
        out.kappa[wheel], out.alpha[wheel] = kappa, alpha
    drag = 0.5 * p.rho_air * p.Cw * p.A_front * q.vx * ops.absolute(q.vx)
    ax = (fx_sum - drag) / g.m
    ay = fy_sum / g.m
    cy, sy = ops.cos(q.yaw), ops.sin(q.yaw)
    speed2 = q.vx * q.vx + q.vy * q.vy
    mount_roll, mount_pitch = (mount_tau, 0.0) if cfg.engine == "longitudinal" else (0.0, mount_tau)
    gh = g.m * g.h
    out.dx = q.vx * cy - q.vy * sy
    out.dy = q.vx * sy + q.vy * cy
    out.dyaw = q.yaw_rate
    out.dvx = ax + q.yaw_rate * q.vy
    out.dvy = ay - q.yaw_rate * q.vx
    out.dyaw_rate = mz_sum / g.Iz
    out.dz, out.droll, out.dpitch = q.vz, q.roll_rate, q.pitch_rate
    out.dvz = susp.heave / g.m - GRAVITY
    out.droll_rate = (susp.roll + gh * (ay + GRAVITY * q.roll) + mount_roll) / g.Ix
    out.dpitch_rate = (susp.pitch - gh * (ax - GRAVITY * q.pitch) + mount_pitch) / g.Iy
    out.ds = ops.sqrt(speed2 + _V_DISTANCE**2) - _V_DISTANCE
    out.ax, out.ay = ax, ay
    out.delta = 0.5 * (wheel_angles["fl"] + wheel_angles["fr"])
    out.speed = out.ds
    out.curvature = ay / (speed2 + p.v_eps * p.v_eps)
    out.geometry = g
    return out


def _signal_out(name: str, doc: str) -> Port:
    return Port(name, "signal", doc, causality="output")


STATES = ("x", "y", "yaw", "vx", "vy", "yaw_rate", "z", "vz", "roll", "roll_rate", "pitch", "pitch_rate", "s")
_STATE_PORTS = (
    ("x", "x position of the centre of gravity in the ground frame [m]"),
    ("y", "y position of the centre of gravity in the ground frame [m]"),
    ("yaw", "yaw angle [rad]"),
    ("vx", "longitudinal velocity in the body frame [m/s]"),
    ("vy", "lateral velocity in the body frame [m/s]"),
    ("yaw_rate", "yaw rate [rad/s]"),
    ("z", "heave of the body above its static position [m]"),
    ("roll", "roll angle of the body [rad] (positive: left side up)"),
    ("pitch", "pitch angle of the body [rad] (positive: nose down)"),
    ("s", "travelled distance [m]"),
)
_BODY_VARIABLES = (
    ("vz", "m/s", "heave velocity"),
    ("roll_rate", "rad/s", "roll rate"),
    ("pitch_rate", "rad/s", "pitch rate"),
)
_OUTPUT_PORTS = (
    ("v", "speed over ground [m/s]"),
    ("a_x", "longitudinal acceleration in the body frame [m/s2]"),
    ("a_y", "lateral acceleration in the body frame [m/s2]"),
    ("curvature", "path curvature a_y / v^2 [1/m]"),
    ("delta", "mean road-wheel steering angle of the front wheels [rad]"),
) + tuple((f"kappa_{w}", f"longitudinal slip of wheel {w}") for w in WHEELS) + tuple(
    (f"alpha_{w}", f"slip angle of wheel {w} [rad]") for w in WHEELS
) + tuple((f"Fz_{w}", f"normal load of wheel {w} [N]") for w in WHEELS)


def config(s) -> SimpleNamespace:
    """The structural choices of a vehicle instance."""
    return SimpleNamespace(**{k: s.param(k) for k in ("susp_front", "susp_rear", "engine", "steering", "road")})


def _equations(s) -> list:
    cfg = config(s)
    road = tyre.ROADS[cfg.road]
    q = SimpleNamespace(**{k: s[k] for k in STATES}, w={w: s[f"w_{w}"] for w in WHEELS})
    angles = road_wheel_angles(s, cfg, s.steer, {"fl": s.angle_fl, "fr": s.angle_fr},
                               lambda x: s.table("steer_table", x))
    out = two_track(s, cfg, q, angles, {w: s[f"hub_{w}.tau"] for w in WHEELS}, s["mount.tau"], road)
    eqs = [ex.der(s[k]) - getattr(out, f"d{k}") for k in STATES]
    eqs += [s.v - out.speed, s.a_x - out.ax, s.a_y - out.ay, s.curvature - out.curvature, s.delta - out.delta,
            s["mount.phi"] - (s.roll if cfg.engine == "longitudinal" else s.pitch)]
    for w in WHEELS:
        eqs += [
            ex.der(s[f"w_{w}"]) - out.dw[w],
            ex.der(s[f"hub_{w}.phi"]) - s[f"w_{w}"],
            s[f"kappa_{w}"] - out.kappa[w],
            s[f"alpha_{w}"] - out.alpha[w],
            s[f"Fz_{w}"] - out.fz[w],
        ]
    return eqs


def _parameters(v: dict[str, float]) -> tuple[Parameter, ...]:
    """The vehicle's parameters with the preset's values as defaults.

    Faultable: the mass and the load masses (payload), the tyre-road friction factor ``mu``, the
    springs and dampers of each corner (a broken spring, a worn damper) and the anti-roll bars;
    the other figures describe the design, not something that fails.
    """
    def P(name, unit, default, doc, faultable=False, **bounds):
        return Parameter(name, unit, default, doc, faultable=faultable, **bounds)

    pos = {"min": 0.0, "min_inclusive": False}
    corners = []
    for w in WHEELS:
        axle = "front" if w[0] == "f" else "rear"
        corners += [
            P(f"k_{w}", "N/m", v[f"k_{w[0]}"], f"suspension spring rate at wheel {w} ({axle})", faultable=True, min=0.0),
            P(f"c_{w}", "N.s/m", v[f"c_{w[0]}"], f"suspension damping rate at wheel {w} ({axle})", faultable=True,
              min=0.0),
        ]
    loads = []
    for k in suspension.LOAD_SLOTS:
        loads += [
            P(f"m_load{k}", "kg", 0.0, f"load mass {k}", faultable=True, min=0.0),
            P(f"x_load{k}", "m", 0.0, f"load mass {k}: position ahead of the empty car's centre of gravity"),
            P(f"y_load{k}", "m", 0.0, f"load mass {k}: position left of the empty car's centre of gravity"),
            P(f"h_load{k}", "m", v["h_cg"], f"load mass {k}: height above the ground", min=0.0),
        ]
    tyres = []
    for w in WHEELS:
        tyres += [
            P(f"tyre_{w}.LMUX", "", 1.0, f"tyre {w}: scaling of the longitudinal peak friction", min=0.0),
            P(f"tyre_{w}.LMUY", "", 1.0, f"tyre {w}: scaling of the lateral peak friction", min=0.0),
        ]
    return (
        P("m", "kg", v["m"], "mass of the empty vehicle", faultable=True, **pos),
        P("Iz", "kg.m2", v["Iz"], "yaw moment of inertia about the centre of gravity", **pos),
        P("Ix", "kg.m2", v["Ix"], "roll moment of inertia about the centre of gravity", **pos),
        P("Iy", "kg.m2", v["Iy"], "pitch moment of inertia about the centre of gravity", **pos),
        P("a", "m", v["a"], "distance from the centre of gravity to the front axle", **pos),
        P("b", "m", v["b"], "distance from the centre of gravity to the rear axle", **pos),
        P("track_f", "m", v["track_f"], "front track width", **pos),
        P("track_r", "m", v["track_r"], "rear track width", **pos),
        P("spring_track_f", "m", v["track_f"], "lateral spacing of the front springs (rigid axle)", **pos),
        P("spring_track_r", "m", v["track_r"], "lateral spacing of the rear springs (rigid axle)", **pos),
        P("h_cg", "m", v["h_cg"], "height of the centre of gravity", min=0.0),
        *corners,
        P("k_arb_f", "N.m/rad", v["k_arb_f"], "roll stiffness of the front anti-roll bar", faultable=True),
        P("k_arb_r", "N.m/rad", v["k_arb_r"], "roll stiffness of the rear anti-roll bar", faultable=True),
        *loads,
        P("J_wheel", "kg.m2", v["J_wheel"], "spin inertia of one wheel", **pos),
        P("R_wheel", "m", v["R_wheel"], "rolling radius", **pos),
        P("width", "m", v["width"], "body width (for the track and the cone check)", **pos),
        P("length", "m", v["length"], "body length", **pos),
        P("Cw", "", v["Cw"], "air drag coefficient", min=0.0),
        P("A_front", "m2", v["A_front"], "frontal area", min=0.0),
        P("rho_air", "kg/m3", v["rho_air"], "air density", min=0.0),
        P("i_steer", "", v["i_steer"], "steering ratio: steering-wheel angle / road-wheel angle (steering: ratio)",
          **pos),
        P("steer_table", "", ((-10.0, -10.0 / v["i_steer"]), (10.0, 10.0 / v["i_steer"])),
          "steering: table: rows (steering-wheel angle [rad], road-wheel angle [rad])", kind="table"),
        P("f_roll", "", v["f_roll"], "rolling resistance coefficient", min=0.0),
        P("mu", "", 1.0, "tyre-road friction factor on all four tyres' peak friction (worn tread, tyre pressure)",
          faultable=True, min=0.0),
        P("LMUX", "", 1.0, "scaling of the longitudinal peak friction of all four tyres (times each tyre's own)",
          min=0.0),
        P("LMUY", "", 1.0, "scaling of the lateral peak friction of all four tyres (times each tyre's own)", min=0.0),
        *tyres,
        P("p_Dz", "", -0.1, "load sensitivity of the tyre friction (MF pDx2, pDy2)", max=0.0),
        P("Fz_nom", "N", 4000.0, "nominal tyre load of the load sensitivity", **pos),
        P("v_eps", "m/s", 0.5, "low-speed regularisation speed of the slips", **pos),
        P("road", "", "dry", "road surface: Magic Formula set", kind="choice", choices=tuple(tyre.ROADS)),
        P("susp_front", "", "independent", "front suspension", kind="choice", choices=suspension.SUSPENSIONS),
        P("susp_rear", "", "independent", "rear suspension", kind="choice", choices=suspension.SUSPENSIONS),
        P("steering", "", "ratio", "steering: a ratio, a table, or the two front wheel angles as inputs",
          kind="choice", choices=STEERING),
        P("engine", "", "transverse", "engine mount: its torque reacts on the body in pitch (transverse) or "
          "roll (longitudinal)", kind="choice", choices=ENGINES),
    )


TwoTrackVehicle = define(
    "driving.TwoTrackVehicle",
    "Two-track vehicle with heave, roll and pitch on per-corner springs and dampers, anti-roll bars, load "
    "masses, Magic Formula tyres, air drag, wheel hubs and a powertrain mount.",
    ports=(
        Port("steer", "signal", "steering-wheel angle [rad]", causality="input", default=0.0),
        Port("angle_fl", "signal", "road-wheel angle of the front-left wheel (steering: wheels) [rad]",
             causality="input", default=0.0),
        Port("angle_fr", "signal", "road-wheel angle of the front-right wheel (steering: wheels) [rad]",
             causality="input", default=0.0),
        *(Port(f"hub_{w}", "rotational", f"hub flange of wheel {w} (drive and brake torques)") for w in WHEELS),
        Port("mount", "rotational", "powertrain mount: its torque reacts on the body (roll or pitch by engine)"),
        *(_signal_out(n, d) for n, d in _STATE_PORTS + _OUTPUT_PORTS),
    ),
    parameters=_parameters(presets.COMPACT_CAR.values),
    variables=(
        *(Variable(f"w_{w}", "rad/s", f"spin speed of wheel {w}") for w in WHEELS),
        *(Variable(n, u, d) for n, u, d in _BODY_VARIABLES),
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
