"""The embedded runner: scenarios in chunks on a local process pool (or in-process for one worker).

A worker that dies (killed, out of memory, a crash in native code) makes ``ProcessPoolExecutor``
fail every pending task with ``BrokenProcessPool`` and refuse new ones. The runner then builds a
new pool and reruns only the scenarios whose rows did not come back. Those run one at a time,
alone on the pool, after the rest, so that a crash is attributable: a scenario that kills its
worker twice while alone becomes a ``failed`` row instead of stopping the sweep, and no innocent
scenario is blamed for a neighbour's crash.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from sra_aug.errors import SraError
from sra_aug.sweep.evaluate import Row, ScenarioModel, evaluate_chunk, prepared
from sra_aug.sweep.plan import Scenario

#: How often a worker checks that its coordinator is still alive (seconds).
WATCHDOG_INTERVAL = 0.2


def start_method() -> str:
    """``fork`` where it is safe, else ``forkserver`` (POSIX) or ``spawn``.

    Forked workers start warm (see LocalRunner.run), but forking a process that runs other
    threads (a Dask client, a test runner's helpers) may deadlock the child on a lock one of
    those threads held (Python 3.12 warns about it): then the fork server starts the workers.
    """
    if sys.platform.startswith("linux") and threading.active_count() == 1:
        return "fork"
    return "forkserver" if os.name == "posix" else "spawn"


#: Crashes of a scenario running alone after which it is reported as failed, not retried.
MAX_LOSSES = 2
#: Consecutive pool breaks with no row finished after which the pool is deemed unable to run.
MAX_FRUITLESS = 2 * MAX_LOSSES + 2

OnRows = Callable[[list[Row]], None]


def _init_worker() -> None:
    """Set up a pool worker: Ctrl-C is the coordinator's business, and the worker dies with it.

    Ctrl-C reaches the whole process group; only the coordinator decides how to stop. If the
    coordinator is killed (``kill -9`` leaves no chance to stop the pool), the worker is
    re-parented: its parent (the coordinator, or the fork server, which exits with it) changes,
    and a watchdog thread ends the worker instead of leaving it to compute forever.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = os.getppid()
    threading.Thread(target=_watch_parent, args=(parent,), name="sra-parent-watchdog", daemon=True).start()


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent and parent != 1:
        time.sleep(WATCHDOG_INTERVAL)
    os._exit(70)  # the coordinator is gone: nobody reads this worker's rows any more


def _broken(fut: Future) -> bool:
    return isinstance(fut.exception(), BrokenProcessPool)


def chunks(scenarios: Sequence[Scenario], size: int) -> list[tuple[Scenario, ...]]:
    size = max(1, size)
    return [tuple(scenarios[i : i + size]) for i in range(0, len(scenarios), size)]


def lost_row(model: ScenarioModel, scenario: Scenario, why: str) -> Row:
    """The ``failed`` row of a scenario that keeps killing the process that runs it."""
    reqs = model.requirements
    return Row(scenario.id, scenario.values, tuple((r, -1) for r in reqs), tuple((r, None) for r in reqs), "failed", f"worker process died: {why}")


class LocalRunner:
    """Runs chunks of scenarios on ``workers`` processes; reuse one runner for several rounds.

    ``workers=1`` runs in this process (no pool): the plain loop that the benchmark compares to.
    """

    def __init__(self, workers: int | None = None, chunk_size: int = 8) -> None:
        self.workers = max(1, workers or os.cpu_count() or 1)
        self.chunk_size = chunk_size
        self._pool: ProcessPoolExecutor | None = None
        self.pools_started = 0
        self.method: str | None = None  # start method of the current pool

    def describe(self) -> str:
        return f"local pool, {self.workers} worker{'s' if self.workers != 1 else ''}"

    def __enter__(self) -> "LocalRunner":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def _get_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self.method = start_method()
            ctx = multiprocessing.get_context(self.method)
            self._pool = ProcessPoolExecutor(self.workers, mp_context=ctx, initializer=_init_worker)
            self.pools_started += 1
        return self._pool

    def _discard_pool(self) -> None:
        if self._pool is not None:
            # its workers are gone; waiting ends its manager thread before the next fork
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def run(self, model: ScenarioModel, scenarios: Sequence[Scenario], on_rows: OnRows) -> None:
        """Evaluate every scenario and hand each finished chunk's rows to ``on_rows`` (in this process)."""
        if not scenarios:
            return
        if self.workers == 1:  # in this process: chunks of the size asked for (a batch's size)
            for chunk in chunks(scenarios, self.chunk_size):
                on_rows(evaluate_chunk(model, chunk))
            return
        # several chunks per worker keep both busy to the end; small chunks lose little on a crash
        size = max(1, min(self.chunk_size, -(-len(scenarios) // (self.workers * 4))))
        if self._pool is None and start_method() == "fork":
            # prepare here: forked workers inherit the imports and the prepared model instead of
            # each paying for them (no scenario runs here: one that crashes must not end the sweep)
            prepared(model)
        queue: deque[tuple[Scenario, ...]] = deque(chunks(scenarios, size))
        suspects: deque[tuple[Scenario, int]] = deque()  # (scenario, times lost while alone)
        running: dict[Future, tuple[tuple[Scenario, ...], int | None]] = {}
        fruitless = 0
        try:
            while queue or suspects or running:
                pool = self._get_pool()
                while queue:
                    chunk = queue.popleft()
                    running[pool.submit(evaluate_chunk, model, chunk)] = (chunk, None)
                if suspects and not running:
                    # alone on the pool, a crash can only be this scenario's
                    scenario, losses = suspects.popleft()
                    running[pool.submit(evaluate_chunk, model, (scenario,))] = ((scenario,), losses)
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                broken = finished = False
                for fut in done if not any(_broken(f) for f in done) else list(running):
                    chunk, losses = running.pop(fut)
                    try:
                        rows = fut.result()
                    except BrokenProcessPool:
                        broken = True
                        if losses is None:
                            suspects.extend((s, 0) for s in chunk)
                        elif losses + 1 >= MAX_LOSSES:
                            on_rows([lost_row(model, chunk[0], f"{MAX_LOSSES} times while running this scenario alone")])
                            finished = True
                        else:
                            suspects.append((chunk[0], losses + 1))
                    else:
                        finished = True
                        on_rows(rows)
                if broken:
                    self._discard_pool()
                fruitless = 0 if finished else fruitless + broken
                if fruitless > MAX_FRUITLESS:
                    raise SraError(
                        f"the local pool broke {fruitless} times in a row without finishing a scenario: "
                        "its worker processes cannot start or keep being killed"
                    )
        except KeyboardInterrupt:
            # stop now: keep the rows that are back, end the workers (a simulation may run for
            # minutes), and leave the rest to --resume
            for fut in running:
                if fut.done() and not fut.cancelled() and fut.exception() is None:
                    on_rows(fut.result())
            self._terminate_pool()
            raise

    def _terminate_pool(self) -> None:
        pool, self._pool = self._pool, None
        if pool is None:
            return
        # ProcessPoolExecutor has no public way to stop a running task (3.14 adds one)
        for proc in list(getattr(pool, "_processes", {}).values()):
            proc.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
