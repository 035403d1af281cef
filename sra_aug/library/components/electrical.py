"""Analog electrical components (Modelica.Electrical.Analog names): pins p, n; v = p.v - n.v."""

from __future__ import annotations

import math

from sra_aug import expr as ex
from sra_aug.library.types import Parameter, Port, Variable, define, register

Pin = "electrical"

TwoPin = define(
    "electrical.TwoPin",
    "Two pins p and n with the voltage drop v = p.v - n.v.",
    ports=(Port("p", Pin, "positive pin"), Port("n", Pin, "negative pin")),
    variables=(Variable("v", "V", "voltage drop p.v - n.v"),),
    equations=lambda s: [s.v - (s["p.v"] - s["n.v"])],
    abstract=True,
)

OnePort = define(
    "electrical.OnePort",
    "Two pins with the current i flowing from p through the component to n.",
    extends=(TwoPin,),
    variables=(Variable("i", "A", "current from p to n"),),
    equations=lambda s: [s["p.i"] + s["n.i"], s.i - s["p.i"]],
    abstract=True,
)

_HEAT_PORT = dict(
    ports=(Port("heatPort", "thermal", "conditional heat port (used with useHeatPort = true)", conditional=True),),
    variables=(
        Variable("LossPower", "W", "loss power v*i leaving the component through heatPort"),
        Variable("T_heatPort", "K", "temperature of the device", start=293.15),
    ),
    abstract=True,
)
_USE_HEAT_PORT = Parameter("useHeatPort", "", False, "true: the loss power leaves through heatPort",
                           faultable=False, kind="bool")


def heat_port(s, fixed: ex.Expr, used: bool | None = None) -> list:
    """The equations of MSL's ConditionalHeatPort: LossPower = v*i; the device temperature is the
    port's (``used``, by default the instance's useHeatPort) and the loss leaves through it, or the
    device sits at ``fixed`` and so does its unused port (leave that unconnected)."""
    eqs = [s.LossPower - s.v * s.i]
    if s.param("useHeatPort") if used is None else used:
        return eqs + [s.T_heatPort - s["heatPort.T"], s["heatPort.Q_flow"] + s.LossPower]
    return eqs + [s.T_heatPort - fixed, s["heatPort.T"] - fixed]


ConditionalHeatPort = define(
    "electrical.ConditionalHeatPort",
    "MSL's conditional heat port: with useHeatPort = true the loss power LossPower = v*i leaves through the "
    "thermal port heatPort (heatPort.Q_flow = -LossPower) and the device temperature T_heatPort is the port's; "
    "with false the port is unused (leave it unconnected) and the device is at the fixed temperature T.",
    parameters=(_USE_HEAT_PORT,
                Parameter("T", "K", 293.15, "device temperature without a heat port", min=0.0, faultable=False)),
    equations=lambda s: heat_port(s, s.T),
    **_HEAT_PORT,
)

TemperatureDependent = define(
    "electrical.TemperatureDependent",
    "A linear element with a reference temperature T_ref and a linear temperature coefficient alpha; the "
    "conditional heat port of ConditionalHeatPort with the device at T_ref without it (MSL: T = T_ref).",
    parameters=(
        _USE_HEAT_PORT,
        Parameter("T_ref", "K", 300.15, "reference temperature", min=0.0, faultable=False),
        Parameter("alpha", "1/K", 0.0, "linear temperature coefficient", faultable=False),
    ),
    equations=lambda s: heat_port(s, s.T_ref),
    **_HEAT_PORT,
)


#: equations of the heat-port partials: a fault counterpart keeps them outside the wrapped law
HEAT_PORT_FNS = ConditionalHeatPort.equation_fns + TemperatureDependent.equation_fns


def _warming(s) -> ex.Expr:
    """1 + alpha*(T_heatPort - T_ref): the factor of a resistance (the divisor of a conductance)."""
    return 1.0 + s.alpha * (s.T_heatPort - s.T_ref)


Resistor = register(define(
    "electrical.Resistor",
    "Ideal linear resistor: v = R_actual*i, R_actual = R*(1 + alpha*(T_heatPort - T_ref)); with "
    "useHeatPort = true the loss power v*i heats the thermal port heatPort and T_heatPort is its temperature.",
    extends=(OnePort, TemperatureDependent),
    parameters=(Parameter("R", "Ohm", 1.0, "resistance at T_ref", min=0.0),),
    equations=lambda s: [s.v - s.R * _warming(s) * s.i],
))

Conductor = register(define(
    "electrical.Conductor",
    "Ideal linear conductor: i = G_actual*v, G_actual = G/(1 + alpha*(T_heatPort - T_ref)); optional heat port "
    "as the Resistor's.",
    extends=(OnePort, TemperatureDependent),
    parameters=(Parameter("G", "S", 1.0, "conductance at T_ref", min=0.0),),
    equations=lambda s: [s.i * _warming(s) - s.G * s.v],
))

VariableResistor = register(define(
    "electrical.VariableResistor",
    "Linear resistor with the resistance given by the signal input R [Ohm]: v = R*(1 + alpha*(T_heatPort - "
    "T_ref))*i (R must stay >= 0); optional heat port as the Resistor's.",
    extends=(OnePort, TemperatureDependent),
    ports=(Port("R", "signal", "resistance at T_ref [Ohm]", causality="input"),),
    equations=lambda s: [s.v - s.R * _warming(s) * s.i],
))

VariableConductor = register(define(
    "electrical.VariableConductor",
    "Linear conductor with the conductance given by the signal input G [S]: i = G/(1 + alpha*(T_heatPort - "
    "T_ref))*v (G must stay >= 0); optional heat port as the Resistor's.",
    extends=(OnePort, TemperatureDependent),
    ports=(Port("G", "signal", "conductance at T_ref [S]", causality="input"),),
    equations=lambda s: [s.i * _warming(s) - s.G * s.v],
))

HeatingResistor = register(define(
    "electrical.HeatingResistor",
    "Temperature-dependent resistor whose loss power heats its thermal port heatPort (MSL 3 "
    "Basic.HeatingResistor; the MSL 4 Resistor with useHeatPort = true): v = R_ref*(1 + alpha*(heatPort.T - "
    "T_ref))*i, heatPort.Q_flow = -v*i.",
    extends=(OnePort,),
    ports=(Port("heatPort", "thermal", "heat port: receives the loss power"),),
    parameters=(
        Parameter("R_ref", "Ohm", 1.0, "resistance at T_ref", min=0.0),
        Parameter("T_ref", "K", 300.15, "reference temperature", min=0.0, faultable=False),
        Parameter("alpha", "1/K", 0.0, "linear temperature coefficient", faultable=False),
    ),
    variables=(Variable("R", "Ohm", "actual resistance"), Variable("LossPower", "W", "loss power v*i")),
    equations=lambda s: [
        s.R - s.R_ref * (1.0 + s.alpha * (s["heatPort.T"] - s.T_ref)),
        s.v - s.R * s.i,
        s.LossPower - s.v * s.i,
        s["heatPort.Q_flow"] + s.LossPower,
    ],
))


def _chua(s) -> list:
    inner = s.Ga * s.v
    above = s.Gb * (s.v - s.Ve) + s.Ga * s.Ve
    below = s.Gb * (s.v + s.Ve) - s.Ga * s.Ve
    return [s.i - ex.ifelse(ex.rel(">", -s.Ve, s.v), below, ex.ifelse(ex.rel(">", s.v, s.Ve), above, inner))]


NonlinearResistor = register(define(
    "electrical.NonlinearResistor",
    "Chua's piecewise-linear resistor (MSL Examples.Utilities.NonlinearResistor): i = Ga*v for |v| <= Ve, "
    "Gb*(v - Ve) + Ga*Ve above, Gb*(v + Ve) - Ga*Ve below.",
    extends=(OnePort,),
    parameters=(
        Parameter("Ga", "S", -0.757576e-3, "conductance in the inner voltage range"),
        Parameter("Gb", "S", -0.409091e-3, "conductance in the outer voltage range"),
        Parameter("Ve", "V", 1.0, "inner voltage range limit", min=0.0),
    ),
    equations=_chua,
))

Capacitor = register(define(
    "electrical.Capacitor",
    "Ideal linear capacitor: i = C*der(v).",
    extends=(OnePort,),
    parameters=(Parameter("C", "F", 1.0, "capacitance", min=0.0, min_inclusive=False),),
    equations=lambda s: [s.i - s.C * ex.der(s.v)],
))

Ground = register(define(
    "electrical.Ground",
    "Ground node: p.v = 0.",
    ports=(Port("p", Pin, "grounded pin"),),
    equations=lambda s: [s["p.v"]],
))

StepVoltage = register(define(
    "electrical.StepVoltage",
    "Voltage source stepping from 0 to V at t_start (offset added): v = offset + (time >= t_start ? V : 0).",
    extends=(OnePort,),
    parameters=(
        Parameter("V", "V", 1.0, "height of the step"),
        Parameter("offset", "V", 0.0, "voltage before the step"),
        Parameter("t_start", "s", 0.0, "time of the step", faultable=False),
    ),
    equations=lambda s: [s.v - (s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s.V, 0.0))],
    tags=("source",),
))

Inductor = register(define(
    "electrical.Inductor",
    "Ideal linear inductor: v = L*der(i).",
    extends=(OnePort,),
    parameters=(Parameter("L", "H", 1.0, "inductance", min=0.0, min_inclusive=False),),
    equations=lambda s: [s.v - s.L * ex.der(s.i)],
))

ConstantVoltage = register(define(
    "electrical.ConstantVoltage",
    "Source of constant voltage: v = V (p is at V above n).",
    extends=(OnePort,),
    parameters=(Parameter("V", "V", 1.0, "source voltage"),),
    equations=lambda s: [s.v - s.V],
    tags=("source",),
))


def _sine_voltage(s) -> list:
    wave = s.V * ex.sin(2.0 * math.pi * s.f * (s.time - s.t_start) + s.phase)
    return [s.v - (s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), wave, 0.0))]


SineVoltage = register(define(
    "electrical.SineVoltage",
    "Sine voltage source: v = offset + V*sin(2*pi*f*(time - t_start) + phase) from t_start on, offset before.",
    extends=(OnePort,),
    parameters=(
        Parameter("V", "V", 1.0, "amplitude"),
        Parameter("f", "Hz", 1.0, "frequency", min=0.0),
        Parameter("phase", "rad", 0.0, "phase at t_start"),
        Parameter("offset", "V", 0.0, "voltage offset"),
        Parameter("t_start", "s", 0.0, "time the sine starts", faultable=False),
    ),
    equations=_sine_voltage,
    tags=("source",),
))

SignalVoltage = register(define(
    "electrical.SignalVoltage",
    "Voltage source driven by the signal input u [V]: v = u.",
    extends=(OnePort,),
    ports=(Port("u", "signal", "source voltage [V]", causality="input"),),
    equations=lambda s: [s.v - s.u],
    tags=("source",),
))

ConstantCurrent = register(define(
    "electrical.ConstantCurrent",
    "Source of constant current I flowing from p through the source to n (out of n into the circuit).",
    extends=(OnePort,),
    parameters=(Parameter("I", "A", 1.0, "source current"),),
    equations=lambda s: [s.i - s.I],
    tags=("source",),
))

SignalCurrent = register(define(
    "electrical.SignalCurrent",
    "Current source driven by the signal input u [A]: i = u (from p through the source to n).",
    extends=(OnePort,),
    ports=(Port("u", "signal", "source current [A]", causality="input"),),
    equations=lambda s: [s.i - s.u],
    tags=("source",),
))


def _switch(s) -> list:
    return [s.i - ex.ifelse(ex.rel(">", s.u, 0.5), s.v / s.Ron, s.Goff * s.v)]


Switch = register(define(
    "electrical.Switch",
    "Switch closed while the control input u > 0.5: closed i = v/Ron, open i = Goff*v.",
    extends=(OnePort,),
    ports=(Port("u", "signal", "control: closed when u > 0.5", causality="input"),),
    parameters=(
        Parameter("Ron", "Ohm", 1e-5, "resistance when closed", min=0.0, min_inclusive=False),
        Parameter("Goff", "S", 1e-5, "conductance when open", min=0.0),
    ),
    equations=_switch,
))


#: Boltzmann's constant [J/K] and the elementary charge [C] (Modelica.Constants, SI 2019)
BOLTZMANN = 1.380649e-23
CHARGE = 1.602176634e-19


def _exlin(x: ex.Expr, maxexp: ex.Expr) -> ex.Expr:
    """exp(x), continued by its tangent above maxexp (MSL Semiconductors.exlin): the current stays
    finite for any voltage a Newton iterate may try, and is C1 at the switch."""
    return ex.ifelse(ex.rel(">", x, maxexp), ex.exp(maxexp) * (1.0 + x - maxexp), ex.exp(x))


def _diode(s) -> list:
    return _diode_law(s, s.param("ideal"), s.param("useTemperatureDependency"), None)


def _diode_law(s, ideal: bool, temperature: bool, use_heat_port: bool | None) -> list:
    """The diode's law; the heat port's equations too where ``use_heat_port`` is given (a type
    without the ConditionalHeatPort partial)."""
    if ideal:
        on = ex.rel(">", s.v, s.Vknee)
        law = s.i - ex.ifelse(on, (s.v - s.Vknee) / s.Ron + s.Goff * s.Vknee, s.Goff * s.v)
    elif temperature:
        # vt_t = k*T/q; i = Ids*(exlin(v/(N*vt_t)) - 1)*(T/TNOM)^(XTI/N)*exp((T/TNOM - 1)*EG/(N*vt_t)) + v/R
        vt_t = s.k * s.T_heatPort / s.q
        scale = ex.power(s.T_heatPort / s.TNOM, s.XTI / s.N) * ex.exp((s.T_heatPort / s.TNOM - 1.0) * s.EG / (s.N * vt_t))
        law = s.i - (s.Ids * (_exlin(s.v / (s.N * vt_t), s.Maxexp) - 1.0) * scale + s.v / s.R)
    else:
        law = s.i - (s.Ids * (_exlin(s.v / s.Vt, s.Maxexp) - 1.0) + s.v / s.R)
    if use_heat_port is None:
        return [law]
    return [law] + heat_port(s, ex.ZERO if use_heat_port else s.T, use_heat_port)


_DIODE_PARAMETERS = (
    Parameter("Ids", "A", 1e-6, "saturation current (exponential)", min=0.0),
    Parameter("Vt", "V", 0.04, "voltage equivalent of temperature (exponential without temperature dependency)",
              min=0.0, min_inclusive=False),
    Parameter("Maxexp", "", 15.0, "exponent above which the exponential is continued linearly",
              min=0.0, min_inclusive=False, faultable=False),
    Parameter("R", "Ohm", 1e8, "parallel leakage resistance (exponential)", min=0.0, min_inclusive=False),
    Parameter("EG", "V", 1.11, "activation energy in eV, i.e. a voltage (temperature dependency)", faultable=False),
    Parameter("N", "", 1.0, "emission coefficient (temperature dependency)", min=0.0, min_inclusive=False,
              faultable=False),
    Parameter("TNOM", "K", 300.15, "parameter measurement temperature (temperature dependency)", min=0.0,
              min_inclusive=False, faultable=False),
    Parameter("XTI", "", 3.0, "temperature exponent of the saturation current (temperature dependency)",
              faultable=False),
    Parameter("k", "J/K", BOLTZMANN, "Boltzmann's constant (MSL Modelica.Constants.k)", faultable=False),
    Parameter("q", "C", CHARGE, "elementary charge (MSL Modelica.Constants.q)", faultable=False),
)

Diode = register(define(
    "electrical.Diode",
    "Diode. Exponential (ideal=false): i = Ids*(exp(v/Vt) - 1) + v/R, the exponential continued linearly above "
    "Maxexp; with useTemperatureDependency (MSL): Vt = k*T_heatPort/q/N and the saturation current scaled by "
    "(T_heatPort/TNOM)^(XTI/N)*exp((T_heatPort/TNOM - 1)*EG/(N*vt_t)). Optional heat port (useHeatPort) taking "
    "the loss power v*i. Ideal (ideal=true): conducting (v > Vknee) i = (v - Vknee)/Ron + Goff*Vknee, "
    "blocking i = Goff*v (electrical.IdealDiode is MSL's, with Ron = 0 allowed).",
    extends=(OnePort, ConditionalHeatPort),
    parameters=(
        Parameter("ideal", "", False, "true: ideal piecewise-linear diode; false: exponential", faultable=False, kind="bool"),
        Parameter("useTemperatureDependency", "", False, "true: the current depends on the temperature T_heatPort",
                  faultable=False, kind="bool"),
        *_DIODE_PARAMETERS,
        Parameter("Ron", "Ohm", 1e-5, "forward resistance (ideal)", min=0.0, min_inclusive=False),
        Parameter("Goff", "S", 1e-5, "backward conductance (ideal)", min=0.0),
        Parameter("Vknee", "V", 0.0, "forward threshold voltage (ideal)", min=0.0),
    ),
    equations=_diode,
))

HeatingDiode = register(define(
    "electrical.HeatingDiode",
    "Temperature-dependent diode whose loss power heats its thermal port (MSL 3 Semiconductors.HeatingDiode; "
    "the MSL 4 Diode with useTemperatureDependency = useHeatPort = true): the Diode's law with the "
    "temperature of heatPort.",
    extends=(OnePort,),
    ports=(Port("heatPort", "thermal", "heat port: receives the loss power, sets the temperature"),),
    parameters=_DIODE_PARAMETERS,
    variables=ConditionalHeatPort.variables,
    equations=lambda s: _diode_law(s, False, True, True),
))

VoltageSensor = register(define(
    "electrical.VoltageSensor",
    "Ideal voltmeter: y = p.v - n.v, no current through it.",
    extends=(TwoPin,),
    ports=(Port("y", "signal", "measured voltage [V]", causality="output"),),
    equations=lambda s: [s["p.i"], s["n.i"], s.y - s.v],
    tags=("sensor",),
))

CurrentSensor = register(define(
    "electrical.CurrentSensor",
    "Ideal ammeter: y = current from p to n, no voltage across it.",
    extends=(TwoPin,),
    ports=(Port("y", "signal", "measured current [A]", causality="output"),),
    equations=lambda s: [s.v, s["p.i"] + s["n.i"], s.y - s["p.i"]],
    tags=("sensor",),
))

EMF = register(define(
    "electrical.EMF",
    "Ideal electro-mechanical converter: v = k*w, flange torque tau = -k*i (drives the flange for i > 0).",
    extends=(OnePort,),
    ports=(Port("flange", "rotational", "shaft"),),
    parameters=(Parameter("k", "N.m/A", 1.0, "transformation coefficient (V.s/rad = N.m/A)"),),
    variables=(
        Variable("phi", "rad", "shaft angle"),
        Variable("w", "rad/s", "shaft speed"),
    ),
    equations=lambda s: [
        s.phi - s["flange.phi"],
        s.w - ex.der(s.phi),
        s.v - s.k * s.w,
        s["flange.tau"] + s.k * s.i,
    ],
))
