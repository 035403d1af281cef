"""Behavioural component faults: where changing one parameter cannot express the fault.

Each behaviour is a small record applied by the derived counterpart of the nominal types it
names. Three mechanisms cover the list:

- ``flow``: the nominal law computes its flow (``i``, ``q``) as ``<flow>_law`` and the component
  passes on a modified flow — open (``(1 - a)*flow + a*G_open*drop``: an insulation path keeps
  an opened series inductor regular), short or leakage (``+ a*scale*drop``), a
  valve stuck open or closed (the flow of the open or closed valve while active);
- ``parameter``: a nominal parameter is replaced by an expression of itself and ``a`` — brake pad
  friction loss (``mu*(1 - scale*a)``, 50 % at intensity 1 by default), heat-exchanger fouling
  (a fouling resistance ``scale*a`` in series with the conductance);
- ``input``: the same for a signal input that a nominal law reads in place of a parameter — the
  fouling of MSL's Convection, whose conductance Gc is an input;
- ``output``: a sensor's output ``y`` becomes a function of the true value ``y_true`` — stuck,
  offset, drift, noise.

Every behaviour returns its input unchanged, exactly, at a == 0.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults.noise import NOISE_INTERVAL
from sra_aug.library.types import Parameter


@dataclass(frozen=True)
class Behaviour:
    """One behavioural fault kind and how it modifies a nominal type."""

    kind: str
    mechanism: str  # 'flow' | 'parameter' | 'input' | 'output'
    domain: str
    discrete: bool
    types: tuple[str, ...]
    doc: str
    scale: tuple[str, float, str]  # unit, default, meaning
    apply: Callable  # (s, value, a, get) -> expression; get(name) reads this fault's own parameters
    target: str = ""  # the parameter (signal input) changed by a 'parameter' ('input') behaviour
    parameters: tuple[Parameter, ...] = ()
    estimator: str = ""  # family of the scale estimator (catalogue.FaultKind.estimator)


def _switch(a, faulty, nominal):
    return ex.ifelse(ex.rel(">", a, 0.5), faulty, nominal)


def _fouled(s, g, a, get):
    """A conductance g behind a fouling resistance a*scale in series: g/(1 + g*a*scale)."""
    return g / (1 + g * a * get("scale"))


_RESISTIVE = ("electrical.Resistor", "electrical.Diode", "electrical.Switch")

BEHAVIOURS: tuple[Behaviour, ...] = (
    Behaviour("open", "flow", "electrical", True, _RESISTIVE,
              "open circuit: only the insulation conductance G_open conducts while active", ("", 1.0, "unused"),
              lambda s, i, a, get: (1 - a) * i + a * get("G_open") * s.v,
              parameters=(Parameter("G_open", DOMAINS["electrical"].conductance_unit, DOMAINS["electrical"].insulation,
                                    "conductance left while open (keeps an opened inductive branch regular)",
                                    min=0.0, min_inclusive=False, faultable=False),)),
    Behaviour("short", "flow", "electrical", True, _RESISTIVE,
              "short circuit: a conductance scale across the pins while active",
              ("S", 1e3, "conductance of the short"),
              lambda s, i, a, get: i + a * get("scale") * s.v, estimator="across_component"),
    Behaviour("leakage", "flow", "electrical", False, ("electrical.Capacitor",),
              "dielectric leakage: a conductance a*scale in parallel",
              ("S", 1e-3, "leakage conductance at intensity 1"),
              lambda s, i, a, get: i + a * get("scale") * s.v, estimator="across_component"),
    Behaviour("stuck_closed", "flow", "hydraulic", True, ("hydraulic.CheckValve",),
              "valve stuck closed: only the closed-valve leakage dp/R_leak flows while active", ("", 1.0, "unused"),
              lambda s, q, a, get: _switch(a, s.dp / s.R_leak, q)),
    Behaviour("stuck_open", "flow", "hydraulic", True, ("hydraulic.CheckValve",),
              "valve stuck open: the open-valve flow dp/R in both directions while active", ("", 1.0, "unused"),
              lambda s, q, a, get: _switch(a, s.dp / s.R, q)),
    Behaviour("pad_friction_loss", "parameter", "rotational", False, ("rotational.RegularisedBrake",),
              "brake pad friction loss (wear, oil film): mu*(1 - scale*a)",
              ("", 0.5, "fraction of the pad friction lost at intensity 1"),
              lambda s, mu, a, get: mu * (1 - a * get("scale")), target="mu", estimator="pad_friction_loss"),
    Behaviour("fouling", "parameter", "thermal", False, ("thermal.ConvectiveConductor",),
              "heat-exchanger fouling: a fouling resistance a*scale in series, Gc/(1 + Gc*a*scale)",
              ("K/W", 1.0, "fouling resistance at intensity 1"), _fouled, target="Gc", estimator="fouling"),
    Behaviour("fouling", "input", "thermal", False, ("thermal.Convection",),
              "heat-exchanger fouling: a fouling resistance a*scale in series with the conductance input, "
              "Gc/(1 + Gc*a*scale)",
              ("K/W", 1.0, "fouling resistance at intensity 1"), _fouled, target="Gc", estimator="fouling"),
    Behaviour("fouling", "parameter", "thermal", False, ("thermal.ThermalConductor",),
              "fouling of a conducting wall: a fouling resistance a*scale in series, G/(1 + G*a*scale)",
              ("K/W", 1.0, "fouling resistance at intensity 1"), _fouled, target="G", estimator="fouling"),
)

_SENSOR_BEHAVIOURS = (
    ("stuck", True, "sensor stuck at stuck_value while active", ("", 1.0, "unused (the value is stuck_value)"),
     lambda s, y, a, get: _switch(a, get("stuck_value"), y),
     (Parameter("stuck_value", "", 0.0, "output of the stuck sensor", faultable=False),), ""),
    ("offset", False, "sensor offset: y_true + a*scale", ("", 1.0, "offset at intensity 1, in the output's unit"),
     lambda s, y, a, get: y + a * get("scale"), (), "sensor_range"),
    ("drift", False, "sensor drift from t_on: y_true + a*scale*(time - t_on)",
     ("1/s", 0.01, "drift rate at intensity 1, in the output's unit per second"),
     lambda s, y, a, get: y + a * get("scale") * ex.smax(s.time - get("t_on"), 0.0), (), "sensor_drift"),
    ("noise", False, "sensor noise: y_true + a*scale*n(t), n standard normal samples drawn from the seed",
     ("", 0.1, "standard deviation at intensity 1, in the output's unit"),
     lambda s, y, a, get: y + a * get("scale") * get("noise_table"),
     (Parameter("noise", "", ((0.0, 0.0), (1.0, 0.0)), "noise samples (time, value), drawn per scenario",
                kind="table", faultable=False), NOISE_INTERVAL), "sensor_range"),
)


def is_sensor(t) -> bool:
    """A sensor the sensor behaviours wrap: a type tagged 'sensor' with one signal output y (a
    multi-sensor's outputs are named by quantity and are left alone)."""
    return "sensor" in t.tags and any(p.name == "y" and p.causality == "output" for p in t.ports)


#: Partials whose flow the 'flow' behaviours wrap (see counterparts._flow_partial).
_FLOW_PARTIALS = frozenset({"electrical.OnePort", "hydraulic.PartialTwoPort"})


def behaviours_for(t) -> list[Behaviour]:
    """The behavioural faults that apply to the nominal type ``t``."""
    out = [b for b in BEHAVIOURS if t.name in b.types]
    if "user" in t.tags and _FLOW_PARTIALS & set(t.extends):
        # a user-defined two-pin element gets the flow faults of its partial's class (open, short, ...)
        out += [b for b in BEHAVIOURS if b.mechanism == "flow" and b.domain in t.domains and b not in out]
    if is_sensor(t):
        # the scale of a signal-domain sensor's output fault has no estimate (its unit is unknown)
        out += [Behaviour(kind, "output", t.domains[0], discrete, (t.name,), doc, scale, fn, parameters=params,
                          estimator=estimator if t.domains[0] != "signal" else "")
                for kind, discrete, doc, scale, fn, params, estimator in _SENSOR_BEHAVIOURS]
    return out
