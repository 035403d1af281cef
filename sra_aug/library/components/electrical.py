"""Analog electrical components (Modelica.Electrical.Analog names): pins p, n; v = p.v - n.v."""

from __future__ import annotations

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
        Parameter("t_start", "s", 0.0, "time of the step"),
    ),
    equations=lambda s: [s.v - (s.offset + ex.ifelse(ex.rel(">=", s.time, s.t_start), s.V, 0.0))],
))
