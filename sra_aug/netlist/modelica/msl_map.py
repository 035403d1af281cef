"""The MSL class map: which Modelica Standard Library (v4.0.0) class a library type is, and the
MSL names of its parameters, ports and variables where they differ from the library's.

Only types whose equations are those of the MSL class are listed (checked against the MSL
sources): the writer instantiates these classes, and writes every other type as a generated
model of its own equations. The table is data, one row per type, meant to be shared with the
reader (see docs/modelica.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class MslClass:
    """One MSL class: its full path and the library-to-MSL renames of local names."""

    path: str
    renames: dict[str, str] = field(default_factory=dict)

    def name(self, local: str) -> str:
        """The MSL name of a parameter, port or variable (``u`` -> ``tau``; ``p.v`` stays)."""
        head, dot, rest = local.partition(".")
        return self.renames.get(head, head) + dot + rest


_E = "Modelica.Electrical.Analog."
_T = "Modelica.Mechanics.Translational."
_R = "Modelica.Mechanics.Rotational."
_H = "Modelica.Thermal.HeatTransfer."
_B = "Modelica.Blocks."

MSL_CLASSES: dict[str, MslClass] = {
    "electrical.Resistor": MslClass(_E + "Basic.Resistor"),
    "electrical.Capacitor": MslClass(_E + "Basic.Capacitor"),
    "electrical.Inductor": MslClass(_E + "Basic.Inductor"),
    "electrical.Ground": MslClass(_E + "Basic.Ground"),
    "electrical.ConstantVoltage": MslClass(_E + "Sources.ConstantVoltage"),
    "electrical.StepVoltage": MslClass(_E + "Sources.StepVoltage", {"t_start": "startTime"}),
    "translational.Mass": MslClass(_T + "Components.Mass"),
    "translational.Spring": MslClass(_T + "Components.Spring"),
    "translational.Damper": MslClass(_T + "Components.Damper"),
    "translational.Fixed": MslClass(_T + "Components.Fixed"),
    "translational.Force": MslClass(_T + "Sources.Force", {"u": "f"}),
    "translational.ForceSensor": MslClass(_T + "Sensors.ForceSensor", {"y": "f"}),
    "rotational.Inertia": MslClass(_R + "Components.Inertia"),
    "rotational.Spring": MslClass(_R + "Components.Spring"),
    "rotational.Damper": MslClass(_R + "Components.Damper"),
    "rotational.Fixed": MslClass(_R + "Components.Fixed"),
    "rotational.Torque": MslClass(_R + "Sources.Torque", {"u": "tau"}),
    "thermal.HeatCapacitor": MslClass(_H + "Components.HeatCapacitor"),
    "thermal.ThermalConductor": MslClass(_H + "Components.ThermalConductor"),
    "thermal.FixedTemperature": MslClass(_H + "Sources.FixedTemperature"),
    "signal.Constant": MslClass(_B + "Sources.Constant"),
    "signal.Step": MslClass(_B + "Sources.Step", {"start_time": "startTime"}),
    "signal.Gain": MslClass(_B + "Math.Gain"),
    "signal.Add": MslClass(_B + "Math.Add"),
}


def msl_class(type_name: str) -> MslClass | None:
    """The MSL class of a library type, or None when the writer generates a model for it."""
    return MSL_CLASSES.get(type_name)
