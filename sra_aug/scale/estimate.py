"""Scale estimators, one per family of fault kinds, from the amplitudes of one nominal run.

Each estimator says what the scale must achieve at intensity 1 and derives it from the figures
of the fault's surroundings (docs/scale.md has the table of kinds, rules and safety factors):

- sticking: the friction at intensity 1 is STICK_FACTOR times the peak force (torque) transmitted
  through the node, so it exceeds every driving load and the flange stops;
- conductance to a reference (short to ground, leakage, heat loss) and between two nodes (bridges,
  a resistor's short, a capacitor's leakage): SHORT_FACTOR divided by the resistance the fault
  sees (the parallel of the node's component resistances; for two nodes the series of both), so
  intensity 1 pulls the node to about 1/(1 + SHORT_FACTOR) of its nominal effort, and intensity 0.1
  to about 1/(1 + SHORT_FACTOR/10): recognisable, not maximal;
- two-pin contacts (loose contact, obstruction, contact loss): the loop resistance at the port,
  so the added resistance at intensity 0.5 about halves the flow (intensity 1 opens it anyway);
- accuracy loss (offset, noise, quantisation of a signal; offset and noise of a sensor): the
  range of the signal (a third of it for a noise's standard deviation, 1.8 times it for a
  quantisation step); a sensor's drift: that range per run duration;
- parametric component faults: 1 for the relative functions (multiplicative, exponential,
  proportional: the coefficients say the size), the nominal value |p0| for ``alternative``;
- a signal's gain error and delay: the deviation y - u reaches the signal's range at intensity 1
  (range/peak for the gain; the shortest such delay, found on the recorded signal);
- loose coupling and backlash: the node's travel (range of its position) at intensity 1, as the
  deflection of the coupling under the peak load, as the half play;
- fouling: SHORT_FACTOR times the component's own resistance; pad friction loss: 1 (all lost).

Kinds whose scale is unused by nature (breakage, open, stuck, stuck-at, check valves) are kept as
they are and reported so.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults import catalogue
from sra_aug.library.faults.behavioural import BEHAVIOURS
from sra_aug.library.faults.counterparts import PREFIX
from sra_aug.netlist.model import Fault, Netlist
from sra_aug.netlist.resolved import ResolvedModel
from sra_aug.netlist.fault_values import carrier_prefix
from sra_aug.scale.nominal import Nominal, effort_peak, peak, resistance

#: friction at intensity 1 over the peak force through the node: a margin over every driving load,
#: also over the larger forces the surroundings can deliver once the node is held (a tyre's grip
#: against a jammed wheel), while intensity 0.1 (half the peak load) still lets it move.
STICK_FACTOR = 5.0
#: conductance times the resistance seen: intensity 1 leaves 1/201 (< 1 %) of the nominal effort,
#: intensity 0.1 leaves 1/21 (about 5 %): still above the maximal effect.
SHORT_FACTOR = 200.0

#: the shortest delay the search tries, as a fraction of the run duration
DELAY_FLOOR = 1e-3
#: bisection steps in log(delay) between DELAY_FLOOR and 1 run duration: 2^-20 of the bracket
DELAY_STEPS = 20


@dataclass
class Estimate:
    """The scale estimated for one fault (None: kept), how, and from which nominal figures."""

    fault: str
    kind: str
    unit: str
    old_scale: Any
    scale: float | None
    method: str
    rule: str
    figures: dict[str, float] = field(default_factory=dict)

    @property
    def estimated(self) -> bool:
        return self.scale is not None

    def record(self) -> dict[str, Any]:
        """What goes into ``Fault.scale_method``."""
        return {"method": self.method, "rule": self.rule, "nominal": dict(self.figures)}


def estimate_all(netlist: Netlist, nominal: Nominal, full: ResolvedModel, method: str = "force",
                 faults: list[str] | None = None) -> list[Estimate]:
    """Estimates for ``faults`` (default: all) of ``netlist``; ``full`` is the resolved augmented
    model (for the elements' own parameters and the nominal parameter values)."""
    chosen = [f for f in netlist.faults if faults is None or f.name in faults]
    return [estimate_one(f, nominal, full, method) for f in chosen]


def estimate_one(f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    """The estimate for one fault, its scale rounded to four significant digits: a scale is an
    order of magnitude, not a measurement."""
    est = _estimate(f, nominal, full, method)
    if est.scale is not None:
        est.scale = float(f"{est.scale:.4g}")
    return est


def _current_scale(f: Fault, full: ResolvedModel) -> float | str | None:
    """The fault's scale as it stands: its record's, else its carrier's own parameter."""
    if f.scale is not None:
        return f.scale
    carrier = full.components.get(f.element)
    return None if carrier is None else carrier.params.get(carrier_prefix(f) + "scale")


def family(f: Fault) -> str:
    """The estimator family of the fault's kind (catalogue.FaultKind.estimator; "" keeps the scale)."""
    kind = catalogue.of_fault(f.fault_class, f.domain, f.kind)
    return kind.estimator if kind is not None else ""


def _estimate(f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    est = Estimate(f.name, f.kind, _unit(f), _current_scale(f, full), None, method, "")
    estimator = ESTIMATORS.get(family(f))
    if estimator is None:
        est.rule = "kept: the scale of this kind is unused or dimensionless"
        return est
    return estimator(est, f, nominal, full, method)


def _grounding(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    reference = catalogue.of_fault(f.fault_class, f.domain, f.kind).reference
    ref = float(full.components[f.element].params[reference]) if reference else 0.0
    return _conductance(est, nominal, [(f.target, ref)], method, exclude=set())


def _bridge(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    a, _, b = f.target.partition("~")
    return _conductance(est, nominal, [(a, 0.0), (b, 0.0)], method, exclude=set())


def _across_component(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    ports = [p.name for p in nominal.model.components[f.target].type.ports if p.domain == f.domain]
    return _conductance(est, nominal, [(f"{f.target}.{p}", 0.0) for p in ports], method, exclude={f.target})


def _sensor(est: Estimate, f: Fault, nominal: Nominal, method: str, per_second: bool) -> Estimate:
    out = _sensor_output(nominal, f.target)
    if out is None:
        est.rule = "kept: the scale of this kind is unused or dimensionless"
        return est
    return _signal_range(est, nominal, out, method, per_second=per_second)


def _pad_friction_loss(est: Estimate) -> Estimate:
    est.scale, est.rule = 1.0, "1: all the pad friction lost at intensity 1 (the brake grips nothing)"
    return est


def _unit(f: Fault) -> str:
    if f.kind == "parametric":
        return ""
    try:
        return catalogue.kind(f.domain, f.kind, f.fault_class).scale_unit
    except KeyError:
        return ""


def _base_unit(est: Estimate, what: str) -> Estimate:
    est.scale, est.rule = 1.0, f"base unit: 1 {est.unit or '(dimensionless)'} ({what})"
    return est


def _sticking(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    if method == "base-unit":
        return _base_unit(est, "friction force at intensity 1")
    node = nominal.node_of(f.target)
    if node is None:
        est.rule = f"kept: port {f.target} not in the nominal model"
        return est
    t = nominal.result.time
    v = nominal.effort(*f.target.rsplit(".", 1), across_only=True)
    through = max(effort_peak(t, v, nominal.flow(c, p), method) for c, p in node)
    est.figures = {"peak_speed": peak(v), "through": through}
    if peak(v) == 0.0:
        est.rule = "kept: the node does not move in the nominal run (held by a fixed flange)"
        return est
    if through <= 0.0:
        est.rule = "kept: no force is transmitted through the node in the nominal run"
        return est
    est.scale = STICK_FACTOR * through
    est.rule = f"{STICK_FACTOR:g} x the {method} through the node"
    return est


#: words of the (MSL) names of ideal sources that impose the through variable; the other sources
#: (Voltage, Pressure, Temperature, Speed, Position) impose the across variable
_THROUGH_SOURCES = ("Current", "Flow", "Force", "Torque")


def source_kind(comp_type) -> str | None:
    """'across' or 'through' for an ideal source (tagged 'source'), None for other components."""
    if "source" not in comp_type.tags:
        return None
    base = comp_type.name.rsplit(".", 1)[-1]
    return "through" if any(w in base for w in _THROUGH_SOURCES) else "across"


def node_resistance(nominal: Nominal, port: str, method: str, reference: float, exclude: set[str],
                    through_sources: bool = True) -> float:
    """Resistance the node of ``port`` presents to a fault: the parallel of its components' e/f
    (components in ``exclude`` left out; components without flow do not count). An ideal source
    presents its internal resistance: none (the node beyond it) for an across source, infinite for
    a through source; one level deep, past that a source counts by its e/f like any component."""
    node = nominal.node_of(port)
    if node is None:
        return math.nan
    if peak(_node_effort(nominal, port, reference)) == 0.0:
        return 0.0  # the node is held at its reference (ground, a fixed flange)
    t, floor = nominal.result.time, nominal.flow_floor(node)
    conductance = 0.0
    for comp, p in node:
        if comp in exclude:
            continue
        kind = source_kind(nominal.model.components[comp].type) if through_sources else None
        if kind == "through":
            continue
        if kind == "across":
            r = _beyond(nominal, comp, p, method, reference)
        else:
            r = resistance(t, nominal.effort(comp, p, reference), nominal.flow(comp, p), method, floor)
        if r == 0.0:
            return 0.0
        conductance += 1.0 / r
    return 1.0 / conductance if conductance > 0.0 else math.inf


def _beyond(nominal: Nominal, comp: str, port: str, method: str, reference: float) -> float:
    """The resistance behind an ideal across source: that of the node at its other port."""
    c = nominal.model.components[comp]
    domain = c.type.port(port).domain
    others = [q.name for q in c.type.ports if q.domain == domain and q.name != port]
    if len(others) != 1:
        return 0.0  # a one-port source holds its node against the reference
    return node_resistance(nominal, f"{comp}.{others[0]}", method, reference, {comp}, through_sources=False)


def _conductance(est: Estimate, nominal: Nominal, ports: list[tuple[str, float]], method: str,
                 exclude: set[str]) -> Estimate:
    if method == "base-unit":
        return _base_unit(est, "conductance at intensity 1")
    if len(ports) == 2 and peak(_node_effort(nominal, *ports[0]) - _node_effort(nominal, *ports[1])) == 0.0:
        est.rule = "kept: the two nodes move together in the nominal run (nothing to bridge)"
        return est
    rs = [node_resistance(nominal, p, method, ref, exclude) for p, ref in ports]
    total = sum(rs)
    est.figures = {f"resistance_{i + 1}" if len(rs) > 1 else "resistance": r for i, r in enumerate(rs)}
    est.figures["peak_effort"] = max(peak(_node_effort(nominal, p, ref)) for p, ref in ports)
    if not math.isfinite(total) or total <= 0.0:
        est.rule = ("kept: the node is held by an ideal source or ground (zero resistance)" if total == 0.0
                    else "kept: no flow at the node in the nominal run (resistance not measurable)")
        return est
    est.scale = SHORT_FACTOR / total
    est.rule = f"{SHORT_FACTOR:g} / the resistance seen ({method})"
    return est


def _node_effort(nominal: Nominal, port: str, reference: float) -> np.ndarray:
    comp, p = port.rsplit(".", 1)
    return nominal.effort(comp, p, reference, across_only=True)


def _contact(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    if method == "base-unit":
        return _base_unit(est, "resistance added at intensity 0.5")
    comp, port = f.target.rsplit(".", 1)
    t = nominal.result.time
    node = nominal.node_of(f.target)
    if node is None:
        est.rule = f"kept: port {f.target} not in the nominal model"
        return est
    source = source_kind(nominal.model.components[comp].type)
    if source == "through":
        est.rule = "kept: an ideal through source drives the port (no resistance in series changes its flow)"
        return est
    own = 0.0 if source == "across" else resistance(t, nominal.effort(comp, port), nominal.flow(comp, port), method,
                                                     nominal.flow_floor(node))
    rest = node_resistance(nominal, f.target, method, 0.0, exclude={comp})
    loop = own + rest
    est.figures = {"component_resistance": own, "node_resistance": rest, "peak_flow": peak(nominal.flow(comp, port))}
    if not math.isfinite(loop) or loop <= 0.0:
        est.rule = "kept: no flow through the port in the nominal run"
        return est
    est.scale = loop
    est.rule = f"the loop resistance at the port ({method}): intensity 0.5 about halves the flow"
    return est


def _sensor_output(nominal: Nominal, comp: str) -> str | None:
    c = nominal.model.components.get(comp)
    if c is None:
        return None
    outs = [p.name for p in c.type.ports if p.causality == "output"]
    return f"{comp}.{outs[0]}" if len(outs) == 1 else None


def _signal_range(est: Estimate, nominal: Nominal, name: str, method: str, per_second: bool) -> Estimate:
    if method == "base-unit":
        return _base_unit(est, "the signal's unit")
    if name not in nominal.result:
        est.rule = f"kept: signal {name} not in the nominal run"
        return est
    x = nominal.signal(name)
    span = float(np.max(x) - np.min(x)) if x.size else 0.0
    size = span if span > 0.0 else peak(x)
    est.figures = {"range": span, "peak": peak(x)}
    if size <= 0.0:
        est.rule = "kept: the signal is zero throughout the nominal run"
        return est
    if per_second:
        est.figures["duration"] = nominal.duration
        est.scale, est.rule = size / nominal.duration, "the signal's range per run duration"
    elif est.kind == "noise":
        est.scale, est.rule = size / 3.0, "a third of the signal's range (a 3-sigma peak spans it)"
    elif est.kind == "quantisation":
        # errors up to 0.9 ranges; a step of exactly 1 or 2 ranges puts a two-level signal's ends
        # on the grid or on a rounding tie
        est.scale, est.rule = 1.8 * size, "1.8 x the signal's range"
    else:
        est.scale, est.rule = size, "the signal's range"
    return est


def _parametric(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    if f.function == "alternative" and method != "base-unit":
        p0 = float(np.max(np.abs(full.components[f.target].params[f.parameter])))
        est.figures = {"nominal_value": p0}
        if p0 > 0.0:
            est.scale, est.rule = p0, "the parameter's nominal value |p0| (p = p1*scale)"
            return est
    est.scale = 1.0
    est.rule = "relative: 1 (the function's coefficients give the size)"
    return est


def _gain_error(est: Estimate, nominal: Nominal, name: str, method: str) -> Estimate:
    """A relative gain error whose deviation y - u = a*scale*u peaks at the signal's range at
    intensity 1: scale = range / peak|u| (1 for a constant signal)."""
    if method == "base-unit":
        return _base_unit(est, "relative gain error at intensity 1")
    est = _signal_range(est, nominal, name, method, per_second=False)
    if est.scale is not None:
        est.scale /= est.figures["peak"]
        est.rule = "the signal's range / its peak: a deviation as large as the range at intensity 1"
    return est


def lag_state(t: np.ndarray, u: np.ndarray, tau: float) -> np.ndarray:
    """The state x of tau*x' = u - x, x(0) = 0 (as the delay element starts), driven by ``u``
    linear between the samples: exact on each interval, x_{k+1} = u_{k+1} - s*tau
    + (x_k - u_k + s*tau)*exp(-h/tau) with s the slope of u; an interval of zero length (an
    event's duplicated time) leaves x as it is."""
    x = np.zeros_like(u, dtype=float)
    for k in range(u.size - 1):
        h = t[k + 1] - t[k]
        if h <= 0.0:
            x[k + 1] = x[k]
            continue
        slope_tau = (u[k + 1] - u[k]) / h * tau
        x[k + 1] = u[k + 1] - slope_tau + (x[k] - u[k] + slope_tau) * math.exp(-h / tau)
    return x


def delay_deviation(t: np.ndarray, u: np.ndarray, delay: float) -> float:
    """Peak |y - u| of the (Pade) delay element at intensity 1: 2|x - u| with x the lag of u by
    time constant delay/2."""
    return 2.0 * peak(lag_state(t, u, 0.5 * delay) - u)


def _delay(est: Estimate, nominal: Nominal, name: str, method: str) -> Estimate:
    """The shortest delay whose deviation at intensity 1 reaches the signal's range (a tenth of it
    at intensity 0.1), by bisection in log(delay) between DELAY_FLOOR and 1 run duration; a step
    reaches it at any delay (the floor), a slow signal perhaps at none (the run duration)."""
    if method == "base-unit":
        return _base_unit(est, "delay at intensity 1")
    est = _signal_range(est, nominal, name, method, per_second=False)
    if est.scale is None:
        return est
    size, t, u = est.scale, nominal.result.time, nominal.signal(name)
    lo, hi = DELAY_FLOOR * nominal.duration, nominal.duration
    if delay_deviation(t, u, lo) >= size:
        est.scale, est.rule = lo, f"{DELAY_FLOOR:g} run durations: the deviation reaches the range at any delay"
    elif delay_deviation(t, u, hi) < size:
        est.scale, est.rule = hi, "the run duration: no delay within the run makes the deviation reach the range"
    else:
        for _ in range(DELAY_STEPS):
            mid = math.sqrt(lo * hi)
            lo, hi = (lo, mid) if delay_deviation(t, u, mid) >= size else (mid, hi)
        est.scale, est.rule = hi, "the shortest delay whose deviation y - u reaches the signal's range"
    est.figures.update(duration=nominal.duration, deviation_at_1=delay_deviation(t, u, est.scale))
    return est


def _mechanical_two_pin(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    """Loose coupling and backlash from the node's travel (range of its position): a coupling whose
    stiffness at intensity 1 lets the force through the port (its peak, for the force method)
    deflect it by the whole travel (scale = (F/travel)/c_reg, the fraction of c_reg left), a play
    whose half width at intensity 1 is the travel (scale = 2 x travel)."""
    if method == "base-unit":
        if est.kind == "backlash":
            return _base_unit(est, "play")
        # a fraction of 1 left is the intact coupling: the baseline would make the fault a no-op
        est.rule = "kept: a base unit (fraction 1) would leave the coupling intact"
        return est
    if nominal.node_of(f.target) is None:
        est.rule = f"kept: port {f.target} not in the nominal model"
        return est
    comp, port = f.target.rsplit(".", 1)
    position = nominal.signal(f"{f.target}.{DOMAINS[f.domain].across}")
    travel = float(np.max(position) - np.min(position)) if position.size else 0.0
    # the element carries exactly the split-off port's through variable
    force = effort_peak(nominal.result.time, nominal.effort(comp, port, across_only=True), nominal.flow(comp, port),
                        method)
    est.figures = {"range": travel, "force": force}
    if travel <= 0.0:
        est.rule = "kept: the node does not move in the nominal run (held by a fixed flange)"
        return est
    if est.kind == "backlash":
        est.scale, est.rule = 2.0 * travel, "2 x the node's travel: the half play spans it at intensity 1"
        return est
    c_reg = float(full.components[f.element].params["c_reg"])
    est.figures.update(c_reg=c_reg, stiffness_at_1=force / travel)
    if not 0.0 < force / travel < c_reg:
        est.rule = ("kept: no force through the port in the nominal run" if force <= 0.0 else
                    "kept: the intact coupling's own deflection already spans the node's travel")
        return est
    est.scale = force / travel / c_reg
    est.rule = f"({method} through the port / travel) / c_reg: that load deflects the coupling by the travel at 1"
    return est


def _fouling(est: Estimate, f: Fault, nominal: Nominal, full: ResolvedModel, method: str) -> Estimate:
    """A fouling resistance SHORT_FACTOR times the component's own resistance 1/G: its heat flow
    falls to 1/(1 + SHORT_FACTOR) at intensity 1 when it is the only resistance in its loop. A
    conductance given as a signal input (MSL's Convection) is its largest value in the nominal run."""
    if method == "base-unit":
        return _base_unit(est, "fouling resistance at intensity 1")
    carrier = full.components[f.target]
    base = carrier.type.name.removeprefix(PREFIX)
    (behaviour,) = [b for b in BEHAVIOURS if b.kind == f.kind and base in b.types]
    if behaviour.mechanism == "input":
        signal = f"{f.target}.{behaviour.target}"
        if signal not in nominal.result:
            est.rule = f"kept: signal {signal} not in the nominal run"
            return est
        conductance = float(np.max(nominal.signal(signal)))
    else:
        conductance = float(carrier.params[behaviour.target])
    est.figures = {"conductance": conductance}
    if conductance <= 0.0:
        est.rule = "kept: the component conducts no heat (zero conductance)"
        return est
    est.scale = SHORT_FACTOR / conductance
    est.rule = f"{SHORT_FACTOR:g} x the component's resistance 1/{behaviour.target}" + (
        " (its largest value in the nominal run)" if behaviour.mechanism == "input" else "")
    return est


Estimator = Callable[[Estimate, Fault, Nominal, ResolvedModel, str], Estimate]

#: The estimator of each family a fault kind names (catalogue.FaultKind.estimator): a kind with
#: an existing rule is one catalogue record; a new rule is one function and one entry here.
ESTIMATORS: dict[str, Estimator] = {
    "sticking": _sticking,
    "grounding": _grounding,
    "bridge": _bridge,
    "across_component": _across_component,
    "contact": _contact,
    "signal_range": lambda est, f, nominal, full, method: _signal_range(est, nominal, f.target, method, False),
    "sensor_range": lambda est, f, nominal, full, method: _sensor(est, f, nominal, method, per_second=False),
    "sensor_drift": lambda est, f, nominal, full, method: _sensor(est, f, nominal, method, per_second=True),
    "parametric": _parametric,
    "gain_error": lambda est, f, nominal, full, method: _gain_error(est, nominal, f.target, method),
    "delay": lambda est, f, nominal, full, method: _delay(est, nominal, f.target, method),
    "mechanical_two_pin": _mechanical_two_pin,
    "fouling": _fouling,
    "pad_friction_loss": lambda est, f, nominal, full, method: _pad_friction_loss(est),
}


def apply(netlist: Netlist, estimates: list[Estimate]) -> Netlist:
    """The netlist with the estimated scales and their derivation written into the fault records."""
    by_name = {e.fault: e for e in estimates if e.estimated}
    faults = [f.model_copy(update={"scale": by_name[f.name].scale, "scale_method": by_name[f.name].record()})
              if f.name in by_name else f for f in netlist.faults]
    out = netlist.model_copy(update={"faults": faults})
    out._source = netlist.source
    return out

