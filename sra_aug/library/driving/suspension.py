"""Body mass, load masses and suspension: where the wheels sit and what load each one carries.

The sprung body heaves (``z``, up), rolls (``roll``, about x: positive lifts the left side) and
pitches (``pitch``, about y: positive lowers the nose) about axes at ground level under the centre
of gravity (roll centres on the ground, as in the CommonRoad multi-body model's vehicle 2). Each
corner has a spring ``k`` and a damper ``c`` between the body and the wheel; the wheels' own
(unsprung) mass is neglected, so a wheel's normal load is the force of its suspension::

    dz_i = z + y_i*roll - x_i*pitch                      (body point above spring i, up)
    F_i  = F0_i - k_i*dz_i - c_i*der(dz_i)               (F0_i: the static share of m*g)
    F_arb,left = -F_arb,right = -K_arb*(dz_left - dz_right)/s^2      (anti-roll bar, per axle)

An *independent* axle has its springs at the wheels (spring track ``s`` = track ``t``), so the
wheel loads are the spring forces. A *rigid* axle carries its springs at ``s = spring_track``
on the beam: the loads are ``Fz = (F_l + F_r)/2 +- (s/2)*(F_l - F_r)/t`` (moment balance of the
beam), so the same spring rates give less roll stiffness.

A load mass (a payload, a roof box; several loads as their total at their common centre) at a body
position (x, y forward/left of the empty car's centre of gravity, h above the ground) adds its
mass and, by the parallel-axis theorem, its inertia; it moves the centre of gravity, which is the
reference point of the vehicle's motion. (One load, not a list: every run-time parameter a state
derivative depends on counts towards the compiler's limit for an analytic Jacobian.)
"""

from __future__ import annotations

from types import SimpleNamespace

from sra_aug.library.driving import ops

GRAVITY = 9.80665
WHEELS = ("fl", "fr", "rl", "rr")
AXLES = (("f", "fl", "fr"), ("r", "rl", "rr"))
#: Structural choice of each axle's suspension.
SUSPENSIONS = ("independent", "rigid")


def mass_geometry(p) -> SimpleNamespace:
    """Total mass, centre of gravity (x_c, y_c from the empty car's, height h) and inertias about it."""
    masses = [(p.m, 0.0, 0.0, p.h_cg), (p.m_load, p.x_load, p.y_load, p.h_load)]
    m = masses[0][0]
    for mk, *_ in masses[1:]:
        m = m + mk
    x_c = sum(mk * xk for mk, xk, _, _ in masses[1:]) / m
    y_c = sum(mk * yk for mk, _, yk, _ in masses[1:]) / m
    h = sum(mk * hk for mk, _, _, hk in masses) / m
    iz, ix, iy = p.Iz, p.Ix, p.Iy
    for mk, xk, yk, hk in masses:
        dx, dy, dh = xk - x_c, yk - y_c, hk - h
        iz = iz + mk * (dx * dx + dy * dy)
        ix = ix + mk * (dy * dy + dh * dh)
        iy = iy + mk * (dx * dx + dh * dh)
    return SimpleNamespace(m=m, x_c=x_c, y_c=y_c, h=h, Iz=iz, Ix=ix, Iy=iy)


def axle_geometry(p, g, kinds: dict[str, str]) -> dict[str, SimpleNamespace]:
    """Per axle: x of the axle, wheel track, spring track and the y of its centre (all from the CG)."""
    out = {}
    for axle, _, _ in AXLES:
        track = p.track_f if axle == "f" else p.track_r
        if kinds[axle] not in SUSPENSIONS:
            raise ValueError(f"unknown suspension {kinds[axle]!r} (known: {', '.join(SUSPENSIONS)})")
        spring = track if kinds[axle] == "independent" else (p.spring_track_f if axle == "f" else p.spring_track_r)
        x = p.a - g.x_c if axle == "f" else -p.b - g.x_c
        out[axle] = SimpleNamespace(x=x, track=track, spring=spring, y0=-g.y_c)
    return out


def wheel_positions(axles) -> dict[str, tuple]:
    """Contact-point coordinates (x, y) of each wheel in the body frame, from the centre of gravity."""
    out = {}
    for axle, left, right in AXLES:
        ax = axles[axle]
        half = 0.5 * ax.track
        out[left], out[right] = (ax.x, ax.y0 + half), (ax.x, ax.y0 - half)
    return out


def static_loads(g, axles) -> dict[str, object]:
    """Spring preloads in equilibrium at z = roll = pitch = 0: per axle by the lever rule, per side
    so that the moment about the centre of gravity vanishes."""
    wheelbase = axles["f"].x - axles["r"].x
    weight = g.m * GRAVITY
    out = {}
    for axle, left, right in AXLES:
        ax = axles[axle]
        share = weight * (-axles["r"].x if axle == "f" else axles["f"].x) / wheelbase
        out[left] = share * (0.5 * ax.spring - ax.y0) / ax.spring
        out[right] = share * (0.5 * ax.spring + ax.y0) / ax.spring
    return out


def suspension_forces(p, g, axles, q) -> SimpleNamespace:
    """Wheel loads and the suspension's heave force, roll and pitch moments on the body.

    ``q`` has the body states z, vz, roll, roll_rate, pitch, pitch_rate.
    """
    preload = static_loads(g, axles)
    fz, heave, roll_m, pitch_m = {}, 0.0, 0.0, 0.0
    for axle, left, right in AXLES:
        ax = axles[axle]
        k_arb = p.k_arb_f if axle == "f" else p.k_arb_r
        force = {}
        dz = {}
        for wheel, y in ((left, ax.y0 + 0.5 * ax.spring), (right, ax.y0 - 0.5 * ax.spring)):
            dz[wheel] = q.z + y * q.roll - ax.x * q.pitch
            rate = q.vz + y * q.roll_rate - ax.x * q.pitch_rate
            force[wheel] = preload[wheel] - getattr(p, f"k_{wheel}") * dz[wheel] - getattr(p, f"c_{wheel}") * rate
        bar = k_arb * (dz[left] - dz[right]) / (ax.spring * ax.spring)
        f_left, f_right = force[left] - bar, force[right] + bar
        total = f_left + f_right
        moment = 0.5 * ax.spring * (f_left - f_right)  # about the axle's centre line
        fz[left] = ops.maximum(0.5 * total + moment / ax.track, 0.0)
        fz[right] = ops.maximum(0.5 * total - moment / ax.track, 0.0)
        heave = heave + total
        roll_m = roll_m + moment + ax.y0 * total
        pitch_m = pitch_m - ax.x * total
    return SimpleNamespace(fz=fz, heave=heave, roll=roll_m, pitch=pitch_m)

