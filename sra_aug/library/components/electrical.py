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

Resistor = register(define(
    "electrical.Resistor",
    "Ideal linear resistor: v = R*i.",
    extends=(OnePort,),
    parameters=(Parameter("R", "Ohm", 1.0, "resistance", min=0.0),),
    equations=lambda s: [s.v - s.R * s.i],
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


_MAXEXP = 15.0


def _diode(s) -> list:
    if s.param("ideal"):
        on = ex.rel(">", s.v, s.Vknee)
        return [s.i - ex.ifelse(on, (s.v - s.Vknee) / s.Ron + s.Goff * s.Vknee, s.Goff * s.v)]
    x = s.v / s.Vt
    # Above Maxexp the exponential is continued by its tangent (as the MSL's Diode does): the
    # current stays finite for any voltage a Newton iterate may try, and is C1 at the switch.
    e_max = math.exp(_MAXEXP)
    exp_part = ex.ifelse(ex.rel(">", x, _MAXEXP), e_max * (1.0 + x - _MAXEXP), ex.exp(x))
    return [s.i - (s.Ids * (exp_part - 1.0) + s.v / s.R)]


Diode = register(define(
    "electrical.Diode",
    "Diode. Exponential (ideal=false): i = Ids*(exp(v/Vt) - 1) + v/R, continued linearly above "
    "v = 15*Vt. Ideal (ideal=true): conducting (v > Vknee) i = (v - Vknee)/Ron + Goff*Vknee, blocking i = Goff*v.",
    extends=(OnePort,),
    parameters=(
        Parameter("ideal", "", False, "true: ideal piecewise-linear diode; false: exponential", faultable=False, kind="bool"),
        Parameter("Ids", "A", 1e-6, "saturation current (exponential)", min=0.0),
        Parameter("Vt", "V", 0.04, "voltage equivalent of temperature (exponential)", min=0.0, min_inclusive=False),
        Parameter("R", "Ohm", 1e8, "parallel leakage resistance (exponential)", min=0.0, min_inclusive=False),
        Parameter("Ron", "Ohm", 1e-5, "forward resistance (ideal)", min=0.0, min_inclusive=False),
        Parameter("Goff", "S", 1e-5, "backward conductance (ideal)", min=0.0),
        Parameter("Vknee", "V", 0.0, "forward threshold voltage (ideal)", min=0.0),
    ),
    equations=_diode,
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
