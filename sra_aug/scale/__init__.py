"""Fault scale estimation from one nominal run (the paper's section 2.3), and its verification.

``scale_model`` runs the model once with every fault neutral, estimates each fault's scale from
the amplitudes of the variables around it (:mod:`sra_aug.scale.estimate`), writes the scales and
their derivation into the fault records, and checks each estimate by simulation
(:mod:`sra_aug.scale.verify`); a scale whose row missed a claim is corrected by a search on the
fault's measured response (:mod:`sra_aug.scale.calibrate`). docs/scale.md describes the rules and
the claims.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass

from sra_aug.errors import InputError
from sra_aug.netlist.model import Netlist
from sra_aug.scale.calibrate import calibrate
from sra_aug.scale.estimate import Estimate, apply, estimate_all
from sra_aug.scale.nominal import METHODS, Nominal
from sra_aug.scale.verify import Check, verify


@dataclass
class ScaleOutcome:
    """The model with the estimated scales, the estimates, the verification rows and the nominal run."""

    netlist: Netlist
    estimates: list[Estimate]
    checks: list[Check]
    nominal: Nominal


def scale_model(netlist: Netlist, method: str = "force", faults: list[str] | None = None, check: bool = True,
                progress: Callable[[str], None] | None = None) -> ScaleOutcome:
    """Estimate (and, with ``check``, verify) the scales of ``faults`` (default: all) by ``method``."""
    from sra_aug.netlist.resolve import resolve

    if method not in METHODS:
        raise InputError(f"unknown scale method {method!r} (known: {', '.join(METHODS)})")
    if not netlist.faults:
        raise InputError("the model has no faults (augment it first: sra augment)")
    known = [f.name for f in netlist.faults]
    for name in faults or []:
        if name not in known:
            hint = difflib.get_close_matches(name, known, n=1)
            kinds = sorted({f.kind for f in netlist.faults})
            raise InputError(f"--faults: the model has no fault named {name!r}" + (f" (did you mean {hint[0]!r}?)" if hint else "")
                             + f"; its {len(known)} faults are of the kinds {', '.join(kinds)} (list them: sra faults MODEL)")
    full = resolve(netlist)
    if progress:
        progress("nominal run")
    nominal = Nominal.simulate(netlist)
    estimates = estimate_all(netlist, nominal, full, method, faults)
    scaled = apply(netlist, estimates)
    if not check:
        return ScaleOutcome(scaled, estimates, [], nominal)
    checks = verify(scaled, estimates, nominal, full, progress)
    scaled, estimates, checks = calibrate(scaled, estimates, checks, nominal, full, progress)
    return ScaleOutcome(scaled, estimates, checks, nominal)


__all__ = ["METHODS", "Check", "Estimate", "ScaleOutcome", "scale_model"]
