"""Driver models that follow a maneuver: Donges' two-level steering and a pure-pursuit alternative.

Both read the vehicle's position, yaw, speed, path curvature and travelled distance, and give
the steering-wheel angle ``steer``, the accelerator ``gas`` and the brake demand ``brake`` (both
in [0, 1]). The maneuver (track and speed profile) is part of the driver's parameters.

Steering (Donges 1978, two levels), as road-wheel angles ``delta`` and with
``G(v) = l + K_us*v^2`` the steady-state steering per unit curvature of a car with understeer
gradient ``K_us``:

- anticipatory (open loop): ``delta_ff = G(v) * kappa_path(x + v*T_preview)``, the curvature that
  lies ``T_preview`` seconds ahead;
- compensatory (closed loop): ``delta_fb = -K_y*e_y - K_psi*e_psi + K_kappa*G(v)*(kappa_path - kappa)``
  on lateral offset, heading error and curvature difference, delayed by the reaction time
  ``T_react`` (a first-order lag, which unlike a Pade approximant never steers the wrong way first);
- the arms and hands: ``der(steer) = rate_max * tanh((steer_cmd - steer) / (rate_max*T_steer))``,
  a lag of ``T_steer`` for small corrections whose rate saturates smoothly at ``rate_max``.

Pure pursuit: the path point at straight-line distance ``L_d`` from the aim point (rear axle,
centre of gravity or front axle), ``L_d = L_min + T_preview*v`` or ``max(L_min, T_preview*v)``;
the road-wheel angle ``G(v)*2*sin(angle to target)/L_d``, through the same arms-and-hands actuator
(so ``rate_max`` is the steering-rate limit and ``T_steer`` the actuator lag).

Speed (a P speed hold on the profile): ``a_cmd = a_profile(s) + K_v*(v_profile(s) - v)``; ``gas = clip(a_cmd/a_gas, 0, 1)``,
``brake = clip(-a_cmd/a_brake, 0, 1)``, with ``a_gas`` and ``a_brake`` the accelerations the driver
expects at full pedal.
"""

from __future__ import annotations

from types import SimpleNamespace

from sra_aug import expr as ex
from sra_aug.library.driving import maneuvers, ops
from sra_aug.library.driving.suspension import WHEELS
from sra_aug.library.types import Parameter, Port, StartLink, Variable, define, register

TRACK_CHOICES = (*maneuvers.LANE_TRACKS, "iso4138", "table")


def track_of(s):
    """The track selected by the structural parameter ``track``, sized by the instance's parameters."""
    kind = s.param("track")
    if kind == "iso4138":
        return maneuvers.iso4138(s.radius)
    if kind == "table":
        name = s.table("path", 0.0).args[0]  # the table's full symbol name
        return maneuvers.TableTrack(lambda x: s.table("path", x), lambda x: ex.table_slope(name, x))
    return maneuvers.lane_track(kind, s.width, s.offset, s.blend, s.param("ramp"))


def path_errors(track, x, y, yaw):
    """Lateral offset from the path (positive: left of it) and heading error (positive: pointing left)."""
    if isinstance(track, maneuvers.CircleTrack):
        e_y, sin_e, cos_e = track.errors(x, y, yaw)
        return e_y, ops.atan2(sin_e, cos_e)
    psi = track.heading(x)
    return (y - track.y(x)) * ops.cos(psi), yaw - psi


def path_curvature(track, x):
    if isinstance(track, maneuvers.CircleTrack):
        return 1.0 / track.radius
    return track.curvature(x)


def steering_gain(s, v):
    """Road-wheel angle per unit path curvature at speed v (single-track steady state)."""
    return s.wheelbase + s.K_us * v * v


def speed_control(s, speed, distance):
    """(gas, brake) in [0, 1] from the speed profile of the maneuver."""
    profile = maneuvers.SpeedProfile(s.v_entry, s.s_brake, s.decel, s.v_end)
    a_cmd = profile.acceleration(distance) + s.K_v * (profile.speed(distance) - speed)
    return ops.clip(a_cmd / s.a_gas, 0.0, 1.0), ops.clip(-a_cmd / s.a_brake, 0.0, 1.0)


def donges_command(s, track, q):
    """(steering-wheel command of the anticipatory level, raw compensatory road-wheel angle)."""
    g = steering_gain(s, q.v)
    ahead = q.x + q.v * s.T_preview
    e_y, e_psi = path_errors(track, q.x, q.y, q.yaw)
    delta_ff = g * path_curvature(track, ahead)
    delta_fb = -s.K_y * e_y - s.K_psi * e_psi + s.K_kappa * g * (path_curvature(track, q.x) - q.curvature)
    return s.i_steer * delta_ff, delta_fb


AIMS = ("rear_axle", "cg", "front_axle")
LOOKAHEADS = ("sum", "max")
#: Fixed-point steps that put the pure-pursuit target on the path (each shrinks the error by the
#: square of the path's slope; three reach well below a millimetre on ISO tracks).
_TARGET_STEPS = 3


def aim_point(s, aim: str, x, y, yaw):
    """The vehicle point the pure-pursuit driver steers from: rear axle, centre of gravity or front axle."""
    if aim not in AIMS:
        raise ValueError(f"unknown aim {aim!r} (known: {', '.join(AIMS)})")
    if aim == "cg":
        return x, y
    along = -s.l_rear if aim == "rear_axle" else s.wheelbase - s.l_rear
    return x + along * ops.cos(yaw), y + along * ops.sin(yaw)


def look_ahead(s, lookahead: str, v):
    """Look-ahead distance: ``L_min + T_preview*v`` (sum) or ``max(L_min, T_preview*v)`` (max)."""
    if lookahead == "sum":
        return s.L_min + s.T_preview * v
    if lookahead == "max":
        return ops.maximum(s.L_min, s.T_preview * v)
    raise ValueError(f"unknown look-ahead {lookahead!r} (known: {', '.join(LOOKAHEADS)})")


def _same(name, value):
    return value


def target_on_path(track, xa, ya, look, named=_same):
    """The path point ahead of (xa, ya) at straight-line distance ``look``.

    On a circle, the point ``look`` of arc ahead of the projection. On a track y(x) it solves
    ``(xt - xa)^2 + (y(xt) - ya)^2 = look^2`` for ``xt > xa`` by the fixed point
    ``xt = xa + sqrt(look^2 - (y(xt) - ya)^2)`` from ``xt = xa + look`` (a contraction while the
    path's slope is below 1; the square root is kept real when the aim point is more than ``look``
    off the path, where the target is then the point straight ahead). ``named(name, value)`` may
    stand a variable in for each step's ``xt`` (the component's ``x_target<k>``).
    """
    if isinstance(track, maneuvers.CircleTrack):
        return track.point_ahead(xa, ya, look)
    look2 = look * look
    xt = xa + look
    for k in range(_TARGET_STEPS):
        dy = track.y(xt) - ya
        xt = named(f"x_target{k + 1}", xa + ops.sqrt(ops.maximum(look2 - dy * dy, 0.01 * look2)))
    return xt, track.y(xt)


def pure_pursuit_command(s, track, q, aim="cg", lookahead="sum", named=_same):
    """Road-wheel angle that puts the aim point on the circle through the target point on the path.

    The circle through the aim point, tangent to the heading, and the target has curvature
    ``2*sin(angle to target)/distance``; the road-wheel angle is ``G(v)`` times it (for the rear
    axle and ``K_us = 0``, the kinematic single track's ``wheelbase*curvature``).
    """
    xa, ya = aim_point(s, aim, q.x, q.y, q.yaw)
    xt, yt = target_on_path(track, xa, ya, look_ahead(s, lookahead, q.v), named)
    dx, dy = xt - xa, yt - ya
    dist2 = dx * dx + dy * dy
    cross = ops.cos(q.yaw) * dy - ops.sin(q.yaw) * dx
    return steering_gain(s, q.v) * 2.0 * cross / dist2


def _actuator(s, command):
    return ex.der(s.steer) - s.rate_max * ops.tanh((command - s.steer) / (s.rate_max * s.T_steer))


def _inputs(s):
    return SimpleNamespace(x=s.x, y=s.y, yaw=s.yaw, v=s.v, curvature=s.curvature)


def _partial_equations(s) -> list:
    gas, brake = speed_control(s, s.v, s.s)
    return [s.gas - gas, s.brake - brake]


def _donges_equations(s) -> list:
    ff, fb = donges_command(s, track_of(s), _inputs(s))
    return [
        ex.der(s.delta_fb) - (fb - s.delta_fb) / s.T_react,
        _actuator(s, ff + s.i_steer * s.delta_fb),
    ]


def _pursuit_equations(s) -> list:
    track = track_of(s)
    steps = []

    def named(name, value):
        steps.append(s[name] - value)
        return s[name]

    command = pure_pursuit_command(s, track, _inputs(s), s.param("aim"), s.param("lookahead"),
                                   named if not isinstance(track, maneuvers.CircleTrack) else _same)
    eqs = steps + [_actuator(s, s.i_steer * command)]
    if isinstance(track, maneuvers.CircleTrack):  # no steps: the variables rest at the aim point's x
        eqs += [s[f"x_target{k + 1}"] - s.x for k in range(_TARGET_STEPS)]
    return eqs


P = Parameter
_TRACK_PARAMS = (
    P("track", "", "iso3888-1", "maneuver track", kind="choice", choices=TRACK_CHOICES, faultable=False),
    P("width", "m", 1.61, "vehicle width that sizes the ISO lanes", min=0.0, min_inclusive=False, faultable=False),
    P("offset", "m", 3.5, "ISO 3888-1 lateral offset between the right-hand cone rows of lanes 1 and 3",
      faultable=False),
    P("blend", "m", 8.0, "how far each lane change of the desired path reaches into the lanes", min=0.0,
      faultable=False),
    P("ramp", "", "sine", "shape of each lane change of the desired path: sine (t - sin(2*pi*t)/(2*pi)) or "
      "cosine (half-cosine, (1 - cos(pi*t))/2)", kind="choice", choices=maneuvers.RAMPS, faultable=False),
    P("radius", "m", 40.0, "ISO 4138 circle radius", min=0.0, min_inclusive=False, faultable=False),
    P("path", "", ((0.0, 0.0), (1000.0, 0.0)), "user track (track: table): rows (x [m], y [m]) joined by "
      "straight lines", kind="table", faultable=False),
    P("v_entry", "m/s", 80 / 3.6, "desired speed at the entry", min=0.0, faultable=False),
    P("s_brake", "m", 1.0e9, "travelled distance at which the driver starts braking", faultable=False),
    P("decel", "m/s2", 0.0, "desired deceleration while braking", min=0.0, faultable=False),
    P("v_end", "m/s", 0.0, "desired speed at the end of braking", min=0.0, faultable=False),
)
_CONTROL_PARAMS = (
    P("wheelbase", "m", 2.578, "wheelbase the driver expects", min=0.0, min_inclusive=False),
    P("K_us", "rad.s2/m", 0.0, "understeer gradient the driver expects (road-wheel angle per m/s2)"),
    P("i_steer", "", 15.0, "steering ratio the driver expects", min=0.0, min_inclusive=False),
    P("T_preview", "s", 0.2, "preview time of the anticipatory level (look-ahead of pure pursuit)", min=0.0),
    P("T_steer", "s", 0.1, "steering lag of arms and hands", min=0.0, min_inclusive=False),
    P("rate_max", "rad/s", 12.0, "largest steering-wheel rate", min=0.0, min_inclusive=False),
    P("K_v", "1/s", 1.0, "speed-error gain", min=0.0),
    P("a_gas", "m/s2", 3.0, "acceleration expected at full gas", min=0.0, min_inclusive=False),
    P("a_brake", "m/s2", 9.0, "deceleration expected at full brake", min=0.0, min_inclusive=False),
)

PartialDriver = define(
    "driving.PartialDriver",
    "A driver that follows a maneuver's path and speed profile.",
    ports=(
        Port("x", "signal", "vehicle x position [m]", causality="input"),
        Port("y", "signal", "vehicle y position [m]", causality="input"),
        Port("yaw", "signal", "vehicle yaw angle [rad]", causality="input"),
        Port("v", "signal", "vehicle speed [m/s]", causality="input"),
        Port("s", "signal", "travelled distance [m]", causality="input"),
        Port("curvature", "signal", "vehicle path curvature [1/m]", causality="input", default=0.0),
        Port("steer", "signal", "steering-wheel angle [rad]", causality="output"),
        Port("gas", "signal", "accelerator demand in [0, 1]", causality="output"),
        Port("brake", "signal", "brake demand in [0, 1]", causality="output"),
    ),
    parameters=_TRACK_PARAMS + _CONTROL_PARAMS,
    equations=_partial_equations,
    abstract=True,
    # the vehicle at the speed input starts at the entry speed, its wheels rolling
    start_links=(StartLink("v_entry", "v", (("vx", None),) + tuple((f"w_{w}", "R_wheel") for w in WHEELS)),),
)

Driver = register(define(
    "driving.Driver",
    "Two-level driver after Donges: anticipatory steering from the curvature ahead plus "
    "compensatory steering on offset, heading and curvature errors with a reaction lag.",
    extends=(PartialDriver,),
    parameters=(
        P("K_y", "rad/m", 0.05, "compensatory gain on the lateral offset"),
        P("K_psi", "", 0.8, "compensatory gain on the heading error"),
        P("K_kappa", "", 0.6, "compensatory gain on the curvature difference"),
        P("T_react", "s", 0.1, "reaction time of the compensatory level", min=0.0, min_inclusive=False),
    ),
    variables=(Variable("delta_fb", "rad", "compensatory road-wheel angle after the reaction lag"),),
    equations=_donges_equations,
))

PurePursuitDriver = register(define(
    "driving.PurePursuitDriver",
    "Pure-pursuit driver: steers its aim point (rear axle, centre of gravity or front axle) onto the circle "
    "through the path point at the look-ahead distance.",
    extends=(PartialDriver,),
    parameters=(
        P("L_min", "m", 3.0, "shortest look-ahead distance", min=0.0, min_inclusive=False),
        P("l_rear", "m", 1.422, "distance from the centre of gravity to the rear axle (aim: rear_axle, front_axle)",
          min=0.0),
        P("aim", "", "cg", "the point the driver steers from", kind="choice", choices=AIMS),
        P("lookahead", "", "sum", "look-ahead: L_min + T_preview*v (sum) or max(L_min, T_preview*v) (max)",
          kind="choice", choices=LOOKAHEADS),
    ),
    variables=tuple(Variable(f"x_target{k + 1}", "m", f"x of the target point after fixed-point step {k + 1}")
                    for k in range(_TARGET_STEPS)),
    equations=_pursuit_equations,
))
