"""Running a sweep end to end: manifest, journal, runner, optional threshold search, final table.

:func:`run_sweep` is the one way to run a plan. It checks a resume against the manifest (same
model hash, same plan), skips every scenario already in the journal or the finished table,
records rows as they arrive (only here, in the client, keyed by scenario id: a chunk that ran
twice cannot duplicate a row), and writes the sorted table atomically at the end. The journal's
lock (:class:`~sra_aug.sweep.table.Journal`) is held from the first check to the final table, so
two sweeps (or two resumes) never write one output.
"""

from __future__ import annotations

import gc
import threading
from collections.abc import Callable, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from sra_aug import __version__
from sra_aug.errors import InputError
from sra_aug.netlist.model import Netlist
from sra_aug.sweep.evaluate import Row, ScenarioModel
from sra_aug.sweep.plan import Axis, Plan, Scenario, pruned_pairs_stage, value_key
from sra_aug.sweep.table import Journal, make_table, read_manifest, read_table, sidecar, write_manifest
from sra_aug.sweep.threshold import Threshold, search_thresholds, write_thresholds

#: Called with the number of new scenarios queued (total grows in stages) and with rows done.
Progress = Callable[[str, int], None]


@dataclass
class SweepOutcome:
    """What a finished sweep produced."""

    table: Path
    rows: list[Row]
    computed: int
    resumed: int
    thresholds: list[Threshold] = field(default_factory=list)

    @property
    def failed(self) -> int:
        return sum(r.status == "failed" for r in self.rows)


class _Store:
    """Rows by id and by values; appends each new row to the journal once."""

    def __init__(self, journal: Journal, rows: dict[str, Row], progress: Progress | None) -> None:
        self.journal = journal
        self.by_id = dict(rows)
        self.by_key = {_key(r): r for r in rows.values()}
        self.progress = progress
        self.computed = 0

    def add(self, rows: list[Row]) -> None:
        new = []
        for row in rows:
            if row.scenario in self.by_id:
                continue  # a chunk that ran twice (Dask retry, lost worker)
            new.append(row)
            self.by_id[row.scenario] = row
            self.by_key[_key(row)] = row
            self.computed += 1
        self.journal.append(new)  # before progress, which may stop the sweep (a cancel)
        for row in new if self.progress else ():
            self.progress("failed" if row.status == "failed" else "done", 1)

    def todo(self, scenarios: Sequence[Scenario]) -> list[Scenario]:
        return [s for s in scenarios if s.id not in self.by_id]


def _key(row: Row) -> tuple:
    return value_key(row.values)


def manifest_for(model: ScenarioModel, plan: Plan, model_info: dict | None, tol: float | None) -> dict:
    return {
        "tool": "sra",
        "version": __version__,
        "model": {"digest": model.digest, **(model_info or {})},
        "requirements": list(model.requirements),
        "columns": plan.columns,
        "plan": {**plan.to_dict(), "digest": plan.digest(), "size": len(plan.scenarios)},
        "threshold_tolerance": tol,
    }


_FROZEN = [0]  # sweeps of this process inside frozen_heap()
_FROZEN_LOCK = threading.Lock()


@contextmanager
def frozen_heap():
    """The objects that exist when a sweep starts (modules, the netlist, compiled models) are kept
    out of the cyclic garbage collector's way while it runs (``gc.freeze``), and handed back after
    it (``gc.unfreeze``: nothing that was garbage is kept for good). A sweep's scenarios leave
    results behind, which at some point set off a full collection; in a process with the
    simulation stack imported, that traversed ~90,000 objects for ~60 ms of CPU, a fifth of a
    1,000-scenario batched drivetrain sweep. Its collections now traverse the sweep's own objects."""
    with _FROZEN_LOCK:
        _FROZEN[0] += 1
        if _FROZEN[0] == 1:
            gc.freeze()
    try:
        yield
    finally:
        with _FROZEN_LOCK:
            _FROZEN[0] -= 1
            if not _FROZEN[0]:
                gc.unfreeze()


def run_sweep(
    model: ScenarioModel,
    plan: Plan,
    table: str | Path,
    runner,
    *,
    resume: bool = False,
    threshold_tol: float | None = None,
    model_info: dict | None = None,
    progress: Progress | None = None,
) -> SweepOutcome:
    """Run ``plan`` on ``runner`` (LocalRunner or DaskRunner) and write ``table`` and its sidecars.

    ``threshold_tol`` also runs the threshold search and writes ``<table>.thresholds.csv``.
    ``model_info`` (name, source path, fault records) goes into the manifest.
    """
    table = Path(table)
    journal = Journal(sidecar(table, "journal.jsonl"))
    manifest = manifest_for(model, plan, model_info, threshold_tol)
    rows: dict[str, Row] = {}
    journal.open(fresh=not resume)  # locks the output: one sweep writes a table at a time
    try:
        if resume:
            old = read_manifest(table)
            if old is None:
                raise InputError(f"--resume: no sweep at {table} (its manifest {sidecar(table, 'manifest.json')} is missing)")
            if old["model"]["digest"] != model.digest:
                raise InputError(f"--resume: the sweep at {table} was made from a different model")
            if old["plan"]["digest"] != plan.digest():
                raise InputError(f"--resume: the sweep at {table} was made with a different plan")
            if table.exists() and old.get("complete"):
                rows = {r.scenario: r for r in read_table(table).rows}
            for sid, row in journal.load().items():
                rows.setdefault(sid, row)
        write_manifest(table, manifest)
    except BaseException:
        if resume:
            journal.close()
        else:
            journal.remove()
        raise
    store = _Store(journal, rows, progress)
    resumed = len(rows)

    def run(scenarios: list[Scenario]) -> None:
        todo = store.todo(scenarios)
        if progress:
            progress("total", len(todo))
        runner.run(model, todo, store.add)

    with frozen_heap():  # the scenarios and the table
        try:
            run(plan.scenarios)
            if plan.mode == "pruned-pairs":
                ok = {s.key(): store.by_id[s.id].status == "ok" and all(v == 1 for _, v in store.by_id[s.id].checks) for s in plan.scenarios}
                run(pruned_pairs_stage(plan, ok))
            thresholds: list[Threshold] = []
            if threshold_tol is not None:
                thresholds = search_thresholds(plan.axes, model.requirements, store.by_key, run, threshold_tol)
        except InputError:
            if not resume:  # the model or plan is bad: its rows are worth nothing, leave nothing behind
                journal.remove()
                sidecar(table, "manifest.json").unlink(missing_ok=True)
            raise
        except BaseException:
            journal.close()  # interrupted or crashed: the journal stays for --resume
            raise
        try:  # still locked: the table is written by this sweep alone
            final = make_table(plan.columns, model.requirements, store.by_id.values())
            final.save(table)
            if threshold_tol is not None:
                write_thresholds(sidecar(table, "thresholds.csv"), thresholds)
            write_manifest(table, {**manifest, "complete": True, "rows": len(final.rows)})
        except BaseException:
            journal.close()
            raise
    journal.remove()
    return SweepOutcome(table, final.rows, store.computed, resumed, thresholds)


def model_record(netlist: Netlist, path: Path, axes: Sequence[Axis]) -> dict:
    """The manifest's record of the swept model: name, file and the swept faults' records
    (what `sra report` and `sra fmea` name them by)."""
    records = {f.name: {"class": f.fault_class, "kind": f.kind, "domain": f.domain, "target": f.target}
               for f in netlist.faults}
    return {"name": netlist.model, "path": str(Path(path).resolve()), "faults": {a.fault: records[a.fault] for a in axes}}
