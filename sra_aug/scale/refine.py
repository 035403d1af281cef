"""One correction step for conductance scales that the verification found short of their effect.

A short, leak or bridge of conductance G on a node of (Thevenin) resistance R leaves the node
1/(1 + G*R) of its effort. The estimate takes R from the nominal amplitudes, which for reactive
loads is the impedance at the run's dominant time scale (about sqrt(L/C) at an LC node), not the
resistance that the settled level depends on (at a steady state an inductor is a short and a
capacitor an open). The verification's run at intensity 1 has measured the level rho reached, so
it has measured the resistance too: R = (1/rho - 1)/G. One correction sets G = SHORT_FACTOR/R and
verifies again; it replaces the estimate only when the new row is better (passes, or reaches a
lower level). No loop: where one step is not enough, the model is not Thevenin-like and the table
says so.

Rejected: raising SHORT_FACTOR for every fault (stiffer runs everywhere to fix a few nodes), and
walking the network through inductors to the resistors behind them (the node's steady state also
depends on sources and switches the walk would have to model).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from sra_aug.netlist.model import Netlist
from sra_aug.scale.estimate import ACROSS_COMPONENT, GROUNDING, SHORT_FACTOR, Estimate, apply
from sra_aug.scale.nominal import Nominal
from sra_aug.scale.verify import Check, verify


def refinable(check: Check, key: tuple[str, str, str]) -> bool:
    """A conductance fault that ran, pulled its node down, but not below the maximal level."""
    conductance = key in GROUNDING or key[0] == "bridge" or key in ACROSS_COMPONENT
    return (conductance and check.solvable and not check.maximal and check.at_1 is not None
            and 0.0 < check.at_1 < check.nominal)


def corrected(est: Estimate, check: Check) -> Estimate:
    """The estimate with the conductance the run at intensity 1 says is needed."""
    level = check.at_1 / check.nominal
    seen = (1.0 / level - 1.0) / est.scale
    new = replace(est, scale=float(f"{SHORT_FACTOR / seen:.4g}"), figures={**est.figures, "resistance_run": seen,
                                                                            "level_at_1": level})
    new.rule = f"{est.rule}, corrected by the run at intensity 1 ({level:.2%} left: resistance {seen:.4g})"
    return new


def refine(netlist: Netlist, estimates: list[Estimate], checks: list[Check], nominal: Nominal, full,
           progress: Callable[[str], None] | None = None) -> tuple[Netlist, list[Estimate], list[Check]]:
    """Correct the conductance scales whose check missed the maximal effect; keep what improved."""
    faults = {f.name: f for f in netlist.faults}
    by_fault = {c.fault: c for c in checks}
    ests = list(estimates)
    rows = dict(by_fault)
    for i, est in enumerate(ests):
        check = by_fault.get(est.fault)
        f = faults[est.fault]
        if check is None or not refinable(check, (f.fault_class, f.domain, f.kind)):
            continue
        if progress:
            progress(f"correcting {est.fault}")
        new = corrected(est, check)
        (row,) = verify(apply(netlist, [new]), [new], nominal, full)
        if row.passed or (row.at_1 is not None and row.solvable and row.at_1 < check.at_1):
            ests[i], rows[est.fault] = new, row
    return apply(netlist, ests), ests, [rows[c.fault] for c in checks]
