"""The verification table: each estimated scale checked by running the model with the fault.

Per fault, its primary feature is measured in the nominal run and in runs at intensity 1 and 0.1
(a discrete fault: active only), and three claims are checked (docs/scale.md):

- maximal: at intensity 1 the intended maximal effect is reached (the feature falls below
  MAX_FRACTION of its nominal value; for accuracy loss, the deviation reaches a quarter of the
  signal's range);
- sensitive: at intensity 0.1 the feature changes by more than SENSITIVE_CHANGE but is not yet
  maximal;
- solvable: the run at intensity 1 succeeds in less than TIME_FACTOR times the nominal run's
  simulation time (compilation excluded on both sides; the nominal time counts as at least
  TIME_FLOOR, below which timer and call overheads, not stiffness, decide the ratio).

Features that a fault pulls down are measured after SETTLE_FRACTION of the run: a moving mass
needs time to stop, a charged capacitor to discharge.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sra_aug.errors import SimulationError
from sra_aug.netlist.model import Fault, Netlist
from sra_aug.scale.estimate import ACROSS_COMPONENT, CONTACTS, GROUNDING, SIGNAL_RANGE, Estimate
from sra_aug.scale.nominal import Nominal, peak, timed_run, with_all_outputs

MAX_FRACTION = 0.01
SENSITIVE_CHANGE = 0.05
TIME_FACTOR = 10.0
TIME_FLOOR = 0.05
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
    time_ratio: float | None
    solvable: bool
    message: str = ""

    @property
    def passed(self) -> bool:
        return self.maximal and self.solvable and self.sensitive is not False

    def row(self) -> dict:
        return {"fault": self.fault, "kind": self.kind, "scale": self.scale, "feature": self.feature,
                "nominal": self.nominal, "at_1": self.at_1, "at_0.1": self.at_01, "maximal": self.maximal,
                "sensitive": self.sensitive, "time_ratio": self.time_ratio, "solvable": self.solvable,
                "passed": self.passed, "message": self.message}


Feature = Callable[[Nominal], float]


def feature_of(f: Fault, est: Estimate, nominal: Nominal, full) -> tuple[str, Feature, bool] | None:
    """(description, feature of a run, True when the maximal effect is a deviation *growing* to the
    signal's range) for the fault's kind, or None where the kind has no verifiable claim."""
    key = (f.fault_class, f.domain, f.kind)
    if key[0] == "connector" and key[2] == "sticking":
        comp, port = f.target.rsplit(".", 1)
        return f"peak speed of {f.target} after {SETTLE_FRACTION:.0%} of the run", \
            lambda r: _settled_peak(r, r.effort(comp, port, across_only=True)), False
    if key in GROUNDING:
        ref = float(full.components[f.element].params[GROUNDING[key]]) if GROUNDING[key] else 0.0
        comp, port = f.target.rsplit(".", 1)
        return f"peak effort of {f.target} against its reference after {SETTLE_FRACTION:.0%}", \
            lambda r: _settled_peak(r, r.effort(comp, port, ref, across_only=True)), False
    if f.fault_class == "bridge" or key in ACROSS_COMPONENT:
        if f.fault_class == "bridge":
            a, _, b = f.target.partition("~")
        else:
            ports = [p.name for p in nominal.model.components[f.target].type.ports if p.domain == f.domain]
            a, b = (f"{f.target}.{p}" for p in ports[:2])
        (ca, pa), (cb, pb) = a.rsplit(".", 1), b.rsplit(".", 1)
        return f"peak effort difference {a} - {b} after {SETTLE_FRACTION:.0%}", \
            lambda r: _settled_peak(r, r.effort(ca, pa, across_only=True) - r.effort(cb, pb, across_only=True)), False
    if key in CONTACTS:
        comp, port = f.target.rsplit(".", 1)
        return f"peak flow through {f.target} after {SETTLE_FRACTION:.0%}", lambda r: _settled_peak(r, r.flow(comp, port)), False
    if key in SIGNAL_RANGE:
        return f"peak deviation of {f.element}.y from {f.target}", \
            lambda r: peak(r.signal(f"{f.element}.y") - r.signal(f"{f.element}.u")), True
    return None


def _settled_peak(r: Nominal, x: np.ndarray) -> float:
    t = r.result.time
    if not t.size:
        return 0.0
    return peak(x[t >= t[0] + SETTLE_FRACTION * (t[-1] - t[0])])


def verify(netlist: Netlist, estimates: list[Estimate], nominal: Nominal, full,
           progress: Callable[[str], None] | None = None) -> list[Check]:
    """The verification rows of the estimated faults of ``netlist`` (the model with the scales)."""
    recorded = with_all_outputs(netlist)
    faults = {f.name: f for f in netlist.faults}
    rows = []
    for est in estimates:
        f = faults[est.fault]
        if not est.estimated:
            continue
        feat = feature_of(f, est, nominal, full)
        if feat is None:
            continue
        if progress:
            progress(f"verifying {f.name}")
        rows.append(_check(recorded, f, est, nominal, *feat))
    return rows


def _check(netlist: Netlist, f: Fault, est: Estimate, nominal: Nominal, what: str, feature: Feature,
           growing: bool) -> Check:
    field = "active" if f.active is not None else "intensity"
    full_value = True if field == "active" else 1.0
    nom = 0.0 if growing else feature(nominal)  # an accuracy-loss element is elided when neutral: y = u
    at_1, seconds, message = _run(netlist, nominal, {f"{f.name}.{field}": full_value}, feature)
    ratio = seconds / max(nominal.seconds, TIME_FLOOR) if seconds is not None else None
    solvable = at_1 is not None and ratio is not None and ratio < TIME_FACTOR
    size = (est.figures.get("range") or est.figures.get("peak", 0.0)) if growing else nom

    def reached(v: float | None) -> bool:
        if v is None:
            return False
        return v >= DEVIATION_FRACTION * size if growing else v < MAX_FRACTION * nom

    def changed(v: float | None) -> bool:
        return v is not None and abs(v - (0.0 if growing else nom)) > SENSITIVE_CHANGE * size

    maximal = reached(at_1)
    sensitive = None
    at_01 = None
    if field == "intensity":
        at_01, _, msg01 = _run(netlist, nominal, {f"{f.name}.intensity": 0.1}, feature)
        sensitive = changed(at_01) and not reached(at_01)
        message = message or msg01
    if ratio is not None and not ratio < TIME_FACTOR:
        message = message or f"intensity 1 took {ratio:.1f}x the nominal time"
    return Check(f.name, f.kind, float(est.scale), what, nom, at_1, at_01, maximal, sensitive, ratio, solvable, message)


def _run(netlist: Netlist, nominal: Nominal, overrides: dict, feature: Feature):
    """(feature, simulation seconds, message) of one run; (None, None, why) when the solver failed."""
    try:
        result, seconds = timed_run(netlist, overrides)
    except SimulationError as err:
        return None, None, f"solver failed: {err}"
    except (ArithmeticError, ValueError) as err:  # numerical breakdown the solver did not catch itself
        return None, None, f"solver failed: {type(err).__name__}: {err}"
    if not result.ok:
        return None, None, f"solver failed: {result.message}"
    return feature(Nominal(result, nominal.model, seconds)), seconds, ""
