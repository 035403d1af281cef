"""Tyre faults of one wheel: inflation-pressure loss and tread wear, as functions of an intensity.

Each fault acts through the MF 5.2 tyre's own handles, so a vehicle component applies it per
wheel by multiplying that wheel's scaling (:func:`pressure_loss`, :func:`tread_wear` return the
factors as a :class:`~sra_aug.library.driving.tir.Scaling`) and by adding
:func:`rolling_radius_change` to its rolling radius. Intensities are floats or symbolic
expressions (a fault's intensity variable) and are limited to [0, 1].

**Pressure loss**, intensity ``i`` = lost share of the inflation pressure, ``dpi = -i`` (0: at
the nominal pressure, 0.5: at half of it; the model is meant for ``i <= 0.5``, a flat tyre is out
of its range). The effects follow the first-order pressure terms of MF 6.1 (Besselink, Schmeitz
and Pacejka, "An improved Magic Formula/Swift tyre model that can handle inflation pressure
changes", Vehicle System Dynamics 48 sup. 1, 2010: factors ``1 + p*dpi`` on the slip stiffness,
the cornering stiffness, the friction coefficients and the vertical stiffness) with sensitivities
that are an engineering estimate for passenger-car tyres, not a fit of a measured tyre
(:data:`PRESSURE`): the cornering stiffness falls (a softer carcass), the slip stiffness falls
less, the peak friction rises slightly (a longer contact patch), and the vertical stiffness falls
nearly in proportion (the air carries most of the load). The rolling radius follows from the
larger deflection ``Fz/Cz`` through the slope, at the nominal deflection, of MF-Tyre's effective
rolling radius ``Re = R0 - rho0*(DREFF*atan(BREFF*rho_d) + FREFF*rho_d)`` (``rho_d`` the deflection
over the nominal one; ``BREFF DREFF FREFF`` from the file, or the typical 8.4, 0.27, 0.07 of TNO's
sample tyre files): ``dRe = -(DREFF*BREFF/(1 + BREFF^2) + FREFF)*d(Fz/Cz)``, a tenth of the extra
deflection, for a radial tyre's belt hardly stretches.

**Tread wear**, intensity ``w`` = worn share of the usable tread (0: new, 8 mm deep; 1: at the
1.6 mm legal minimum of EU directive 89/459/EEC). The rolling radius falls by the rubber worn
off, ``w*6.4 mm``. The tread blocks are shear springs in series with the carcass; a block's shear
stiffness grows as its height falls, so with the share ``c_t`` of a new tyre's slip compliance in
its tread (:data:`WEAR`, an estimate) the slip and cornering stiffness grow by
``1/(1 - c_t + c_t*h/h0)``. The peak friction falls on a wet or snowy road (less drainage and less
biting edges), by ``loss_road*w`` (estimates per road, :data:`WEAR`), and is unchanged on dry
asphalt and ice.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from sra_aug.library.driving import ops
from sra_aug.library.driving.tir import Scaling, TyreModel


@dataclass(frozen=True)
class PressureSensitivity:
    """Relative change of each quantity per relative pressure change ``dpi`` (engineering estimate)."""

    slip_stiffness: float = 0.2        # LKX factor 1 + 0.2*dpi (-10 % at half pressure)
    cornering_stiffness: float = 0.4   # LKY factor 1 + 0.4*dpi (-20 % at half pressure)
    friction: float = -0.1             # LMUX, LMUY factor 1 - 0.1*dpi (+5 % at half pressure)
    vertical_stiffness: float = 0.8    # Cz factor 1 + 0.8*dpi (-40 % at half pressure)


@dataclass(frozen=True)
class WearModel:
    """Tread geometry and the wear sensitivities (estimates, see the module notes)."""

    tread_new: float = 8.0e-3          # tread depth of a new tyre [m]
    tread_min: float = 1.6e-3          # legal minimum tread depth (EU 89/459/EEC) [m]
    tread_compliance_share: float = 0.25   # share of a new tyre's slip compliance in its tread
    friction_loss: dict = field(default_factory=lambda: {"dry": 0.0, "wet": 0.3, "snow": 0.3, "ice": 0.0})


PRESSURE = PressureSensitivity()
WEAR = WearModel()

#: Effective-rolling-radius coefficients used when a file has none (TNO sample tyres' values).
_REFF_DEFAULT = {"BREFF": 8.4, "DREFF": 0.27, "FREFF": 0.07}


def _intensity(x):
    return x if isinstance(x, (int, float)) and 0.0 <= x <= 1.0 else ops.clip(x, 0.0, 1.0)


def pressure_loss(intensity, sens: PressureSensitivity = PRESSURE) -> Scaling:
    """Scaling factors of a tyre that has lost the share ``intensity`` of its inflation pressure."""
    dpi = -_intensity(intensity)
    mu = 1.0 + sens.friction * dpi
    return Scaling(LKX=1.0 + sens.slip_stiffness * dpi, LKY=1.0 + sens.cornering_stiffness * dpi, LMUX=mu, LMUY=mu)


def vertical_stiffness(model: TyreModel, pressure_loss_intensity=0.0, sens: PressureSensitivity = PRESSURE):
    """Vertical stiffness Cz [N/m] of the tyre at a pressure loss (needs VERTICAL_STIFFNESS)."""
    if not model.VERTICAL_STIFFNESS:
        raise ValueError(f"tyre {model.name!r} has no VERTICAL_STIFFNESS")
    return model.VERTICAL_STIFFNESS * (1.0 - sens.vertical_stiffness * _intensity(pressure_loss_intensity))


def radius_slope(model: TyreModel) -> float:
    """``-dRe/drho`` at the nominal load: how much of an extra deflection the effective rolling
    radius loses, ``DREFF*BREFF/(1 + BREFF^2) + FREFF`` (0.10 with the typical coefficients)."""
    b, d, f = (getattr(model, k) or _REFF_DEFAULT[k] for k in ("BREFF", "DREFF", "FREFF"))
    return d * b / (1.0 + b * b) + f


def tread_wear(intensity, road: str = "dry", wear: WearModel = WEAR) -> Scaling:
    """Scaling factors of a tyre whose usable tread is worn by the share ``intensity`` on ``road``."""
    w = _intensity(intensity)
    h_rel = 1.0 - w * (wear.tread_new - wear.tread_min) / wear.tread_new
    c = wear.tread_compliance_share
    k = 1.0 / (1.0 - c + c * h_rel)
    if road not in wear.friction_loss:
        raise ValueError(f"unknown road {road!r} (known: {', '.join(wear.friction_loss)})")
    mu = 1.0 - wear.friction_loss[road] * w
    return Scaling(LKX=k, LKY=k, LMUX=mu, LMUY=mu)


def rolling_radius_change(model: TyreModel, fz, pressure_loss_intensity=0.0, tread_wear_intensity=0.0,
                          sens: PressureSensitivity = PRESSURE, wear: WearModel = WEAR):
    """Change [m] (negative) of the effective rolling radius at load ``fz`` by the two faults."""
    dr = -_intensity(tread_wear_intensity) * (wear.tread_new - wear.tread_min)
    if isinstance(pressure_loss_intensity, (int, float)) and pressure_loss_intensity == 0.0:
        return dr
    cz0 = vertical_stiffness(model, 0.0, sens)
    cz = vertical_stiffness(model, pressure_loss_intensity, sens)
    return dr - radius_slope(model) * fz * (1.0 / cz - 1.0 / cz0)
