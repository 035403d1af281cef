"""Long runs (scale, simulation, sweep) in background threads, so a request never waits on a solver.

A :class:`Job` counts progress the way :func:`sra_aug.sweep.execute.run_sweep` reports it (``total``,
``done``, ``failed``), and doubles as that progress callback. Cancelling sets a flag; the next
progress call raises :class:`Cancelled`, a ``KeyboardInterrupt``, which the local pool already
treats as "stop now, keep the finished rows, end the workers" — so a cancelled sweep resumes.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from sra_aug.errors import SraError


class Cancelled(KeyboardInterrupt):
    """Raised inside a job at its next progress report after Cancel was pressed."""


@dataclass
class Job:
    """One background run: its state, counts, result or error message."""

    kind: str
    status: str = "running"  # running | done | failed | cancelled
    total: int = 0
    done: int = 0
    failed: int = 0
    note: str = ""
    result: Any = None
    error: str | None = None
    started: float = field(default_factory=time.monotonic)
    finished: float | None = None
    _cancel: threading.Event = field(default_factory=threading.Event, repr=False)
    _raised: bool = field(default=False, repr=False)

    def __call__(self, what: str, n: int) -> None:
        """The sweep's progress callback; also the point where a cancel takes effect."""
        if what == "total":
            self.total += n
        elif what == "failed":
            self.failed += n
            self.done += n
        else:
            self.done += n
        self.check()

    def check(self) -> None:
        """Raise :class:`Cancelled` once, at the first check after a cancel."""
        if self._cancel.is_set() and not self._raised:
            self._raised = True
            raise Cancelled()

    def message(self, text: str) -> None:
        """A progress line from a run without counts (scale: 'nominal run', 'verify ...')."""
        self.note = text
        self.check()

    def cancel(self) -> None:
        self._cancel.set()

    @property
    def running(self) -> bool:
        return self.status == "running"

    @property
    def seconds(self) -> float:
        return (self.finished or time.monotonic()) - self.started


class Jobs:
    """At most one job of each kind at a time; the latest one of a kind stays readable."""

    def __init__(self) -> None:
        self._jobs: dict[str, Job] = {}
        self._lock = threading.Lock()

    def get(self, kind: str) -> Job | None:
        return self._jobs.get(kind)

    def start(self, kind: str, work: Callable[[Job], Any]) -> Job:
        """Run ``work(job)`` in a daemon thread; refused while a job of this kind runs."""
        with self._lock:
            old = self._jobs.get(kind)
            if old is not None and old.running:
                raise SraError(f"a {kind} run is in progress: wait for it or cancel it")
            job = self._jobs[kind] = Job(kind)
        threading.Thread(target=self._run, args=(job, work), name=f"studio-{kind}", daemon=True).start()
        return job

    @staticmethod
    def _run(job: Job, work: Callable[[Job], Any]) -> None:
        try:
            job.result = work(job)
            job.status = "done"
        except Cancelled:
            job.status = "cancelled"
        except SraError as err:
            job.error = str(err) if err.pos is not None else f"error: {err}"
            job.status = "failed"
        except Exception as err:  # a bug: shown on the page, with the place it happened
            job.error = f"internal error: {type(err).__name__}: {err}\n{traceback.format_exc(limit=4)}"
            job.status = "failed"
        finally:
            job.finished = time.monotonic()
