"""Vehicle parameter sets for the compact car, station wagon and SUV types.

Each set is in SI units and names the source of its figures. The body, mass and inertia figures
come from the CommonRoad vehicle models (M. Althoff, M. Koschi, S. Manzinger, "CommonRoad:
Composable benchmarks for motion planning on roads", IEEE IV 2017; vehicle parameter files
``parameters_vehicle1..3``, derived from US DOT vehicle dynamics data), converted from US units.
Figures that the source lacks are marked as assumed in ``assumed``. Roll and pitch inertias are
the source's sprung-mass figures (IXS, IYS); the anti-roll bar stiffnesses are its auxiliary
torsion roll stiffnesses per axle (KTSF, KTSR, negative in the source's sign convention). The
camber per unit body roll is the source's ``gamma = phi + D*z_spring`` with the spring deflection
``z = +-T/2*phi`` at the wheel, ``-(1 + D*T/2)`` in sra's sign (the source's roll angle is the
opposite of ISO 8855's).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Preset:
    """One vehicle's parameters (keys are the vehicle component's parameter names)."""

    type_name: str
    label: str
    source: str
    values: dict[str, float]
    assumed: tuple[str, ...] = field(default_factory=tuple)


#: Shared figures: air drag of a typical passenger car body and steering ratio (assumed, not in
#: the CommonRoad files).
_COMMON = {"Cw": 0.3, "rho_air": 1.2, "i_steer": 15.0, "f_roll": 0.01}

COMPACT_CAR = Preset(
    "driving.CompactCar",
    "compact car (BMW 320i, CommonRoad vehicle 2)",
    "CommonRoad parameters_vehicle2 (BMW 320i): MASS, IZZ, IXS, IYS, LENA, LENB, TRWF, TRWB, HCG, KSF, KSDF, "
    "KSR, KSDR, KTSF, KTSR, DF, DR, I_y_w, R_w, l, w",
    {"m": 1093.3, "Iz": 1791.6, "Ix": 207.3, "Iy": 1565.8, "a": 1.156, "b": 1.422, "track_f": 1.387,
     "track_r": 1.364, "h_cg": 0.575, "k_f": 24453.0, "c_f": 1786.2, "k_r": 19635.5, "c_r": 1649.1,
     "k_arb_f": 6914.9, "k_arb_r": 2643.6, "camber_f": -0.727, "camber_r": -0.382,
     "J_wheel": 1.7, "R_wheel": 0.344, "width": 1.610, "length": 4.508, "A_front": 2.0, **_COMMON},
    ("A_front", "Cw", "rho_air", "i_steer", "f_roll"),
)

STATION_WAGON = Preset(
    "driving.StationWagon",
    "station wagon (Ford Escort, CommonRoad vehicle 1)",
    "CommonRoad parameters_vehicle1 (Ford Escort): MASS, IZZ, IXS, IYS, LENA, LENB, TRWF, TRWB, HCG, KSF, KSDF, "
    "KSR, KSDR, KTSF, KTSR, DF, DR, I_y_w, R_w, l, w",
    {"m": 1225.9, "Iz": 1538.9, "Ix": 244.0, "Iy": 1342.3, "a": 0.884, "b": 1.509, "track_f": 1.390,
     "track_r": 1.423, "h_cg": 0.557, "k_f": 21898.3, "c_f": 1459.4, "k_r": 21898.3, "c_r": 1459.4,
     "k_arb_f": 12880.3, "k_arb_r": 0.0, "camber_f": -0.567, "camber_r": -0.851,
     "J_wheel": 1.7, "R_wheel": 0.344, "width": 1.674, "length": 4.298, "A_front": 2.1, **_COMMON},
    ("A_front", "Cw", "rho_air", "i_steer", "f_roll"),
)

SUV = Preset(
    "driving.SUV",
    "SUV / van (VW Vanagon, CommonRoad vehicle 3)",
    "CommonRoad parameters_vehicle3 (VW Vanagon): MASS, IZZ, IXS, IYS, LENA, LENB, TRWF, TRWB, HCG, KSF, KSDF, "
    "KSR, KSDR, KTSF, KTSR, DF, DR, I_y_w, R_w, l, w",
    {"m": 1478.9, "Iz": 2473.1, "Ix": 479.9, "Iy": 2204.3, "a": 1.151, "b": 1.321, "track_f": 1.574,
     "track_r": 1.544, "h_cg": 0.748, "k_f": 33577.4, "c_f": 2405.6, "k_r": 39125.0, "c_r": 2769.7,
     "k_arb_f": 33948.2, "k_arb_r": 7731.4, "camber_f": -0.742, "camber_r": -0.747,
     "J_wheel": 1.7, "R_wheel": 0.344, "width": 1.844, "length": 4.569, "A_front": 2.8,
     **{**_COMMON, "Cw": 0.4}},
    ("A_front", "Cw", "rho_air", "i_steer", "f_roll"),
)

PRESETS: tuple[Preset, ...] = (COMPACT_CAR, STATION_WAGON, SUV)

#: The bundled tyre file of each preset (``tir.bundled(name)``): CommonRoad's tyre with the
#: vertical stiffness of the same CommonRoad vehicle (docs/driving.md, "Bundled tyres").
TYRES: dict[str, str] = {
    COMPACT_CAR.type_name: "commonroad_vehicle2",
    STATION_WAGON.type_name: "commonroad_vehicle1",
    SUV.type_name: "commonroad_vehicle3",
}
