"""What maps to what between SSP and our netlist: namespaces, annotation types, the type table.

A component keeps its library type in an annotation of ours (``org.sra-aug.component``), which
other tools ignore. A component written by another tool has no such annotation; its ``source``
then names the implementation, and :data:`MSL_CLASSES` maps Modelica Standard Library class
paths (as ``modelica://`` URIs or as the stem of an FMU file exported from that class) to our
library types. Anything else cannot be mapped and is an error naming the component and line.
"""

from __future__ import annotations

import posixpath
from urllib.parse import unquote, urlsplit

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
SRA_NS = "https://sra-aug.org/ssp/1"
NSMAP = {"ssd": SSD_NS, "ssc": SSC_NS, "ssv": SSV_NS, "sra": SRA_NS}

VERSIONS = ("1.0", "2.0")

#: Annotation types of ours (``ssc:Annotation type=...``); each holds one element in SRA_NS.
ANNOTATION_PREFIX = "org.sra-aug"
ANN_MODEL = "org.sra-aug.model"          # on the root: outputs, experiment, faults, requirements, changes
ANN_COMPONENT = "org.sra-aug.component"  # on a component: its library type
ANN_SUBSYSTEM = "org.sra-aug.subsystem"  # on a component that stands for an included model file
ANN_PORT = "org.sra-aug.port"            # on a connector: domain of a physical port
ANN_WRITTEN = "org.sra-aug.written"      # on a parameter: the value as written ("2k", "1.0e3 Ohm")
ANN_TABLE = "org.sra-aug.table"          # on a parameter: its string value is a table or list as JSON

#: Top-level sections of ours kept in the model annotation (SSP has no counterpart).
MODEL_SECTIONS = ("types", "outputs", "experiment", "faults", "requirements", "changes")

#: Component ``type`` attributes (MIME types) we write.
COMPONENT_MIME = "application/x-sra-component"
SUBSYSTEM_MIME = "application/x-sra-model"

#: Modelica Standard Library class -> our library type (names after the MSL, see docs/ssp.md).
_MSL = {
    "Modelica.Electrical.Analog": {
        "Basic.Resistor": "electrical.Resistor", "Basic.Capacitor": "electrical.Capacitor",
        "Basic.Inductor": "electrical.Inductor", "Basic.Ground": "electrical.Ground",
        "Basic.EMF": "electrical.EMF", "Ideal.IdealDiode": "electrical.Diode",
        "Ideal.IdealClosingSwitch": "electrical.Switch",
        "Sources.ConstantVoltage": "electrical.ConstantVoltage", "Sources.StepVoltage": "electrical.StepVoltage",
        "Sources.SineVoltage": "electrical.SineVoltage", "Sources.SignalVoltage": "electrical.SignalVoltage",
        "Sources.ConstantCurrent": "electrical.ConstantCurrent", "Sources.SignalCurrent": "electrical.SignalCurrent",
        "Sensors.VoltageSensor": "electrical.VoltageSensor", "Sensors.CurrentSensor": "electrical.CurrentSensor",
    },
    "Modelica.Mechanics.Translational": {
        "Components.Fixed": "translational.Fixed", "Components.Mass": "translational.Mass",
        "Components.Spring": "translational.Spring", "Components.Damper": "translational.Damper",
        "Components.SpringDamper": "translational.SpringDamper", "Components.ElastoGap": "translational.ElastoGap",
        "Sources.Force": "translational.Force", "Sources.ConstantForce": "translational.ConstantForce",
        "Sources.ForceStep": "translational.StepForce", "Sensors.ForceSensor": "translational.ForceSensor",
        "Sensors.PositionSensor": "translational.PositionSensor", "Sensors.SpeedSensor": "translational.SpeedSensor",
    },
    "Modelica.Mechanics.Rotational": {
        "Components.Fixed": "rotational.Fixed", "Components.Inertia": "rotational.Inertia",
        "Components.Spring": "rotational.Spring", "Components.Damper": "rotational.Damper",
        "Components.SpringDamper": "rotational.SpringDamper", "Components.IdealGear": "rotational.IdealGear",
        "Components.IdealRollingWheel": "rotational.IdealRollingWheel", "Components.Brake": "rotational.Brake",
        "Sources.Torque": "rotational.Torque", "Sources.ConstantTorque": "rotational.ConstantTorque",
        "Sources.TorqueStep": "rotational.StepTorque", "Sensors.AngleSensor": "rotational.AngleSensor",
        "Sensors.SpeedSensor": "rotational.SpeedSensor", "Sensors.TorqueSensor": "rotational.TorqueSensor",
    },
    "Modelica.Thermal.HeatTransfer": {
        "Components.HeatCapacitor": "thermal.HeatCapacitor", "Components.ThermalConductor": "thermal.ThermalConductor",
        "Components.Convection": "thermal.Convection", "Sources.FixedTemperature": "thermal.FixedTemperature",
        "Sources.PrescribedTemperature": "thermal.PrescribedTemperature", "Sources.FixedHeatFlow": "thermal.FixedHeatFlow",
        "Sources.PrescribedHeatFlow": "thermal.PrescribedHeatFlow",
        "Sensors.TemperatureSensor": "thermal.TemperatureSensor", "Sensors.HeatFlowSensor": "thermal.HeatFlowSensor",
    },
    "Modelica.Blocks": {
        "Sources.Constant": "signal.Constant", "Sources.Step": "signal.Step", "Sources.Ramp": "signal.Ramp",
        "Sources.Sine": "signal.Sine", "Sources.Pulse": "signal.Pulse", "Sources.TimeTable": "signal.TimeTable",
        "Math.Gain": "signal.Gain", "Math.Add": "signal.Add", "Math.Feedback": "signal.Feedback",
        "Math.Product": "signal.Product", "Continuous.Integrator": "signal.Integrator",
        "Continuous.FirstOrder": "signal.FirstOrder", "Continuous.PI": "signal.PI", "Continuous.PID": "signal.PID",
        "Nonlinear.Limiter": "signal.Limiter", "Nonlinear.DeadZone": "signal.DeadZone",
        "Logical.Hysteresis": "signal.Hysteresis", "Logical.Switch": "signal.Switch",
        "Tables.CombiTable1Ds": "signal.Table1D",
    },
}

MSL_CLASSES: dict[str, str] = {f"{pkg}.{cls}": ours for pkg, table in _MSL.items() for cls, ours in table.items()}

#: The inverse: the MSL class we name in ``source`` when writing (first entry wins).
MSL_OF_TYPE: dict[str, str] = {}
for _cls, _ours in MSL_CLASSES.items():
    MSL_OF_TYPE.setdefault(_ours, _cls)


def source_uri(type_name: str) -> str:
    """The ``source`` URI written for a library type: its MSL class, else our own scheme."""
    cls = MSL_OF_TYPE.get(type_name)
    return f"modelica://{cls}" if cls else f"sra-aug:{type_name}"


def type_of_source(source: str) -> str | None:
    """Our library type for a component ``source``, or None if the table has no entry.

    ``modelica://Modelica.Blocks.Math.Gain``, ``resources/Modelica.Blocks.Math.Gain.fmu`` and our
    own ``sra-aug:signal.Gain`` are understood.
    """
    parts = urlsplit(source)
    if parts.scheme == "sra-aug":
        return unquote(parts.path) or None
    if parts.scheme == "modelica":
        cls = unquote(parts.netloc + parts.path).strip("/")
    else:
        stem = posixpath.basename(unquote(parts.path))
        cls = stem[:-4] if stem.lower().endswith(".fmu") else stem
    return MSL_CLASSES.get(cls)
