"""Run-based correction of the scales whose verification row missed a claim.

An amplitude estimate reads the surroundings of a fault at the run's dominant time scale; where
they are not what it assumes (a reactive node whose settled level depends on the resistance behind
an inductor, a vehicle whose momentum a brake-sized friction cannot stop in time, a node that a
viscous coupling pins long before intensity 1), its row fails. The verification runs have
measured the fault's response, so the correction searches the scale on that response, with the
model (compiled once: the scale is a run-time parameter) as the judge:

- *strength* kinds, whose effect depends on ``intensity * scale`` only (shorts, leaks and heat
  losses, bridges and couplings, a capacitor's leakage, fouling, sticking): the row's two runs are two
  samples of one level curve rho(g), g = intensity * scale, rho = feature / nominal feature,
  falling with g. The claims ask rho(S) < MAX_FRACTION <= rho(S/10): the scale must lie in
  (g*, 10 g*], g* the strength at which the level crosses MAX_FRACTION. The search brackets g*
  by runs at intensity 1 (log-log interpolation; a factor of EXPAND per step outside the known
  samples) until a bracket [lo, hi] is at most BRACKET wide, then sets S = sqrt(10 lo hi), which
  lies in the interval for any monotone curve (S >= hi and S/10 <= lo hold for any bracket up to
  10 wide; the narrower one leaves a margin). A discrete fault (a resistor's
  short) has no run at 0.1: S = DISCRETE_MARGIN * hi.
- *contacts* (loose contact, obstruction, contact loss) are open at intensity 1 whatever the
  scale; the scale decides the flow at 0.1, which must change by more than SENSITIVE_CHANGE and not
  reach MAX_FRACTION. The search runs at intensity 0.1 for the scale at which the flow is
  inside CONTACT_BAND of its nominal value, aiming at CONTACT_TARGET.

A run that fails counts as too strong (stiffness grows with the scale); a slow run still measures
its level, and the time claim is judged on the corrected row.
At most MAX_RUNS runs per fault; the corrected scale is verified again and kept only when its row
passes, or misses less. The rule records the correction and the figures ``level_at_1`` (the level
of the first row) and ``runs`` (how many searched).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from sra_aug.netlist.model import Fault, Netlist
from sra_aug.scale.estimate import Estimate, apply, family
from sra_aug.scale.nominal import Nominal, with_all_outputs
from sra_aug.scale.verify import MAX_FRACTION, Check, claim_of, measure, verify

MAX_RUNS = 8
#: step of the search outside the sampled strengths
EXPAND = 10.0
#: the search stops when it has bracketed the crossing this closely: S = sqrt(10 lo hi) then clears both
#: claims by a factor sqrt(10/BRACKET) (1.6), a margin against noise in the measured levels
BRACKET = 4.0
#: a discrete fault has no sensitivity claim: its scale is this margin over the bracket's strong end
DISCRETE_MARGIN = 3.0
#: the flow through a contact at intensity 0.1, relative to nominal, that the contact search aims at,
#: and the band it accepts: clearly changed (the claim asks more than SENSITIVE_CHANGE), far from open
CONTACT_TARGET = 0.7
CONTACT_BAND = (0.3, 0.9)
#: levels are floored here for the logarithms (a flow or an effort driven to exactly zero)
LEVEL_FLOOR = 1e-15


def strength_kind(f: Fault) -> bool:
    """Kinds whose effect is a function of intensity*scale alone."""
    return family(f) in ("grounding", "bridge", "across_component", "fouling", "sticking")


def contact_kind(f: Fault) -> bool:
    return family(f) == "contact"


@dataclass
class Curve:
    """Samples (strength, level) of a level curve that falls with the strength."""

    samples: list[tuple[float, float]] = field(default_factory=list)

    def add(self, strength: float, level: float) -> None:
        self.samples.append((strength, max(level, LEVEL_FLOOR)))
        self.samples.sort()

    def bracket(self, target: float) -> tuple[tuple[float, float] | None, tuple[float, float] | None]:
        """The strongest sample at or above ``target`` and the weakest below it."""
        above = [s for s in self.samples if s[1] >= target]
        below = [s for s in self.samples if s[1] < target]
        return (max(above) if above else None), (min(below) if below else None)

    def next_strength(self, target: float) -> float:
        """Where to sample next: the log-log interpolation of the crossing inside the bracket
        (kept a fifth of the bracket away from its ends), or EXPAND beyond the known samples."""
        lo, hi = self.bracket(target)
        if lo is None:
            return hi[0] / EXPAND
        if hi is None:
            return lo[0] * EXPAND
        (g0, r0), (g1, r1) = lo, hi
        x0, x1 = math.log(g0), math.log(g1)
        y0, y1 = math.log(r0), math.log(r1)
        x = x0 + (math.log(target) - y0) * (x1 - x0) / (y1 - y0) if y1 != y0 else 0.5 * (x0 + x1)
        margin = 0.2 * (x1 - x0)
        return math.exp(min(max(x, x0 + margin), x1 - margin))


def refinable(check: Check, f: Fault) -> bool:
    """A row that missed a claim a scale can fix: strength kinds that were not maximal at 1, were
    already maximal at 0.1 or failed to run, and contacts that were not sensitive at 0.1. A row
    whose nominal feature is 0 has nothing a scale could pull down; one that missed only the time
    claim is left as it is (a weaker scale would not make a stiff model fast)."""
    if check.passed or not check.nominal > 0.0:
        return False
    if check.maximal and check.sensitive is not False:
        return False
    if strength_kind(f):
        return True
    return contact_kind(f) and check.sensitive is False


def _level(value: float | None, nominal: float) -> float | None:
    return None if value is None or nominal <= 0.0 else value / nominal


def search_strength(est: Estimate, check: Check, discrete: bool,
                    run: Callable[[float, float], float | None]) -> tuple[float | None, int]:
    """(corrected scale, runs) of a strength kind; None when no bracket was found. ``run(scale,
    intensity)`` is the level of one run, None where it failed."""
    curve = Curve()
    first = _level(check.at_1, check.nominal)
    if first is not None:
        curve.add(est.scale, first)
    if not discrete and check.at_01 is not None:
        curve.add(0.1 * est.scale, _level(check.at_01, check.nominal))
    ceiling = est.scale if first is None else math.inf  # strengths at or above this failed to run
    runs = 0
    while runs < MAX_RUNS:
        lo, hi = curve.bracket(MAX_FRACTION)
        if discrete and hi is not None:
            return DISCRETE_MARGIN * hi[0], runs
        if lo is not None and hi is not None and hi[0] <= BRACKET * lo[0]:
            return math.sqrt(10.0 * lo[0] * hi[0]), runs
        if not curve.samples:
            g = est.scale / EXPAND
        else:
            g = curve.next_strength(MAX_FRACTION)
        if g >= ceiling:
            below = [s[0] for s in curve.samples if s[0] < ceiling]
            g = math.sqrt(ceiling * max(below)) if below else ceiling / EXPAND
        runs += 1
        level = run(g, 1.0)
        if level is None:
            ceiling = min(ceiling, g)
            continue
        curve.add(g, level)
    return None, runs


def search_contact(est: Estimate, check: Check,
                   run: Callable[[float, float], float | None]) -> tuple[float | None, int]:
    """(corrected scale, runs) of a contact: a scale whose flow at intensity 0.1 is inside the band
    the sensitivity claim allows, searched towards CONTACT_TARGET of its nominal value."""
    curve = Curve()
    if check.at_01 is not None:
        curve.add(est.scale, _level(check.at_01, check.nominal))
    runs = 0
    while runs < MAX_RUNS:
        # without a sample the run at 0.1 failed: start weaker
        g = curve.next_strength(CONTACT_TARGET) if curve.samples else est.scale / EXPAND
        runs += 1
        level = run(g, 0.1)
        if level is None:
            return None, runs
        curve.add(g, level)
        if CONTACT_BAND[0] <= level < CONTACT_BAND[1]:
            return g, runs
    return None, runs


def correct(netlist: Netlist, est: Estimate, check: Check, f: Fault, nominal: Nominal, full) -> tuple[Estimate, Check] | None:
    """The corrected estimate and its verification row, or None when the search found nothing."""
    claim = claim_of(f, nominal, full)
    recorded = with_all_outputs(netlist)

    def run(scale: float, intensity: float) -> float | None:
        value_field = "active" if f.active is not None else "intensity"
        overrides = {f"{f.name}.{value_field}": True if value_field == "active" else intensity, f"{f.name}.scale": scale}
        measured = measure(recorded, nominal, overrides, claim)
        if measured.value is None:
            return None
        return _level(measured.value, check.nominal)

    if strength_kind(f):
        scale, runs = search_strength(est, check, f.active is not None, run)
    else:
        scale, runs = search_contact(est, check, run)
    if scale is None:
        return None
    scale = float(f"{scale:.4g}")
    first = _level(check.at_1, check.nominal) if strength_kind(f) else _level(check.at_01, check.nominal)
    figures = {**est.figures, "runs": float(runs)}
    if first is not None:
        figures["level_at_1" if strength_kind(f) else "level_at_0.1"] = first
    where = "intensity 1" if strength_kind(f) else "intensity 0.1"
    new = replace(est, scale=scale, figures=figures,
                  rule=f"{est.rule}, corrected by {runs} run(s) of the model at {where} (was {est.scale:.4g})")
    (row,) = verify(apply(netlist, [new]), [new], nominal, full)
    return new, row


def _better(new: Check, old: Check) -> bool:
    """The new row meets more claims (solvable, maximal, sensitive); on a tie, the earlier claim wins."""
    if new.passed:
        return True
    if old.passed:
        return False
    score = lambda c: (c.solvable, c.maximal, c.sensitive is not False)  # noqa: E731
    return (sum(score(new)), score(new)) > (sum(score(old)), score(old))


def calibrate(netlist: Netlist, estimates: list[Estimate], checks: list[Check], nominal: Nominal, full,
              progress: Callable[[str], None] | None = None) -> tuple[Netlist, list[Estimate], list[Check]]:
    """Correct every estimate whose row missed a claim a scale can fix; keep what improved."""
    faults = {f.name: f for f in netlist.faults}
    by_fault = {c.fault: c for c in checks}
    ests = list(estimates)
    rows = dict(by_fault)
    for i, est in enumerate(ests):
        check = by_fault.get(est.fault)
        f = faults[est.fault]
        if check is None or not refinable(check, f):
            continue
        if progress:
            progress(f"correcting {est.fault}")
        found = correct(netlist, est, check, f, nominal, full)
        if found is not None and _better(found[1], check):
            ests[i], rows[est.fault] = found
    return apply(netlist, ests), ests, [rows[c.fault] for c in checks]
