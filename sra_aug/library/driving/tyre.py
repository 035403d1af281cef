"""Tyre forces: Pacejka's Magic Formula with road friction, combined slip and low-speed slip.

Pure slip (Pacejka 2006, eq. 4.49, without shifts)::

    F = D * sin(C * atan(B*x - E*(B*x - atan(B*x)))),   D = mu * D_road * Fz

with ``x`` the longitudinal slip ``kappa`` or the slip angle ``alpha`` [rad]. Its slope at zero
slip is ``B*C*D`` (the slip or cornering stiffness) and its peak ``D`` lies where
``C*atan(...) = pi/2``. Combined slip uses the MF 5.2 weighting functions with constant
coefficients and unit shape factor, ``G_xa = cos(atan(B_xa*alpha))`` and ``G_yk = cos(atan(B_yk*kappa))``:
they equal 1 at zero slip in the other direction (so pure-slip stiffnesses are exact) and are
smooth, unlike a friction ellipse with its square root at zero slip.

Low-speed regularisation: slips are divided by ``sqrt(vx^2 + v_eps^2)`` instead of ``|vx|``, so
they stay finite at standstill and a locked wheel's force fades to zero as the car stops.

Every function works on floats, numpy arrays and symbolic expressions (see ``ops``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sra_aug.library.driving import ops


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
