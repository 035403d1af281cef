"""The verification table: each estimated scale checked by running the model with the fault.

Per fault, its primary feature is measured in the nominal run and in runs at intensity 1 and 0.1
(a discrete fault: active only), and three claims are checked (docs/scale.md):

- maximal: at intensity 1 the intended maximal effect is reached (a pulled-down feature falls
  below MAX_FRACTION of its nominal value: a stuck node's speed, a shorted node's effort, the flow
  through an open contact or a fouled wall, a brake's torque; a growing one, whose nominal value
  is 0 because the element is elided, reaches DEVIATION_FRACTION of its size: the deviation of an
  accuracy loss against the signal's range, the deflection of a loose coupling or backlash
  against the node's travel);
- sensitive: at intensity 0.1 the feature changes by more than SENSITIVE_CHANGE (of the nominal
  value, or of the size) but is not yet maximal (for sticking the change is that of the node's
  travel, integral |v| dt: a node moving from the start keeps its initial peak speed under any drag);
- solvable: the run at intensity 1 succeeds with fewer than EFFORT_FACTOR times the nominal run's
  right-hand-side evaluations (the solver's effort, the same on every machine and under any load;
  the nominal count is taken as at least EVALUATION_FLOOR, below which a few restarts at events,
  not stiffness, would decide the ratio).

Features that a fault pulls down are measured after SETTLE_FRACTION of the run: a moving mass
needs time to stop, a charged capacitor to discharge. A stuck node's speed and a contact's flow are
judged by their peak; efforts by their time-averaged magnitude (``_settled_level``), so that the
transient after a step of a source (before the short takes hold) does not count as the node's level.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sra_aug.errors import SimulationError
from sra_aug.library.domains import DOMAINS
from sra_aug.netlist.model import Fault, Netlist
from sra_aug.library.faults import catalogue
from sra_aug.scale.estimate import Estimate, family
from sra_aug.scale.nominal import Nominal, counted_run, integral, peak, with_all_outputs

MAX_FRACTION = 0.01
SENSITIVE_CHANGE = 0.05
EFFORT_FACTOR = 10.0
EVALUATION_FLOOR = 1000
#: pulled-down features are judged after this fraction of the run
SETTLE_FRACTION = 0.05
#: accuracy loss at intensity 1: the deviation reaches this fraction of the signal's range
DEVIATION_FRACTION = 0.25


@dataclass
class Check:
    """One row of the verification table."""

    fault: str
    kind: str
    scale: float
    feature: str
    nominal: float
    at_1: float | None
    at_01: float | None
    maximal: bool
    sensitive: bool | None
    effort_ratio: float | None
    solvable: bool
    message: str = ""

    @property
    def passed(self) -> bool:
        return self.maximal and self.solvable and self.sensitive is not False

    def row(self) -> dict:
        return {"fault": self.fault, "kind": self.kind, "scale": self.scale, "feature": self.feature,
                "nominal": self.nominal, "at_1": self.at_1, "at_0.1": self.at_01, "maximal": self.maximal,
                "sensitive": self.sensitive, "effort_ratio": self.effort_ratio, "solvable": self.solvable,
                "passed": self.passed, "message": self.message}


Feature = Callable[[Nominal], float]


@dataclass(frozen=True)
class Claim:
    """What is measured for one fault: its primary feature, and (sticking) a second feature for the
    sensitivity claim. ``growing``: the maximal effect is a deviation growing from 0 (the element is
    elided in the nominal run) to a size: the signal's range for an accuracy loss, the node's
    travel for a loose coupling or backlash."""

    what: str
    feature: Feature
    sensitivity: Feature | None = None
    growing: bool = False


def claim_of(f: Fault, nominal: Nominal, full) -> Claim | None:
    """The claim checked for the fault's kind (by its estimator family), or None where the kind
    has no verifiable claim."""
    fam = family(f)
    settled = f"after {SETTLE_FRACTION:.0%} of the run"
    if fam == "sticking":
        comp, port = f.target.rsplit(".", 1)
        # a node moving from the start keeps its early peak at 0.1: its travel shows the drag
        return Claim(f"peak speed of {f.target} {settled} (sensitivity: travel)",
                     lambda r: _settled_peak(r, r.effort(comp, port, across_only=True)),
                     lambda r: integral(r.result.time, np.abs(r.effort(comp, port, across_only=True))))
    if fam == "grounding":
        reference = catalogue.of_fault(f.fault_class, f.domain, f.kind).reference
        ref = float(full.components[f.element].params[reference]) if reference else 0.0
        comp, port = f.target.rsplit(".", 1)
        return Claim(f"mean |effort| of {f.target} against its reference {settled}",
                     lambda r: _settled_level(r, r.effort(comp, port, ref, across_only=True)))
    if fam in ("bridge", "across_component"):
        if fam == "bridge":
            a, _, b = f.target.partition("~")
        else:
            ports = [p.name for p in nominal.model.components[f.target].type.ports if p.domain == f.domain]
            a, b = (f"{f.target}.{p}" for p in ports[:2])
        (ca, pa), (cb, pb) = a.rsplit(".", 1), b.rsplit(".", 1)
        return Claim(f"mean |effort difference| {a} - {b} {settled}",
                     lambda r: _settled_level(r, r.effort(ca, pa, across_only=True)
                                             - r.effort(cb, pb, across_only=True)))
    if fam == "contact":
        comp, port = f.target.rsplit(".", 1)
        # the peak: a charging capacitor takes the same charge through any contact that is not open
        return Claim(f"peak flow through {f.target} {settled}", lambda r: _settled_peak(r, r.flow(comp, port)))
    if fam in ("signal_range", "gain_error", "delay"):
        return Claim(f"peak deviation of {f.element}.y from {f.target}",
                     lambda r: peak(r.signal(f"{f.element}.y") - r.signal(f"{f.element}.u")), growing=True)
    if fam == "mechanical_two_pin":
        # the element is elided in the nominal run: its nominal deflection is 0
        rel = f"{f.element}.{DOMAINS[f.domain].rel}"
        return Claim(f"peak |{rel}| (deflection against the node's travel)",
                     lambda r: peak(r.signal(rel)), growing=True)
    if fam == "fouling":
        port = next(p.name for p in nominal.model.components[f.target].type.ports if p.domain == "thermal")
        return Claim(f"peak heat flow through {f.target}.{port} {settled}",
                     lambda r: _settled_peak(r, r.flow(f.target, port)))
    if fam == "pad_friction_loss":
        return Claim(f"peak torque through {f.target}.flange_a {settled}",
                     lambda r: _settled_peak(r, r.flow(f.target, "flange_a")))
    return None


def _settled(r: Nominal, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = r.result.time
    keep = t >= t[0] + SETTLE_FRACTION * (t[-1] - t[0]) if t.size else np.zeros(0, bool)
    return t[keep], x[keep]


def _settled_peak(r: Nominal, x: np.ndarray) -> float:
    return peak(_settled(r, x)[1])


def _settled_level(r: Nominal, x: np.ndarray) -> float:
    """The level of |x| over the settled window: its time average, each output interval weighted
    by the value at its end. The value at an interval's start may be the state an event has just
    set (a source's step before the short takes hold, a transient the solver resolves far below the
    output interval); interpolating from it would count that unresolved spike as level."""
    t, y = _settled(r, x)
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    return float(np.sum(np.diff(t) * np.abs(y[1:]))) / span if span > 0 else peak(y)


def verify(netlist: Netlist, estimates: list[Estimate], nominal: Nominal, full,
           progress: Callable[[str], None] | None = None) -> list[Check]:
    """The verification rows of the estimated faults of ``netlist`` (the model with the scales)."""
    recorded = with_all_outputs(netlist)
    faults = {f.name: f for f in netlist.faults}
    rows = []
    for est in estimates:
        f = faults[est.fault]
        claim = claim_of(f, nominal, full) if est.estimated else None
        if claim is None:
            continue
        if progress:
            progress(f"verifying {f.name}")
        rows.append(_check(recorded, f, est, nominal, claim))
    return rows


def _check(netlist: Netlist, f: Fault, est: Estimate, nominal: Nominal, claim: Claim) -> Check:
    field = "active" if f.active is not None else "intensity"
    full_value = True if field == "active" else 1.0
    # the element of a growing feature is elided when neutral (y = u, a rigid connection): nominal 0
    nom = 0.0 if claim.growing else claim.feature(nominal)
    size = (est.figures.get("range") or est.figures.get("peak", 0.0)) if claim.growing else nom

    def reached(v: float | None) -> bool:
        if v is None:
            return False
        return v >= DEVIATION_FRACTION * size if claim.growing else v < MAX_FRACTION * nom

    run_1 = measure(netlist, nominal, {f"{f.name}.{field}": full_value}, claim)
    ratio = run_1.evaluations / max(nominal.evaluations, EVALUATION_FLOOR) if run_1.evaluations is not None else None
    solvable = run_1.value is not None and ratio is not None and ratio < EFFORT_FACTOR
    message = run_1.message
    sensitive = at_01 = None
    if field == "intensity":
        run_01 = measure(netlist, nominal, {f"{f.name}.intensity": 0.1}, claim)
        at_01 = run_01.value
        if claim.sensitivity is not None:
            base = claim.sensitivity(nominal)
            changed = run_01.second is not None and abs(run_01.second - base) > SENSITIVE_CHANGE * base
        else:
            changed = at_01 is not None and abs(at_01 - nom) > SENSITIVE_CHANGE * size
        sensitive = changed and not reached(at_01)
        message = message or run_01.message
    if ratio is not None and not ratio < EFFORT_FACTOR:
        message = message or f"intensity 1 took {ratio:.1f}x the nominal run's solver effort"
    return Check(f.name, f.kind, float(est.scale), claim.what, nom, run_1.value, at_01, reached(run_1.value),
                 sensitive, ratio, solvable, message)


@dataclass
class Measured:
    """The claim's features of one run (None where the solver failed), its effort and message."""

    value: float | None
    second: float | None
    evaluations: int | None
    message: str


def measure(netlist: Netlist, nominal: Nominal, overrides: dict, claim: Claim) -> Measured:
    """The claim's features of one run, with its solver effort; None values when the solver failed."""
    try:
        result, evaluations = counted_run(netlist, overrides)
    except SimulationError as err:
        return Measured(None, None, None, f"solver failed: {err}")
    except (ArithmeticError, ValueError) as err:  # numerical breakdown the solver did not catch itself
        return Measured(None, None, None, f"solver failed: {type(err).__name__}: {err}")
    if not result.ok:
        return Measured(None, None, None, f"solver failed: {result.message}")
    view = Nominal(result, nominal.model, evaluations)
    second = claim.sensitivity(view) if claim.sensitivity is not None else None
    return Measured(claim.feature(view), second, evaluations, "")
