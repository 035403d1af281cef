"""Incompressible-line hydraulics with lumped compressibility: ports carry p [Pa] and q [m3/s].

The volume flow q is positive into the component's port. Capacitance sits in Volume (and Tank),
resistance in LaminarResistance/Orifice/CheckValve, inertia in PipeInertance, so networks stay
index 1 when each line element is separated from the next by a volume.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.library.components import partials
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import Parameter, Port, Variable, define, register

Hydr = "hydraulic"

PartialTwoPort = partials.two_port(DOMAINS[Hydr], "PartialTwoPort", "pressure drop", "volume flow",
                                   ("inlet", "outlet"))
PartialOnePort = partials.one_port(DOMAINS[Hydr], "One port.", "port")

Volume = register(define(
    "hydraulic.Volume",
    "Fixed volume V of fluid with bulk modulus K: der(p) = K/V*port.q.",
    extends=(PartialOnePort,),
    parameters=(
        Parameter("V", "m3", 1e-3, "volume", min=0.0, min_inclusive=False),
        Parameter("K", "Pa", 1.5e9, "bulk modulus of the fluid", min=0.0, min_inclusive=False),
    ),
    variables=(Variable("p", "Pa", "pressure", start=1e5),),
    equations=lambda s: [s.p - s["port.p"], s.V * ex.der(s.p) - s.K * s["port.q"]],
))

LaminarResistance = register(define(
    "hydraulic.LaminarResistance",
    "Laminar flow resistance: q = dp/R.",
    extends=(PartialTwoPort,),
    parameters=(Parameter("R", "Pa.s/m3", 1e9, "hydraulic resistance", min=0.0, min_inclusive=False),),
    equations=lambda s: [s.R * s.q - s.dp],
))


def _orifice(s) -> list:
    # q = k*dp/(dp^2 + dp_tr^2)^(1/4): smooth, laminar (linear) for |dp| << dp_tr and the
    # turbulent law k*sign(dp)*sqrt(|dp|) for |dp| >> dp_tr, with k = Cd*A*sqrt(2/rho).
    k = s.Cd * s.A * ex.sqrt(2.0 / s.rho)
    return [s.q - k * s.dp * ex.power(s.dp * s.dp + s.dp_tr * s.dp_tr, -0.25)]


Orifice = register(define(
    "hydraulic.Orifice",
    "Turbulent orifice q = Cd*A*sqrt(2*|dp|/rho)*sign(dp), regularised as q = Cd*A*sqrt(2/rho)*dp/(dp^2 + dp_tr^2)^(1/4): "
    "laminar below dp_tr, within 1 - (1 + (dp_tr/dp)^2)^(-1/4) (0.25 % at dp = 10*dp_tr) of the turbulent law above.",
    extends=(PartialTwoPort,),
    parameters=(
        Parameter("Cd", "", 0.7, "discharge coefficient", min=0.0),
        Parameter("A", "m2", 1e-6, "opening area", min=0.0),
        Parameter("rho", "kg/m3", 850.0, "fluid density", min=0.0, min_inclusive=False),
        Parameter("dp_tr", "Pa", 1e3, "laminar-turbulent transition pressure drop", min=0.0,
                  min_inclusive=False, faultable=False),
    ),
    equations=_orifice,
))

PipeInertance = register(define(
    "hydraulic.PipeInertance",
    "Inertia of the fluid in a pipe: dp = I*der(q), with I = rho*length/area.",
    extends=(PartialTwoPort,),
    parameters=(Parameter("I", "kg/m4", 1e6, "fluid inertance rho*length/area", min=0.0, min_inclusive=False),),
    equations=lambda s: [s.dp - s.I * ex.der(s.q)],
))


def _check_valve(s) -> list:
    opened = ex.rel(">", s.dp, s.dp_open)
    return [s.q - ex.ifelse(opened, (s.dp - s.dp_open) / s.R + s.dp_open / s.R_leak, s.dp / s.R_leak)]


CheckValve = register(define(
    "hydraulic.CheckValve",
    "Check valve, open for dp > dp_open: q = (dp - dp_open)/R + dp_open/R_leak; closed q = dp/R_leak (continuous at dp_open).",
    extends=(PartialTwoPort,),
    parameters=(
        Parameter("R", "Pa.s/m3", 1e9, "laminar resistance when open", min=0.0, min_inclusive=False),
        Parameter("R_leak", "Pa.s/m3", 1e15, "leakage resistance when closed", min=0.0, min_inclusive=False),
        Parameter("dp_open", "Pa", 0.0, "cracking pressure", min=0.0),
    ),
    equations=_check_valve,
))

PressureSource = register(define(
    "hydraulic.PressureSource",
    "Ideal pressure source holding its port at p.",
    extends=(PartialOnePort,),
    parameters=(Parameter("p", "Pa", 1e5, "source pressure"),),
    equations=lambda s: [s["port.p"] - s.p],
    tags=("source",),
))

SignalPressureSource = register(define(
    "hydraulic.SignalPressureSource",
    "Ideal pressure source holding its port at the signal input u [Pa].",
    extends=(PartialOnePort,),
    ports=(Port("u", "signal", "source pressure [Pa]", causality="input"),),
    equations=lambda s: [s["port.p"] - s.u],
    tags=("source",),
))

FlowSource = register(define(
    "hydraulic.FlowSource",
    "Ideal flow source pushing the volume flow q into the network: port.q = -q.",
    extends=(PartialOnePort,),
    parameters=(Parameter("q", "m3/s", 1e-5, "delivered volume flow"),),
    equations=lambda s: [s["port.q"] + s.q],
    tags=("source",),
))

Tank = register(define(
    "hydraulic.Tank",
    "Open tank of cross-section A at surface pressure p: der(V) = port.q, level = V/A, port.p = p + rho*g*level.",
    extends=(PartialOnePort,),
    parameters=(
        Parameter("p", "Pa", 101325.0, "pressure at the free surface"),
        Parameter("A", "m2", 1.0, "cross-section", min=0.0, min_inclusive=False),
        Parameter("rho", "kg/m3", 850.0, "fluid density", min=0.0),
        Parameter("g", "m/s2", 9.80665, "gravitational acceleration", min=0.0, faultable=False),
    ),
    variables=(
        Variable("V", "m3", "fluid volume in the tank", start=0.0),
        Variable("level", "m", "fluid level above the port"),
    ),
    equations=lambda s: [
        ex.der(s.V) - s["port.q"],
        s.level * s.A - s.V,
        s["port.p"] - (s.p + s.rho * s.g * s.level),
    ],
))

Cylinder = register(define(
    "hydraulic.Cylinder",
    "Single-acting massless piston of area A fixed at its housing: port.q = A*der(flange.s), flange.f = -A*port.p "
    "(pressure pushes the flange toward +s).",
    ports=(Port("port", Hydr, "pressure chamber"), Port("flange", "translational", "piston rod")),
    parameters=(Parameter("A", "m2", 1e-4, "piston area", min=0.0, min_inclusive=False),),
    equations=lambda s: [
        s["port.q"] - s.A * ex.der(s["flange.s"]),
        s["flange.f"] + s.A * s["port.p"],
    ],
))

PressureSensor = register(define(
    "hydraulic.PressureSensor",
    "Ideal pressure sensor: y = port.p, no flow.",
    extends=(PartialOnePort,),
    ports=(Port("y", "signal", "pressure [Pa]", causality="output"),),
    equations=lambda s: [s["port.q"], s.y - s["port.p"]],
    tags=("sensor",),
))

FlowSensor = register(define(
    "hydraulic.FlowSensor",
    "Ideal flow sensor: y = port_a.q, no pressure drop.",
    ports=(Port("port_a", Hydr, "inlet"), Port("port_b", Hydr, "outlet"),
           Port("y", "signal", "volume flow from port_a to port_b [m3/s]", causality="output")),
    equations=lambda s: [
        s["port_a.p"] - s["port_b.p"],
        s["port_a.q"] + s["port_b.q"],
        s.y - s["port_a.q"],
    ],
    tags=("sensor",),
))
