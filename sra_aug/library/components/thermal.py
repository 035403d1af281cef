"""Lumped heat transfer (Modelica.Thermal.HeatTransfer names): ports carry T [K] and Q_flow [W].

Q_flow is positive into the component's port; a source delivering heat to the network has
port.Q_flow = -Q_flow.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components import partials
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import Parameter, Port, Variable, define, register

Heat = "thermal"

PartialElement1D = partials.two_port(DOMAINS[Heat], "PartialElement1D", "temperature difference", "heat flow",
                                     ("port a", "port b"))
PartialOnePort = partials.one_port(DOMAINS[Heat], "One heat port.", "heat port")

HeatCapacitor = register(define(
    "thermal.HeatCapacitor",
    "Lumped thermal mass: C*der(T) = port.Q_flow.",
    extends=(PartialOnePort,),
    parameters=(Parameter("C", "J/K", 1.0, "heat capacity", min=0.0, min_inclusive=False),),
    variables=(Variable("T", "K", "temperature", start=293.15),),
    equations=lambda s: [s.T - s["port.T"], s.C * ex.der(s.T) - s["port.Q_flow"]],
))

ThermalConductor = register(define(
    "thermal.ThermalConductor",
    "Lumped conduction: Q_flow = G*dT.",
    extends=(PartialElement1D,),
    parameters=(Parameter("G", "W/K", 1.0, "thermal conductance", min=0.0),),
    equations=lambda s: [s.Q_flow - s.G * s.dT],
))

ConvectiveConductor = register(define(
    "thermal.ConvectiveConductor",
    "Convective heat transfer with a constant conductance, from a solid (port_a) to a fluid (port_b): "
    "Q_flow = Gc*dT, Gc = heat transfer coefficient*area (MSL's Convection with a constant Gc input).",
    extends=(PartialElement1D,),
    parameters=(Parameter("Gc", "W/K", 1.0, "convective thermal conductance", min=0.0),),
    equations=lambda s: [s.Q_flow - s.Gc * s.dT],
))

Convection = register(define(
    "thermal.Convection",
    "Convective heat transfer from solid to fluid with the conductance given by the signal input Gc [W/K] "
    "(MSL Components.Convection): dT = solid.T - fluid.T, Q_flow = Gc*dT, solid.Q_flow = Q_flow = -fluid.Q_flow.",
    ports=(Port("solid", Heat, "heat port of the solid"), Port("fluid", Heat, "heat port of the fluid"),
           Port("Gc", "signal", "convective thermal conductance [W/K]", causality="input")),
    variables=(
        Variable("dT", "K", "temperature difference solid.T - fluid.T"),
        Variable("Q_flow", "W", "heat flow from solid to fluid"),
    ),
    equations=lambda s: [
        s.dT - (s["solid.T"] - s["fluid.T"]),
        s["solid.Q_flow"] - s.Q_flow,
        s["fluid.Q_flow"] + s.Q_flow,
        s.Q_flow - s.Gc * s.dT,
    ],
))

FixedTemperature = register(define(
    "thermal.FixedTemperature",
    "Port held at the temperature T.",
    extends=(PartialOnePort,),
    parameters=(Parameter("T", "K", 293.15, "fixed temperature", min=0.0),),
    equations=lambda s: [s["port.T"] - s.T],
    tags=("source",),
))

PrescribedTemperature = register(define(
    "thermal.PrescribedTemperature",
    "Port held at the temperature given by the signal input u [K].",
    extends=(PartialOnePort,),
    ports=(Port("u", "signal", "temperature [K]", causality="input"),),
    equations=lambda s: [s["port.T"] - s.u],
    tags=("source",),
))

_HEAT_FLOW_TEMPERATURE = (
    Parameter("T_ref", "K", 293.15, "reference temperature", min=0.0, faultable=False),
    Parameter("alpha", "1/K", 0.0, "temperature coefficient of the heat flow rate", faultable=False),
)


def _delivered(s, q_flow: ex.Expr) -> list:
    """port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref)): Q_flow delivered at T_ref."""
    return [s["port.Q_flow"] + q_flow * (1.0 + s.alpha * (s["port.T"] - s.T_ref))]


FixedHeatFlow = register(define(
    "thermal.FixedHeatFlow",
    "Heat flow Q_flow delivered into the network at T_ref, varying linearly with the port temperature: "
    "port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref)).",
    extends=(PartialOnePort,),
    parameters=(Parameter("Q_flow", "W", 1.0, "delivered heat flow at T_ref"), *_HEAT_FLOW_TEMPERATURE),
    equations=lambda s: _delivered(s, s.Q_flow),
    tags=("source",),
))

PrescribedHeatFlow = register(define(
    "thermal.PrescribedHeatFlow",
    "Heat flow given by the signal input Q_flow [W] delivered into the network at T_ref: "
    "port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref)).",
    extends=(PartialOnePort,),
    ports=(Port("Q_flow", "signal", "delivered heat flow at T_ref [W]", causality="input"),),
    parameters=_HEAT_FLOW_TEMPERATURE,
    equations=lambda s: _delivered(s, s.Q_flow),
    tags=("source",),
))

#: ports of the ThermalCollector (MSL's vector port_a[m] as port_a1 .. port_a8)
COLLECTED = 8

ThermalCollector = register(define(
    "thermal.ThermalCollector",
    f"Collects the heat flows of up to {COLLECTED} ports port_a1 .. port_a{COLLECTED} (MSL's port_a[m]; leave "
    "the unused ones unconnected) into port_b: every port_a at port_b.T, port_b.Q_flow + sum(port_a.Q_flow) = 0.",
    ports=tuple(Port(f"port_a{k}", Heat, f"collected port {k}") for k in range(1, COLLECTED + 1))
    + (Port("port_b", Heat, "collecting port"),),
    equations=lambda s: [s["port_b.Q_flow"] + ex.add(*[s[f"port_a{k}.Q_flow"] for k in range(1, COLLECTED + 1)])]
    + [s[f"port_a{k}.T"] - s["port_b.T"] for k in range(1, COLLECTED + 1)],
))

TemperatureSensor = register(define(
    "thermal.TemperatureSensor",
    "Ideal temperature sensor: y = port.T, no heat flow.",
    extends=(PartialOnePort,),
    ports=(Port("y", "signal", "temperature [K]", causality="output"),),
    equations=lambda s: [s["port.Q_flow"], s.y - s["port.T"]],
    tags=("sensor",),
))

CelsiusTemperatureSensor = register(define(
    "thermal.CelsiusTemperatureSensor",
    "Ideal temperature sensor in degree Celsius (MSL Thermal.HeatTransfer.Celsius.TemperatureSensor): "
    "y = port.T - T_zero (T_zero = 273.15 K, the zero of the Celsius scale), no heat flow.",
    extends=(PartialOnePort,),
    parameters=(Parameter("T_zero", "K", 273.15, "temperature of 0 degC (a constant of the scale)",
                          faultable=False),),
    ports=(Port("y", "signal", "temperature [degC]", causality="output"),),
    equations=lambda s: [s["port.Q_flow"], s.y - (s["port.T"] - s.T_zero)],
    tags=("sensor",),
))

HeatFlowSensor = register(define(
    "thermal.HeatFlowSensor",
    "Ideal heat flow sensor: y = port_a.Q_flow, no temperature drop.",
    ports=(Port("port_a", Heat, "port a"), Port("port_b", Heat, "port b"),
           Port("y", "signal", "heat flow from port_a to port_b [W]", causality="output")),
    equations=lambda s: [
        s["port_a.T"] - s["port_b.T"],
        s["port_a.Q_flow"] + s["port_b.Q_flow"],
        s.y - s["port_a.Q_flow"],
    ],
    tags=("sensor",),
))
