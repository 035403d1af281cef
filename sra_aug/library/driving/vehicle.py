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
from sra_aug.library.driving import ops, presets, suspension, tir, tyre, tyre_faults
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


#: The MF 5.2 scaling factors each wheel's tyre exposes as run-time parameters (``tyre_fl.LMUY``);
#: the others are the ``.tir`` file's own. Kept to the peak friction: every run-time parameter a
#: state derivative depends on counts towards the compiler's limit for an analytic Jacobian.
WHEEL_SCALING = ("LMUX", "LMUY")


def wheel_scaling(p, cfg, wheel) -> tir.Scaling:
    """A wheel's MF 5.2 scaling: the file's own x the road set x the run-time factors x its faults.

    ``mu`` and the vehicle's ``LMUX``/``LMUY`` multiply the peak friction of all four tyres; each
    tyre's own factors (``tyre_<wheel>.LMUX`` ...) and its faults (``tyre_<wheel>.pressure_loss``,
    ``tyre_<wheel>.tread_wear``, :mod:`.tyre_faults`) act on it alone.
    """
    own = {k: getattr(p, f"tyre_{wheel}.{k}") for k in WHEEL_SCALING}
    own["LMUX"] = own["LMUX"] * p.mu * p.LMUX
    own["LMUY"] = own["LMUY"] * p.mu * p.LMUY
    return (cfg.tyre.scaling.times(tyre.ROAD_SCALING[cfg.road]).times(tir.Scaling(**own))
            .times(tyre_faults.pressure_loss(getattr(p, f"tyre_{wheel}.pressure_loss")))
            .times(tyre_faults.tread_wear(getattr(p, f"tyre_{wheel}.tread_wear"), cfg.road)))


def tyre_forces(p, cfg, wheel, kappa, alpha, fz, roll=0.0):
    """(Fx, Fy) [N] of one wheel's MF 5.2 tyre; a tyre measured for the other side is mirrored.

    The camber follows the body roll: ``gamma = camber_<axle>*roll`` (both in the sense of a
    rotation about the x axis, so a positive camber leans the wheel's top to the right).
    """
    mirror = (wheel[1] == "r") == (cfg.tyre.side.upper() == "LEFT")
    gamma = (p.camber_f if wheel[0] == "f" else p.camber_r) * roll
    return tyre.forces(cfg.tyre, wheel_scaling(p, cfg, wheel), fz, kappa, alpha, gamma, mirror=mirror)


def rolling_radius(p, cfg, wheel, fz):
    """Rolling radius [m]: ``R_wheel`` less what the tyre's pressure loss and tread wear take off."""
    return p.R_wheel + tyre_faults.rolling_radius_change(
        cfg.tyre, fz, getattr(p, f"tyre_{wheel}.pressure_loss"), getattr(p, f"tyre_{wheel}.tread_wear"))


def _same(name, value):
    return value


def two_track(p, cfg, q, wheel_angles, hub_tau, mount_tau=0.0, named=_same) -> SimpleNamespace:
    """The vehicle's laws: state rates and signal outputs.

    ``p`` has the parameters as attributes, ``cfg`` the structural choices (:func:`config`: the
    suspensions, engine, road and the tyre model), ``q`` the states (x, y, yaw, vx, vy, yaw_rate,
    z, vz, roll, roll_rate, pitch, pitch_rate, w_<wheel>); ``wheel_angles`` maps fl, fr to road-wheel angles,
    ``hub_tau`` each wheel to the torque at its hub and ``mount_tau`` is the powertrain mount's
    torque on the body. ``named(name, value)`` may stand a variable in for a per-wheel quantity
    (``Fz_fl``, ``kappa_fl``, ``alpha_fl``, ``Fx_fl``, ``Fy_fl``): the component does, so that its
    equations share them instead of repeating the tyre's formulas. Works on numbers and on
    symbolic expressions.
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
        alpha = named(f"alpha_{wheel}", -ops.atan(vyw / v_ref))
        fz = named(f"Fz_{wheel}", susp.fz[wheel])
        radius = rolling_radius(p, cfg, wheel, fz)
        kappa = named(f"kappa_{wheel}", (q.w[wheel] * radius - vxw) / v_ref)
        fxw, fyw = tyre_forces(p, cfg, wheel, kappa, alpha, fz, q.roll)
        fxw, fyw = named(f"Fx_{wheel}", fxw), named(f"Fy_{wheel}", fyw)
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
    # the curvature of the heading, yaw_rate/v: the same as a_y/v^2 when cornering steadily, and
    # from states alone (a_y depends on every tyre parameter; a driver reading it would push its
    # own derivatives past the compiler's limit for an analytic Jacobian)
    out.curvature = q.yaw_rate * out.speed / (speed2 + p.v_eps * p.v_eps)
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
    ("curvature", "curvature of the heading yaw_rate*v/(v^2 + v_eps^2) [1/m]"),
    ("delta", "mean road-wheel steering angle of the front wheels [rad]"),
) + tuple((f"kappa_{w}", f"longitudinal slip of wheel {w}") for w in WHEELS) + tuple(
    (f"alpha_{w}", f"slip angle of wheel {w} [rad]") for w in WHEELS
) + tuple((f"Fz_{w}", f"normal load of wheel {w} [N]") for w in WHEELS)


CHOICES = ("susp_front", "susp_rear", "engine", "steering", "road", "tyre")


def config(choices: dict) -> SimpleNamespace:
    """The structural choices of a vehicle, with its tyre file read (``tyre``: a bundled name)."""
    cfg = SimpleNamespace(**choices)
    cfg.tyre = tir.bundled(choices["tyre"])
    return cfg


def _equations(s) -> list:
    cfg = config({k: s.param(k) for k in CHOICES})
    q = SimpleNamespace(**{k: s[k] for k in STATES}, w={w: s[f"w_{w}"] for w in WHEELS})
    angles = road_wheel_angles(s, cfg, s.steer, {"fl": s.angle_fl, "fr": s.angle_fr},
                               lambda x: s.table("steer_table", x))
    shared = []

    def named(name, value):
        shared.append(s[name] - value)
        return s[name]

    out = two_track(s, cfg, q, angles, {w: s[f"hub_{w}.tau"] for w in WHEELS}, s["mount.tau"], named)
    eqs = shared + [ex.der(s[k]) - getattr(out, f"d{k}") for k in STATES]
    eqs += [s.v - out.speed, s.a_x - out.ax, s.a_y - out.ay, s.curvature - out.curvature, s.delta - out.delta,
            s["mount.phi"] - (s.roll if cfg.engine == "longitudinal" else s.pitch)]
    for w in WHEELS:
        eqs += [
            ex.der(s[f"w_{w}"]) - out.dw[w],
            ex.der(s[f"hub_{w}.phi"]) - s[f"w_{w}"],
        ]
    return eqs


def _parameters(v: dict[str, float], tyre_name: str) -> tuple[Parameter, ...]:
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
    loads = [
        P("m_load", "kg", 0.0, "load mass (payload)", faultable=True, min=0.0),
        P("x_load", "m", 0.0, "load mass: position ahead of the empty car's centre of gravity"),
        P("y_load", "m", 0.0, "load mass: position left of the empty car's centre of gravity"),
        P("h_load", "m", v["h_cg"], "load mass: height above the ground", min=0.0),
    ]
    tyres = []
    meaning = {"LMUX": "longitudinal peak friction", "LMUY": "lateral peak friction"}
    for w in WHEELS:
        tyres += [P(f"tyre_{w}.{k}", "", 1.0, f"tyre {w}: MF scaling of the {meaning[k]}", min=0.0)
                  for k in WHEEL_SCALING]
        tyres += [
            P(f"tyre_{w}.pressure_loss", "", 0.0, f"tyre {w}: lost share of the inflation pressure (fault, <= 0.5)",
              faultable=True, min=0.0, max=0.5),
            P(f"tyre_{w}.tread_wear", "", 0.0, f"tyre {w}: worn share of the usable tread (fault; 1: at 1.6 mm)",
              faultable=True, min=0.0, max=1.0),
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
        P("camber_f", "", v["camber_f"], "camber of the front wheels per unit body roll (0: they stay upright)"),
        P("camber_r", "", v["camber_r"], "camber of the rear wheels per unit body roll (0: they stay upright)"),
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
        P("v_eps", "m/s", 0.5, "low-speed regularisation speed of the slips", **pos),
        P("road", "", "dry", "road surface: a set of MF scaling factors on the tyre", kind="choice",
          choices=tuple(tyre.ROAD_SCALING)),
        P("tyre", "", tyre_name, "the tyre's property file (.tir, bundled)", kind="choice", choices=tir.bundled_names()),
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
    parameters=_parameters(presets.COMPACT_CAR.values, presets.TYRES[presets.COMPACT_CAR.type_name]),
    variables=(
        *(Variable(f"w_{w}", "rad/s", f"spin speed of wheel {w}") for w in WHEELS),
        *(Variable(n, u, d) for n, u, d in _BODY_VARIABLES),
        *(Variable(f"F{k}_{w}", "N", f"{k} tyre force of wheel {w} in the wheel frame") for w in WHEELS for k in "xy"),
    ),
    equations=_equations,
    abstract=True,
)


def _vehicle(preset: presets.Preset):
    return register(define(
        preset.type_name,
        f"Two-track vehicle, {preset.label}. Source: {preset.source}.",
        extends=(TwoTrackVehicle,),
        parameters=_parameters(preset.values, presets.TYRES[preset.type_name]),
    ))


CompactCar, StationWagon, SUV = (_vehicle(p) for p in presets.PRESETS)
