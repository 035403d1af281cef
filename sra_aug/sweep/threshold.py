"""Threshold search: the critical intensity at which a requirement's result flips, per fault.

For each continuous fault (all other swept faults nominal) and each requirement, bisection on
the intensity between the axis bounds, to a tolerance. Outcomes are categories: ``1``, ``0``,
``-1`` (undecided) and ``failed`` — the search brackets the first change away from the outcome
at the lower bound, so an undecided or failed run is a change of its own and never counts as
fulfilled. The table tells the flips apart (``becomes``): only a flip to violated is written as a
``critical_intensity``; a flip to undecided or failed has its ``flip_intensity`` alone. Runs already in the sweep (the one-at-a-time grid, other searches) are reused: the
bracket starts from the tightest pair of known points, and only missing points are run, all
searches of a round together so that a pool or cluster runs them in parallel. The search assumes
one flip in the range; a non-monotone effect shows as a bracket around the first flip found.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from sra_aug.atomic import atomic_write_text
from sra_aug.errors import InputError, SourcePos, file_pos, os_input_error
from sra_aug.sweep.evaluate import Row
from sra_aug.sweep.plan import Axis, Scenario, value_key
from sra_aug.sweep.table import format_value


def category(row: Row, requirement: str) -> str:
    """The outcome of a row for one requirement: '1', '0', '-1' or 'failed'."""
    return "failed" if row.status == "failed" else str(row.check(requirement))


#: What a requirement becomes at a flip, by the category above it.
BECOMES = {"0": "violated", "-1": "undecided", "failed": "failed", "1": "fulfilled"}


@dataclass(frozen=True)
class Threshold:
    """Where a requirement's outcome flips: ``critical`` is the middle of the final bracket
    (None when nothing flips in range). Only a flip to ``0`` is a *critical intensity* (the
    requirement becomes violated); a flip to undecided or failed says the requirement stops
    being decidable there, which is no violation (see :attr:`becomes`)."""

    fault: str
    requirement: str
    critical: float | None
    lower: float
    upper: float
    below: str
    above: str
    runs: int
    reused: int

    @property
    def becomes(self) -> str:
        """'violated', 'undecided', 'failed' or 'fulfilled' at the flip; '' when nothing flips."""
        return "" if self.critical is None else BECOMES[self.above]

    @property
    def violated_at(self) -> float | None:
        """The critical intensity: the flip point if the requirement becomes violated there."""
        return self.critical if self.becomes == "violated" else None


def single_values(axes: Sequence[Axis], index: int, x: float) -> tuple:
    """Values of the scenario with axis ``index`` at ``x`` and every other axis nominal."""
    return value_key((a.column, x if i == index else a.nominal) for i, a in enumerate(axes))


def threshold_id(axis: Axis, x: float) -> str:
    return f"t-{axis.fault}-{format_value(x)}"


def search_thresholds(
    axes: Sequence[Axis],
    requirements: Sequence[str],
    rows: Mapping[tuple, Row],
    evaluate: Callable[[list[Scenario]], None],
    tol: float = 0.01,
) -> list[Threshold]:
    """Bisect every (continuous fault, requirement) pair; ``evaluate`` adds rows to ``rows``.

    ``rows`` maps a scenario's value key (:func:`sra_aug.sweep.plan.value_key`) to its row.
    """
    if tol <= 0:
        raise ValueError("tolerance must be positive")
    axes = list(axes)
    targets = [(i, r) for i, a in enumerate(axes) if a.quantity == "intensity" and a.bounds[0] < a.bounds[1] for r in requirements]
    runs = {t: 0 for t in targets}
    reused = {}
    results: dict[tuple[int, str], Threshold] = {}

    def points(i: int) -> dict[float, Row]:
        lo, hi = axes[i].bounds
        found = {}
        for key, row in rows.items():
            x = key[i][1]
            if lo <= x <= hi and key == single_values(axes, i, x):
                found[x] = row
        return found

    while True:
        needed: dict[tuple, Scenario] = {}
        for t in targets:
            if t in results:
                continue
            i, req = t
            axis = axes[i]
            lo, hi = axis.bounds
            pts = points(i)
            reused.setdefault(t, len(pts))
            want = [x for x in (lo, hi) if x not in pts]
            if not want:
                xs = sorted(pts)
                start = category(pts[lo], req)
                flip = next((k for k, x in enumerate(xs) if category(pts[x], req) != start), None)
                if flip is None:
                    results[t] = Threshold(axis.fault, req, None, lo, hi, start, start, runs[t], reused[t])
                    continue
                lower, upper = xs[flip - 1], xs[flip]
                if upper - lower <= tol:
                    above = category(pts[upper], req)
                    results[t] = Threshold(axis.fault, req, (lower + upper) / 2, lower, upper, start, above, runs[t], reused[t])
                    continue
                want = [(lower + upper) / 2]
            for x in want:
                key = single_values(axes, i, x)
                runs[t] += 1
                needed.setdefault(key, Scenario(threshold_id(axis, x), key))
        if not needed:
            break
        evaluate(list(needed.values()))
        missing = [s.id for s in needed.values() if s.key() not in rows]
        if missing:
            raise RuntimeError(f"threshold search: no row came back for {missing[0]}")
    return [results[t] for t in targets]


def thresholds_csv(thresholds: Sequence[Threshold]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["fault", "requirement", "critical_intensity", "flip_intensity", "becomes", "lower", "upper", "below", "above", "runs", "reused"])
    for t in thresholds:
        w.writerow([t.fault, t.requirement, format_value(t.violated_at), format_value(t.critical), t.becomes,
                    format_value(t.lower), format_value(t.upper), t.below, t.above, t.runs, t.reused])
    return buf.getvalue()


def write_thresholds(path: str | Path, thresholds: Sequence[Threshold]) -> None:
    atomic_write_text(path, thresholds_csv(thresholds))


#: The columns :func:`read_thresholds` needs (``critical_intensity`` and ``becomes`` follow from them).
COLUMNS = ("fault", "requirement", "flip_intensity", "lower", "upper", "below", "above", "runs", "reused")


def read_thresholds(path: str | Path) -> list[Threshold]:
    """Read a table written by :func:`write_thresholds`; a missing column or a bad cell is an
    :class:`InputError` at its ``FILE:LINE:COL`` (COL: the cell's first character as written)."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            lines = list(csv.reader(fh))
    except OSError as err:
        raise os_input_error(err, path, "read") from None
    except (UnicodeDecodeError, csv.Error) as err:
        raise InputError(f"not a thresholds table: {err}", file_pos(path)) from None
    header = lines[0] if lines else []
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise InputError(f"not a thresholds table of this sra version: no column {', '.join(missing)} "
                         "(run the sweep again to write one)", file_pos(path))
    index = {c: header.index(c) for c in COLUMNS}
    return [_threshold(path, line, rec, index) for line, rec in enumerate(lines[1:], start=2) if rec]


def _threshold(path, line: int, rec: list[str], index: dict[str, int]) -> Threshold:
    """One row of a thresholds table, each cell checked where it stands."""

    def cell(name: str, parse):
        i = index[name]
        where = SourcePos(file=str(path), line=line, col=1 + sum(len(c) + 1 for c in rec[:i]))
        if i >= len(rec):
            raise InputError(f"row has {len(rec)} cells, no {name}", SourcePos(file=str(path), line=line, col=1))
        try:
            return parse(rec[i])
        except ValueError:
            raise InputError(f"{name}: not {parse.__doc__}: {rec[i]!r}", where) from None

    return Threshold(
        cell("fault", _name), cell("requirement", _name), cell("flip_intensity", _optional_number),
        cell("lower", _number), cell("upper", _number), cell("below", _outcome), cell("above", _outcome),
        cell("runs", _count), cell("reused", _count),
    )


def _name(text: str) -> str:
    """a name"""
    if not text.strip():
        raise ValueError(text)
    return text


def _number(text: str) -> float:
    """a finite number"""
    x = float(text)
    if not math.isfinite(x):
        raise ValueError(text)
    return x


def _optional_number(text: str) -> float | None:
    """a finite number or empty"""
    return _number(text) if text else None


def _outcome(text: str) -> str:
    """an outcome (1, 0, -1 or failed)"""
    if text not in BECOMES:
        raise ValueError(text)
    return text


def _count(text: str) -> int:
    """a count (a whole number >= 0)"""
    n = int(text)
    if n < 0:
        raise ValueError(text)
    return n


def thresholds_beside(table: Path) -> list[Threshold]:
    """The thresholds file written beside a sweep table, read; none when there is none."""
    from sra_aug.sweep.table import sidecar

    p = sidecar(table, "thresholds.csv")
    return read_thresholds(p) if p.exists() else []
