"""What the Modelica reader knows of the MSL, as data: class paths, names, partials, units.

:data:`CLASSES` maps the full path of every MSL v4.0.0 class that has a registry counterpart to
an :class:`MslClass`: the registry type and the names that differ between the two (the MSL name
on the left). :data:`PARTIALS` maps the MSL partial models a user model may extend to the
library partials. :data:`SI_UNITS` is the unit of every ``Modelica.Units.SI`` type (extracted
from MSL's Units.mo). :data:`PACKAGE_IMPORTS` are the imports MSL packages declare for their
nested classes, :data:`CONSTANTS` the ``Modelica.Constants`` the reader evaluates.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field
from importlib import resources


@dataclass(frozen=True)
class Choice:
    """An MSL enumeration parameter that a registry type has as start values: its enumeration,
    its MSL default literal and, for each literal accepted, the fixed start values it means."""

    enumeration: str
    default: str
    starts: dict[str, dict[str, float]]

    def literal_of(self, init: dict) -> str | None:
        """The literal whose start values ``init`` holds (the default first; a literal with none
        where ``init`` gives none of the variables), or None."""
        names = {v for s in self.starts.values() for v in s}
        for literal in (self.default, *self.starts):
            want = self.starts[literal]
            if all(init.get(v) == x for v, x in want.items()) and not (names - set(want)) & set(init):
                return literal
        return None


@dataclass(frozen=True)
class MslClass:
    """How one MSL class maps onto a registry type.

    ``params``/``ports``/``variables``: MSL name -> registry name where they differ.
    ``support``: the MSL connector that a ``useSupport=true`` flag adds. Where the registry type
    has it as a port (and ``useSupport`` as a parameter) it may move; else it may only be
    connected to a Fixed flange at position 0, which is what the type assumes without it. A
    connect to a disabled support (``useSupport=false``) is removed, as Modelica says.
    ``flags``: other structural flags, accepted only with the value given here (the
    behaviour the registry type has). ``fixed``: registry structural parameters this class sets.
    ``derived``: MSL defaults that are another parameter's value times a factor
    (``uMin = -uMax``), applied where the modifiers give the one and not the other.
    ``vectors``: MSL array connectors and parameters -> the registry names of their elements:
    a pattern ``"y{}"`` (element k is the port ``y<k>``: CombiTimeTable's ``y[k]`` are ``y1`` ..
    ``y8``), or a plain name for a one-element array that the registry type has as a scalar
    (KinematicPTP for one axis: ``y[1]`` is ``y``, ``deltaq={1}`` is ``deltaq: 1``).
    ``choices``: MSL enumeration parameters the registry type does not have, as the fixed start
    values each accepted literal means (:class:`Choice`): Integrator's ``initType=InitialState``
    (its default) is ``init: {x: 0}``; a literal not listed is refused.
    """

    type: str
    params: dict[str, str] = field(default_factory=dict)
    ports: dict[str, str] = field(default_factory=dict)
    variables: dict[str, str] = field(default_factory=dict)
    support: str | None = None
    flags: dict[str, object] = field(default_factory=dict)
    fixed: dict[str, object] = field(default_factory=dict)
    derived: dict[str, tuple[str, float]] = field(default_factory=dict)
    vectors: dict[str, str] = field(default_factory=dict)
    choices: dict[str, Choice] = field(default_factory=dict)

    def element(self, name: str, k: int) -> str | None:
        """The registry name of element ``k`` (1-based) of the MSL array ``name``; None where
        the registry type has no such element."""
        pattern = self.vectors.get(name)
        if pattern is None or k < 1:
            return None
        if "{}" in pattern:
            return pattern.format(k)
        return pattern if k == 1 else None


_EA = "Modelica.Electrical.Analog."
_ROT = "Modelica.Mechanics.Rotational."
_TR = "Modelica.Mechanics.Translational."
_HT = "Modelica.Thermal.HeatTransfer."
_BL = "Modelica.Blocks."
_NO_HEAT = {"useHeatPort": False}

CLASSES: dict[str, MslClass] = {
    _EA + "Basic.Ground": MslClass("electrical.Ground"),
    _EA + "Basic.Resistor": MslClass("electrical.Resistor"),
    _EA + "Basic.Conductor": MslClass("electrical.Conductor"),
    _EA + "Basic.HeatingResistor": MslClass("electrical.HeatingResistor"),
    _EA + "Basic.VariableResistor": MslClass("electrical.VariableResistor"),
    _EA + "Basic.VariableConductor": MslClass("electrical.VariableConductor"),
    _EA + "Examples.Utilities.NonlinearResistor": MslClass("electrical.NonlinearResistor"),
    _EA + "Basic.Capacitor": MslClass("electrical.Capacitor"),
    _EA + "Basic.Inductor": MslClass("electrical.Inductor"),
    _EA + "Basic.EMF": MslClass("electrical.EMF", support="support"),
    _EA + "Ideal.IdealDiode": MslClass("electrical.IdealDiode"),
    _EA + "Ideal.IdealClosingSwitch": MslClass("electrical.IdealClosingSwitch"),
    _EA + "Ideal.IdealOpeningSwitch": MslClass("electrical.IdealOpeningSwitch"),
    _EA + "Semiconductors.Diode": MslClass("electrical.Diode", fixed={"ideal": False}),
    _EA + "Semiconductors.HeatingDiode": MslClass("electrical.HeatingDiode"),
    _EA + "Sources.ConstantVoltage": MslClass("electrical.ConstantVoltage"),
    _EA + "Sources.ConstantCurrent": MslClass("electrical.ConstantCurrent"),
    _EA + "Sources.StepVoltage": MslClass("electrical.StepVoltage", params={"startTime": "t_start"}),
    _EA + "Sources.SineVoltage": MslClass("electrical.SineVoltage", params={"startTime": "t_start"}),
    _EA + "Sources.SignalVoltage": MslClass("electrical.SignalVoltage", ports={"v": "u"}),
    _EA + "Sources.SignalCurrent": MslClass("electrical.SignalCurrent", ports={"i": "u"}),
    _EA + "Sensors.VoltageSensor": MslClass("electrical.VoltageSensor", ports={"v": "y"}),
    _EA + "Sensors.CurrentSensor": MslClass("electrical.CurrentSensor", ports={"i": "y"}),
    _ROT + "Components.Fixed": MslClass("rotational.Fixed"),
    _ROT + "Components.Inertia": MslClass("rotational.Inertia"),
    _ROT + "Components.Spring": MslClass("rotational.Spring"),
    _ROT + "Components.Damper": MslClass("rotational.Damper", flags=_NO_HEAT),
    _ROT + "Components.SpringDamper": MslClass("rotational.SpringDamper", flags=_NO_HEAT),
    _ROT + "Components.IdealGear": MslClass("rotational.IdealGear", support="support"),
    _ROT + "Components.BearingFriction": MslClass("rotational.BearingFriction", support="support"),
    _ROT + "Components.Brake": MslClass("rotational.Brake", flags=_NO_HEAT, support="support"),
    _ROT + "Components.Clutch": MslClass("rotational.Clutch", flags=_NO_HEAT),
    _ROT + "Components.IdealRollingWheel": MslClass(
        "rotational.IdealRollingWheel", ports={"flangeR": "flange_a", "flangeT": "flange_b"}),
    _ROT + "Sources.Torque": MslClass("rotational.Torque", ports={"tau": "u"}, support="support"),
    _ROT + "Sources.ConstantTorque": MslClass("rotational.ConstantTorque", params={"tau_constant": "tau"},
                                              support="support"),
    _ROT + "Sources.TorqueStep": MslClass(
        "rotational.StepTorque", params={"stepTorque": "tau", "offsetTorque": "offset", "startTime": "t_start"},
        support="support"),
    _ROT + "Sources.Position": MslClass("rotational.Position", support="support"),
    _ROT + "Sources.Speed": MslClass("rotational.Speed", support="support"),
    _ROT + "Sources.Accelerate": MslClass("rotational.Accelerate", support="support"),
    _ROT + "Sources.QuadraticSpeedDependentTorque": MslClass("rotational.QuadraticSpeedDependentTorque",
                                                             support="support"),
    _ROT + "Sensors.MultiSensor": MslClass("rotational.MultiSensor"),
    _ROT + "Sensors.AngleSensor": MslClass("rotational.AngleSensor", ports={"phi": "y"}),
    _ROT + "Sensors.SpeedSensor": MslClass("rotational.SpeedSensor", ports={"w": "y"}),
    _ROT + "Sensors.TorqueSensor": MslClass("rotational.TorqueSensor", ports={"tau": "y"}),
    _TR + "Components.Fixed": MslClass("translational.Fixed"),
    _TR + "Components.Mass": MslClass("translational.Mass"),
    _TR + "Components.Spring": MslClass("translational.Spring"),
    _TR + "Components.Damper": MslClass("translational.Damper", flags=_NO_HEAT),
    _TR + "Components.SpringDamper": MslClass("translational.SpringDamper", flags=_NO_HEAT),
    _TR + "Components.ElastoGap": MslClass("translational.ElastoGap", flags=_NO_HEAT),
    _TR + "Components.Rod": MslClass("translational.Rod"),
    _TR + "Components.Brake": MslClass("translational.Brake", flags=_NO_HEAT, support="support"),
    _TR + "Components.SupportFriction": MslClass("translational.SupportFriction", flags=_NO_HEAT,
                                                 support="support"),
    _TR + "Sources.Position": MslClass("translational.Position", support="support"),
    _TR + "Sources.Speed": MslClass("translational.Speed", support="support"),
    _TR + "Sources.Accelerate": MslClass("translational.Accelerate", support="support"),
    _TR + "Sources.QuadraticSpeedDependentForce": MslClass("translational.QuadraticSpeedDependentForce",
                                                           support="support"),
    _TR + "Sensors.MultiSensor": MslClass("translational.MultiSensor"),
    _TR + "Sensors.AccSensor": MslClass("translational.AccSensor", ports={"a": "y"}),
    _TR + "Sensors.RelPositionSensor": MslClass("translational.RelPositionSensor", ports={"s_rel": "y"}),
    _TR + "Sensors.RelSpeedSensor": MslClass("translational.RelSpeedSensor", ports={"v_rel": "y"}),
    _TR + "Sources.Force": MslClass("translational.Force", ports={"f": "u"}, support="support"),
    _TR + "Sources.ConstantForce": MslClass("translational.ConstantForce", params={"f_constant": "F"},
                                            support="support"),
    _TR + "Sources.ForceStep": MslClass(
        "translational.StepForce", params={"stepForce": "F", "offsetForce": "offset", "startTime": "t_start"},
        support="support"),
    _TR + "Sensors.PositionSensor": MslClass("translational.PositionSensor", ports={"s": "y"}),
    _TR + "Sensors.SpeedSensor": MslClass("translational.SpeedSensor", ports={"v": "y"}),
    _TR + "Sensors.ForceSensor": MslClass("translational.ForceSensor", ports={"f": "y"}),
    _ROT + "Components.OneWayClutch": MslClass("rotational.OneWayClutch", flags=_NO_HEAT),
    _TR + "Components.MassWithStopAndFriction": MslClass("translational.MassWithStopAndFriction", flags=_NO_HEAT),
    _HT + "Components.HeatCapacitor": MslClass("thermal.HeatCapacitor"),
    _HT + "Components.ThermalConductor": MslClass("thermal.ThermalConductor"),
    _HT + "Components.Convection": MslClass("thermal.Convection"),
    _HT + "Components.Convection": MslClass("thermal.Convection"),
    _HT + "Sources.FixedTemperature": MslClass("thermal.FixedTemperature"),
    _HT + "Sources.FixedHeatFlow": MslClass("thermal.FixedHeatFlow"),
    _HT + "Sources.PrescribedTemperature": MslClass("thermal.PrescribedTemperature", ports={"T": "u"}),
    _HT + "Sources.PrescribedHeatFlow": MslClass("thermal.PrescribedHeatFlow"),
    _HT + "Sensors.TemperatureSensor": MslClass("thermal.TemperatureSensor", ports={"T": "y"}),
    _HT + "Celsius.TemperatureSensor": MslClass("thermal.CelsiusTemperatureSensor", ports={"T": "y"}),
    _HT + "Sensors.HeatFlowSensor": MslClass("thermal.HeatFlowSensor", ports={"Q_flow": "y"}),
    _BL + "Sources.Constant": MslClass("signal.Constant"),
    _BL + "Sources.Step": MslClass("signal.Step", params={"startTime": "start_time"}),
    _BL + "Sources.Ramp": MslClass("signal.Ramp", params={"startTime": "start_time"}),
    _BL + "Sources.Sine": MslClass("signal.Sine", params={"startTime": "start_time"}),
    _BL + "Math.Gain": MslClass("signal.Gain"),
    _BL + "Math.Add": MslClass("signal.Add"),
    _BL + "Math.Feedback": MslClass("signal.Feedback"),
    _BL + "Math.Product": MslClass("signal.Product"),
    _BL + "Math.Division": MslClass("signal.Division"),
    _BL + "Math.Abs": MslClass("signal.Abs"),
    _BL + "Continuous.FirstOrder": MslClass("signal.FirstOrder"),
    _BL + "Continuous.LimPID": MslClass("signal.LimPID", derived={"yMin": ("yMax", -1.0)}),
    _BL + "Sources.CombiTimeTable": MslClass("signal.CombiTimeTable", vectors={"y": "y{}"},
                                             derived={"shiftTime": ("startTime", 1.0)}),
    _BL + "Sources.TimeTable": MslClass("signal.TimeTable", derived={"shiftTime": ("startTime", 1.0)}),
    _BL + "Sources.KinematicPTP": MslClass(
        "signal.KinematicPTP", vectors={n: n for n in ("y", "deltaq", "qd_max", "qdd_max")}),
    _BL + "Sources.BooleanStep": MslClass("signal.BooleanStep"),
    _BL + "Sources.BooleanPulse": MslClass("signal.BooleanPulse"),
    _BL + "Logical.Not": MslClass("signal.Not"),
    _BL + "Logical.And": MslClass("signal.And"),
    _BL + "Logical.Or": MslClass("signal.Or"),
    _BL + "Logical.Greater": MslClass("signal.Greater"),
    _BL + "Logical.Less": MslClass("signal.Less"),
    _BL + "Logical.OnOffController": MslClass("signal.OnOffController"),
    # MSL's y = y_start at the start (InitialState, InitialOutput) is x = 0; NoInit leaves x's start 0 free
    _BL + "Continuous.Integrator": MslClass("signal.Integrator", choices={"initType": Choice(
        _BL + "Types.Init", "InitialState", {"InitialState": {"x": 0.0}, "InitialOutput": {"x": 0.0}, "NoInit": {}})}),
    _BL + "Continuous.PI": MslClass("signal.PI"),
    _BL + "Nonlinear.Limiter": MslClass("signal.Limiter", derived={"uMin": ("uMax", -1.0)}),
    _BL + "Nonlinear.DeadZone": MslClass("signal.DeadZone", derived={"uMin": ("uMax", -1.0)}),
}

#: MSL partial models a user model may extend -> the library partial it becomes.
PARTIALS: dict[str, str] = {
    _EA + "Interfaces.OnePort": "electrical.OnePort",
    _EA + "Interfaces.TwoPin": "electrical.TwoPin",
    _ROT + "Interfaces.PartialTwoFlanges": "rotational.PartialTwoFlanges",
    _ROT + "Interfaces.PartialCompliant": "rotational.PartialCompliant",
    _ROT + "Interfaces.PartialCompliantWithRelativeStates": "rotational.PartialCompliantWithRelativeStates",
    _TR + "Interfaces.PartialTwoFlanges": "translational.PartialTwoFlanges",
    _TR + "Interfaces.PartialCompliant": "translational.PartialCompliant",
    _TR + "Interfaces.PartialCompliantWithRelativeStates": "translational.PartialCompliantWithRelativeStates",
    _HT + "Interfaces.Element1D": "thermal.PartialElement1D",
    _BL + "Interfaces.SISO": "signal.SISO",
    _BL + "Interfaces.SO": "signal.SO",
    _BL + "Interfaces.SI2SO": "signal.SI2SO",
}

#: MSL connector classes a composed model may declare as its own connectors -> their domain.
CONNECTORS: dict[str, str] = {
    **{_ROT + f"Interfaces.{n}": "rotational" for n in ("Flange_a", "Flange_b", "Support")},
    **{_TR + f"Interfaces.{n}": "translational" for n in ("Flange_a", "Flange_b", "Support")},
    **{_EA + f"Interfaces.{n}": "electrical" for n in ("Pin", "PositivePin", "NegativePin")},
    **{_HT + f"Interfaces.{n}": "thermal" for n in ("HeatPort", "HeatPort_a", "HeatPort_b")},
    **{_BL + f"Interfaces.{n}": "signal" for n in ("RealInput", "RealOutput")},
}

#: MSL enumeration types whose literals a modifier may give for a registry choice parameter of
#: the same name (``initType=Modelica.Blocks.Types.Init.SteadyState`` -> ``initType: SteadyState``).
ENUMERATIONS: dict[str, tuple[str, ...]] = {
    _BL + "Types.Init": ("NoInit", "SteadyState", "InitialState", "InitialOutput"),
    _BL + "Types.SimpleController": ("P", "PI", "PD", "PID"),
    _BL + "Types.Smoothness": ("LinearSegments", "ContinuousDerivative", "ConstantSegments",
                               "MonotoneContinuousDerivative1", "MonotoneContinuousDerivative2",
                               "ModifiedContinuousDerivative"),
    _BL + "Types.Extrapolation": ("HoldLastPoint", "LastTwoPoints", "Periodic", "NoExtrapolation"),
}

#: Extends clauses that carry no model content (icons), accepted and ignored.
ICON_PREFIX = "Modelica.Icons."

#: Imports declared by MSL packages, visible in their nested classes: short name -> full path.
PACKAGE_IMPORTS: dict[str, dict[str, str]] = {
    "Modelica.Mechanics": {"SI": "Modelica.Units.SI"},
    "Modelica.Thermal": {"SI": "Modelica.Units.SI"},
    "Modelica.Electrical": {"SI": "Modelica.Units.SI"},
    "Modelica.Blocks": {"SI": "Modelica.Units.SI"},
}

#: Modelica.Constants the reader evaluates: (value, unit); pi and e carry no unit, as in MSL.
CONSTANTS: dict[str, tuple[float, str]] = {
    "Modelica.Constants.pi": (math.pi, ""),
    "Modelica.Constants.e": (math.e, ""),
    "Modelica.Constants.g_n": (9.80665, "m/s2"),
}

SI_PACKAGE = "Modelica.Units.SI"
#: Unit of every Modelica.Units.SI type (name -> unit text), extracted from MSL v4.0.0 Units.mo.
SI_UNITS: dict[str, str] = json.loads((resources.files(__package__) / "si_units.json").read_text("utf-8"))


@functools.cache
def known_prefixes() -> frozenset[str]:
    """Every MSL package path the reader knows (for name lookup relative to ``within``)."""
    from sra_aug.netlist.modelica.msl_functions import FUNCTIONS

    out: set[str] = set()
    literals = [f"{enum}.{lit}" for enum, names in ENUMERATIONS.items() for lit in names]
    for name in [*CLASSES, *PARTIALS, *CONNECTORS, *CONSTANTS, *FUNCTIONS, *literals, SI_PACKAGE + ".X",
                 ICON_PREFIX + "X"]:
        parts = name.split(".")
        out.update(".".join(parts[:k]) for k in range(1, len(parts) + 1))
    return frozenset(out)
