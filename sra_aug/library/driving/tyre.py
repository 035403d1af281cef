"""Tyre forces: the Magic Formula 5.2 tyre of a ``.tir`` file, and the road-preset Magic Formula.

**MF 5.2** (:func:`forces`, from ``Fz``, slips and camber): Pacejka's full pure-slip and
combined-slip Magic Formula with load dependence, shifts and scaling factors, over the
coefficients of a :class:`TyreModel` (read by :mod:`~sra_aug.library.driving.tir`) and a
:class:`Scaling` (the file's own, or factors set per wheel at run time; the road presets are the
scaling sets :data:`ROAD_SCALING`). :func:`stiffness` gives the slopes at zero slip,
:func:`relaxation_lengths` and :func:`relaxed_slip_rate` the optional first-order slip lag.

**Road-preset Magic Formula** (the planar vehicle's tyre until it moves to MF 5.2). Pure slip
(Pacejka 2006, eq. 4.49, without shifts)::

    F = D * sin(C * atan(B*x - E*(B*x - atan(B*x)))),   D = mu * D_road * Fz

with ``x`` the longitudinal slip ``kappa`` or the slip angle ``alpha`` [rad]. Its slope at zero
slip is ``B*C*D`` (the slip or cornering stiffness) and its peak ``D`` lies where
``C*atan(...) = pi/2``. Combined slip uses the MF 5.2 weighting functions with constant
coefficients and unit shape factor, ``G_xa = cos(atan(B_xa*alpha))`` and ``G_yk = cos(atan(B_yk*kappa))``:
they equal 1 at zero slip in the other direction (so pure-slip stiffnesses are exact) and are
smooth, unlike a friction ellipse with its square root at zero slip.

Low-speed regularisation (both): slips are divided by ``sqrt(vx^2 + v_eps^2)`` instead of
``|vx|`` (:func:`slips`), so they stay finite at standstill and a locked wheel's force fades to
zero as the car stops.

Every function works on floats, numpy arrays and symbolic expressions (see ``ops``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sra_aug.library.driving import ops
from sra_aug.library.driving.tir import Scaling, TyreModel  # noqa: F401  (part of this module's API)


@dataclass(frozen=True)
class Road:
    """Magic Formula shape (B, C, E) and peak friction coefficient D of a road surface."""

    name: str
    B: float
    C: float
    D: float
    E: float


#: Typical Magic Formula coefficients per road surface (Pacejka, *Tire and Vehicle Dynamics*, 2006,
#: as tabulated in the MathWorks Simscape Driveline "Tire-Road Interaction (Magic Formula)" block).
ROADS: dict[str, Road] = {
    r.name: r
    for r in (
        Road("dry", 10.0, 1.9, 1.0, 0.97),
        Road("wet", 12.0, 2.3, 0.82, 1.0),
        Road("snow", 5.0, 2.0, 0.3, 1.0),
        Road("ice", 4.0, 2.0, 0.1, 1.0),
    )
}

#: Combined-slip weighting slopes: MF 5.2 r_Bx1 and r_By1 of the passenger-car tyre in the CommonRoad
#: vehicle models (from the ADAMS tyre handbook), rounded. The shape factors r_Cx1, r_Cy1 are taken
#: as 1 (the source has 1.26 and 1.07), so that the weights stay positive at any slip without MF's
#: shift and curvature terms, which are left out; then cos(atan(z)) = 1/sqrt(1 + z^2).
B_XA = 13.3
B_YK = 7.1


def magic_formula(x, B, C, D, E):
    """Pure-slip Magic Formula force (or friction coefficient for D = mu) at slip ``x``."""
    bx = B * x
    return D * ops.sin(C * ops.atan(bx - E * (bx - ops.atan(bx))))


def slope_at_zero(B: float, C: float, D: float) -> float:
    """dF/dx at x = 0: the slip (or cornering) stiffness B*C*D."""
    return B * C * D


def peak_slip(B: float, C: float, E: float) -> float:
    """Slip at which the Magic Formula peaks: ``(1-E)*B*x + E*atan(B*x) = tan(pi/(2C))``.

    The left side increases monotonically for E <= 1, so bisection is exact to float precision.
    Raises ValueError when the curve has no interior peak (C <= 1 or an unreachable target).
    """
    if C <= 1.0:
        raise ValueError("a Magic Formula with C <= 1 has no peak")
    target = math.tan(math.pi / (2.0 * C))

    def g(u: float) -> float:  # u = B*x
        return (1.0 - E) * u + E * math.atan(u) - target

    lo, hi = 0.0, 1.0
    while g(hi) < 0.0:
        hi *= 2.0
        if hi > 1e9:
            raise ValueError("the Magic Formula argument never reaches its peak value")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < 0.0 else (lo, mid)
    return 0.5 * (lo + hi) / B


def slips(vx, vy, omega, radius, v_eps):
    """Longitudinal slip and slip angle of a wheel from its contact-point velocity in the wheel frame.

    ``kappa = (omega*R - vx) / sqrt(vx^2 + v_eps^2)``, ``alpha = -atan(vy / sqrt(vx^2 + v_eps^2))``
    (ISO 8855 signs: positive alpha gives a positive, leftward lateral force).
    """
    v_ref = ops.sqrt(vx * vx + v_eps * v_eps)
    return (omega * radius - vx) / v_ref, -ops.atan(vy / v_ref)


def peak_force(fz, road: Road, mu, p_dz=0.0, fz_nom=4000.0):
    """Peak tyre force D [N] at normal load ``fz``: ``mu*D_road*Fz*(1 + p_dz*(Fz - Fz_nom)/Fz_nom)``.

    ``p_dz`` is the MF load sensitivity of friction (``pDx2``/``pDy2``; negative for real tyres,
    whose friction coefficient falls as the load grows, which is what makes a front-heavy car
    understeer).
    """
    return mu * road.D * fz * (1.0 + p_dz * (fz - fz_nom) / fz_nom)


def combined_forces(kappa, alpha, peak, road: Road):
    """Longitudinal and lateral tyre force [N] at combined slip, for peak force ``peak`` [N]."""
    fx0 = magic_formula(kappa, road.B, road.C, peak, road.E)
    fy0 = magic_formula(alpha, road.B, road.C, peak, road.E)
    g_xa = 1.0 / ops.sqrt(1.0 + (B_XA * alpha) ** 2)
    g_yk = 1.0 / ops.sqrt(1.0 + (B_YK * kappa) ** 2)
    return fx0 * g_xa, fy0 * g_yk


# --- Magic Formula 5.2 --------------------------------------------------------------------------
#
# Pacejka, *Tire and Vehicle Dynamics*, 2nd ed. 2006, section 4.3.2 (eqs. 4.E1-4.E67) in the
# MF-Tyre 5.2 form of the TNO / ADAMS property files: load dependence through
# dfz = (Fz - Fz0')/Fz0' with Fz0' = FNOMIN*LFZO, shifts, combined slip by the weighting functions
# G_xa and G_yk, camber gamma (0 unless given). Coefficients follow the files' TYDEX / ISO-W sign
# convention (a tyre's PKY1 is negative: a positive TYDEX slip angle atan(v_y/v_x) gives a
# negative side force); :func:`forces` takes the slip angle with the vehicle's sign (positive alpha
# gives a positive, leftward force) and uses alpha* = -tan(alpha) inside, as MF 5.2 does.

#: Keeps B = K/(C*D) finite when a wheel lifts off (D = 0) [N].
_EPS_D = 1e-6
#: Width of the smooth sign in the curvature factors' driving/braking asymmetry (PEX4, PEY3).
_EPS_SIGN = 1e-4


def _sign(x):
    return x / ops.sqrt(x * x + _EPS_SIGN * _EPS_SIGN)


def _curvature(e):
    """A Magic Formula curvature factor limited to E <= 1 (beyond, the curve folds back)."""
    if isinstance(e, (int, float)):
        return min(e, 1.0)
    return ops.minimum(e, 1.0)


def _cos_shape(x, B, C, E):
    """``cos(C*atan(B*x - E*(B*x - atan(B*x))))``: the shape of a combined-slip weight."""
    bx = B * x
    return ops.cos(C * ops.atan(bx - E * (bx - ops.atan(bx))))


def load_change(model: TyreModel, scaling: Scaling, fz):
    """Nominal load Fz0' = FNOMIN*LFZO and the normalised load change dfz = (Fz - Fz0')/Fz0'."""
    fz0 = model.fz0 * scaling.LFZO
    return fz0, (fz - fz0) / fz0


def longitudinal_pure(model: TyreModel, scaling: Scaling, fz, kappa, gamma=0.0):
    """Pure-slip longitudinal force Fx0 [N] and its slip stiffness Kx = dFx0/dkappa at kappa = -SHx."""
    m, s = model, scaling
    _, dfz = load_change(m, s, fz)
    gx = gamma * s.LGAX
    kx = kappa + (m.PHX1 + m.PHX2 * dfz) * s.LHX
    cx = m.PCX1 * s.LCX
    dx = (m.PDX1 + m.PDX2 * dfz) * (1.0 - m.PDX3 * gx * gx) * s.LMUX * fz
    ex = _curvature((m.PEX1 + m.PEX2 * dfz + m.PEX3 * dfz * dfz) * (1.0 - m.PEX4 * _sign(kx)) * s.LEX)
    k = fz * (m.PKX1 + m.PKX2 * dfz) * ops.exp(m.PKX3 * dfz) * s.LKX
    svx = fz * (m.PVX1 + m.PVX2 * dfz) * s.LVX * s.LMUX
    return magic_formula(kx, k / (cx * dx + _EPS_D), cx, dx, ex) + svx, k


def lateral_pure(model: TyreModel, scaling: Scaling, fz, alpha_star, gamma=0.0):
    """Pure-slip lateral force Fy0 [N] at the TYDEX slip ``alpha_star`` (= tan of the TYDEX angle),
    the friction coefficient mu_y and the cornering stiffness K_ya = dFy0/dalpha_star (negative)."""
    m, s = model, scaling
    fz0, dfz = load_change(m, s, fz)
    gy = gamma * s.LGAY
    ay = alpha_star + (m.PHY1 + m.PHY2 * dfz) * s.LHY + m.PHY3 * gy
    cy = m.PCY1 * s.LCY
    muy = (m.PDY1 + m.PDY2 * dfz) * (1.0 - m.PDY3 * gy * gy) * s.LMUY
    dy = muy * fz
    ey = _curvature((m.PEY1 + m.PEY2 * dfz) * (1.0 - (m.PEY3 + m.PEY4 * gy) * _sign(ay)) * s.LEY)
    k = m.PKY1 * fz0 * ops.sin(2.0 * ops.atan(fz / (m.PKY2 * fz0))) * (1.0 - m.PKY3 * ops.absolute(gy)) * s.LKY
    svy = fz * ((m.PVY1 + m.PVY2 * dfz) * s.LVY + (m.PVY3 + m.PVY4 * dfz) * gy) * s.LMUY
    return magic_formula(ay, k / (cy * dy + _EPS_D), cy, dy, ey) + svy, muy, k


def combined_weight_x(model: TyreModel, scaling: Scaling, fz, kappa, alpha_star):
    """G_xa: the share of Fx0 left at slip angle ``alpha_star`` (1 at alpha_star = 0, never < 0)."""
    m = model
    _, dfz = load_change(m, scaling, fz)
    z = m.RBX2 * kappa
    bxa = m.RBX1 / ops.sqrt(1.0 + z * z) * scaling.LXAL  # RBX1*cos(atan(RBX2*kappa))*LXAL
    exa = _curvature(m.REX1 + m.REX2 * dfz)
    g = _cos_shape(alpha_star + m.RHX1, bxa, m.RCX1, exa) / _cos_shape(m.RHX1, bxa, m.RCX1, exa)
    return ops.maximum(g, 0.0)


def combined_lateral(model: TyreModel, scaling: Scaling, fz, kappa, alpha_star, muy, gamma=0.0):
    """G_yk, the share of Fy0 left at slip ``kappa`` (1 at kappa = 0, never < 0), and the
    kappa-induced side force S_Vyk [N] (0 at kappa = 0)."""
    m, s = model, scaling
    _, dfz = load_change(m, s, fz)
    z = m.RBY2 * (alpha_star - m.RBY3)
    byk = m.RBY1 / ops.sqrt(1.0 + z * z) * s.LYKA  # RBY1*cos(atan(RBY2*(alpha - RBY3)))*LYKA
    eyk = _curvature(m.REY1 + m.REY2 * dfz)
    shyk = m.RHY1 + m.RHY2 * dfz
    g = _cos_shape(kappa + shyk, byk, m.RCY1, eyk) / _cos_shape(shyk, byk, m.RCY1, eyk)
    w = m.RVY4 * alpha_star
    dvyk = muy * fz * (m.RVY1 + m.RVY2 * dfz + m.RVY3 * gamma * s.LGAY) / ops.sqrt(1.0 + w * w)
    return ops.maximum(g, 0.0), dvyk * ops.sin(m.RVY5 * ops.atan(m.RVY6 * kappa)) * s.LVYKA


def forces(model: TyreModel, scaling: Scaling | None, fz, kappa, alpha, gamma=0.0, mirror: bool = False):
    """Longitudinal and lateral tyre force (Fx, Fy) [N] of the MF 5.2 tyre at combined slip.

    ``fz`` normal load [N] (>= 0), ``kappa`` longitudinal slip, ``alpha`` slip angle [rad] with
    the vehicle's sign (positive gives a positive, leftward force on a tyre without shifts),
    ``gamma`` camber [rad]. ``scaling`` is the set of factors to use (None: the file's own).
    ``mirror`` evaluates a tyre measured on the other side of the car (MF-Tyre's mirroring:
    ``Fy(alpha, gamma) -> -Fy(-alpha, -gamma)``), so that the shifts of a left and a right tyre
    cancel on an axle. Works on floats, numpy arrays and symbolic expressions.
    """
    s = model.scaling if scaling is None else scaling
    a = -ops.tan(alpha)
    if mirror:
        a, gamma = -a, -gamma
    fx0, _ = longitudinal_pure(model, s, fz, kappa, gamma)
    fy0, muy, _ = lateral_pure(model, s, fz, a, gamma)
    gyk, svyk = combined_lateral(model, s, fz, kappa, a, muy, gamma)
    fx = fx0 * combined_weight_x(model, s, fz, kappa, a)
    fy = fy0 * gyk + svyk
    return fx, (-fy if mirror else fy)


def stiffness(model: TyreModel, scaling: Scaling | None, fz, gamma=0.0):
    """Slip stiffness Kx = dFx/dkappa [N] and cornering stiffness Ky = dFy/dalpha [N/rad] at zero
    slip, in the sign of :func:`forces` (both positive for a real tyre). Neither contains LMUX or
    LMUY: in MF the slope is set by PKX*/PKY* and LKX/LKY alone."""
    s = model.scaling if scaling is None else scaling
    _, kx = longitudinal_pure(model, s, fz, 0.0, gamma)
    _, _, kya = lateral_pure(model, s, fz, 0.0, gamma)
    return kx, -kya


def relaxation_lengths(model: TyreModel, scaling: Scaling | None, fz, gamma=0.0):
    """Longitudinal and lateral relaxation length (sigma_kappa, sigma_alpha) [m] (MF 5.2)::

        sigma_kappa = Fz*(PTX1 + PTX2*dfz)*exp(-PTX3*dfz)*R0/Fz0' * LSGKP
        sigma_alpha = PTY1*sin(2*atan(Fz/(PTY2*Fz0')))*(1 - PKY3*|gamma|)*R0*LFZO * LSGAL

    Raises ValueError for a file without PTX1 or PTY1/PTY2 (no transient data).
    """
    m = model
    if not (m.PTX1 and m.PTY1 and m.PTY2):
        raise ValueError(f"tyre {m.name!r} has no relaxation coefficients (PTX1, PTY1, PTY2)")
    s = m.scaling if scaling is None else scaling
    fz0, dfz = load_change(m, s, fz)
    sk = fz * (m.PTX1 + m.PTX2 * dfz) * ops.exp(-m.PTX3 * dfz) * m.radius / fz0 * s.LSGKP
    sa = (m.PTY1 * ops.sin(2.0 * ops.atan(fz / (m.PTY2 * fz0))) * (1.0 - m.PKY3 * ops.absolute(gamma * s.LGAY))
          * m.radius * s.LFZO * s.LSGAL)
    return sk, sa


def relaxed_slip_rate(slip, lagged, v_ref, sigma):
    """Rate of a lagged slip: ``der(lagged) = v_ref/sigma*(slip - lagged)``, the first-order
    relaxation ``sigma*d(lagged)/dt + |vx|*lagged = |vx|*slip`` with ``v_ref`` the regularised
    speed that the slips are divided by."""
    return v_ref / sigma * (slip - lagged)


def _road_scaling(road: Road) -> Scaling:
    dry = ROADS["dry"]
    mu = road.D / dry.D
    k = slope_at_zero(road.B, road.C, road.D) / slope_at_zero(dry.B, dry.C, dry.D)
    return Scaling(LMUX=mu, LMUY=mu, LKX=k, LKY=k)


#: The road presets as MF 5.2 scaling sets: LMUX = LMUY = D_road/D_dry (peak friction) and
#: LKX = LKY = (B*C*D)_road/(B*C*D)_dry (slope at zero slip) of the road table above, so each
#: road keeps the peak and the initial slope, relative to dry asphalt, of its pure-slip curve.
ROAD_SCALING: dict[str, Scaling] = {name: _road_scaling(r) for name, r in ROADS.items()}
