"""Vehicle parameter sets for the compact car, station wagon and SUV types.

Each set is in SI units and names the source of its figures. The body, mass and inertia figures
come from the CommonRoad vehicle models (M. Althoff, M. Koschi, S. Manzinger, "CommonRoad:
Composable benchmarks for motion planning on roads", IEEE IV 2017; vehicle parameter files
``parameters_vehicle1..3``, derived from US DOT vehicle dynamics data), converted from US units.
Figures that the source lacks are marked as assumed in ``assumed``.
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
    "CommonRoad parameters_vehicle2 (BMW 320i): MASS, IZZ, LENA, LENB, TRWF, HCG, I_y_w, R_w, l, w",
    {"m": 1093.3, "Iz": 1791.6, "a": 1.156, "b": 1.422, "track": 1.387, "h_cg": 0.575,
     "J_wheel": 1.7, "R_wheel": 0.344, "width": 1.610, "length": 4.508, "A_front": 2.0, **_COMMON},
    ("A_front", "Cw", "rho_air", "i_steer", "f_roll"),
)

STATION_WAGON = Preset(
    "driving.StationWagon",
    "station wagon (Ford Escort, CommonRoad vehicle 1)",
    "CommonRoad parameters_vehicle1 (Ford Escort): MASS, IZZ, LENA, LENB, HCG, I_y_w, R_w, l, w",
    {"m": 1225.9, "Iz": 1538.9, "a": 0.884, "b": 1.509, "track": 1.44, "h_cg": 0.557,
     "J_wheel": 1.7, "R_wheel": 0.344, "width": 1.674, "length": 4.298, "A_front": 2.1, **_COMMON},
    ("track", "A_front", "Cw", "rho_air", "i_steer", "f_roll"),
)

SUV = Preset(
    "driving.SUV",
    "SUV / van (VW Vanagon, CommonRoad vehicle 3)",
    "CommonRoad parameters_vehicle3 (VW Vanagon): MASS, IZZ, LENA, LENB, TRWF, HCG, I_y_w, R_w, l, w",
    {"m": 1478.9, "Iz": 2473.1, "a": 1.151, "b": 1.321, "track": 1.574, "h_cg": 0.748,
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
