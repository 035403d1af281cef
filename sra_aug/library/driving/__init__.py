"""The Driving Maneuvers library: two-track vehicles, tyres, drivers, ISO tracks and cone checks.

Importing this package registers the component types ``driving.CompactCar``,
``driving.StationWagon``, ``driving.SUV``, ``driving.Driver``, ``driving.PurePursuitDriver``,
``driving.Powertrain`` and ``driving.ConeCheck``.
"""

from sra_aug.library.driving import checks, driver, powertrain, vehicle  # noqa: F401  (registers types)
