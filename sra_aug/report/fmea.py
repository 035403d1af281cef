"""An FMEA draft from a sweep: for each fault, which requirements it breaks and from which value.

Read from the single-fault rows (all other swept faults nominal), so each line is the effect of
one failure mode alone. ``violated_from`` is the smallest swept value at which the requirement is
violated; ``undecided_from`` and ``failed_from`` likewise for undecided results and failed runs
(kept apart: neither counts as fulfilled nor as violated). ``largest_margin_loss`` is the largest
drop of the requirement's margin below its nominal margin over the fault's values. Severity,
occurrence, detection and actions are left for the engineer.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from sra_aug.atomic import atomic_write_text
from sra_aug.report.plots import single_fault_series
from sra_aug.sweep.table import SweepTable, format_value

ENGINEER_COLUMNS = ("effect", "severity", "occurrence", "detection", "action")


@dataclass(frozen=True)
class FmeaLine:
    fault: str
    column: str
    kind: str
    target: str
    requirement: str
    violated_from: float | None
    undecided_from: float | None
    failed_from: float | None
    largest_margin_loss: float | None


def fmea_lines(table: SweepTable, faults: Mapping[str, Mapping] | None = None) -> list[FmeaLine]:
    """One line per (fault, requirement) that the fault breaks; one line for a fault that breaks none.

    ``faults`` (fault name -> record with 'kind' and 'target', from the manifest) fills the
    failure-mode columns.
    """
    faults = faults or {}
    lines = []
    for column in table.columns:
        fault = column.rsplit(".", 1)[0]
        info = faults.get(fault, {})
        s = single_fault_series(table, column)
        nominal = next((r for x, r in zip(s.x, s.rows) if x == 0.0), None)
        found = False
        for req in table.requirements:
            def first(pred):
                return next((x for x, r in zip(s.x, s.rows) if pred(r)), None)

            violated = first(lambda r: r.status == "ok" and r.check(req) == 0)
            undecided = first(lambda r: r.status == "ok" and r.check(req) == -1)
            failed = first(lambda r: r.status == "failed")
            loss = None
            if nominal is not None and nominal.margin(req) is not None:
                drops = [nominal.margin(req) - r.margin(req) for r in s.rows if r.margin(req) is not None]
                loss = max(drops) if drops else None
            if violated is None and undecided is None and failed is None:
                continue
            found = True
            lines.append(FmeaLine(fault, column, info.get("kind", ""), info.get("target", ""), req, violated, undecided, failed, loss))
        if not found:
            lines.append(FmeaLine(fault, column, info.get("kind", ""), info.get("target", ""), "", None, None, None, None))
    return lines


def fmea_csv(lines: Sequence[FmeaLine]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        ["fault", "swept", "kind", "target", "requirement", "violated_from", "undecided_from", "failed_from", "largest_margin_loss", *ENGINEER_COLUMNS]
    )
    for ln in lines:
        w.writerow(
            [ln.fault, ln.column, ln.kind, ln.target, ln.requirement or "(none violated in the swept range)",
             format_value(ln.violated_from), format_value(ln.undecided_from), format_value(ln.failed_from),
             format_value(ln.largest_margin_loss), *("" for _ in ENGINEER_COLUMNS)]
        )
    return buf.getvalue()


def write_fmea(path: str | Path, lines: Sequence[FmeaLine]) -> None:
    atomic_write_text(path, fmea_csv(lines))
