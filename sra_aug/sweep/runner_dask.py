"""The distributed runner: the same plan on an existing ``dask.distributed`` cluster.

Scenarios travel in chunks (10-50 per task: Dask costs a few milliseconds per task against tens
of milliseconds per simulation). A chunk whose worker is lost is rescheduled by the scheduler, and
``retries`` reruns a chunk whose task raised. Dask's ``KilledWorker`` (a task was on workers that
kept dying) blames every task on the dying worker, so those scenarios rerun one at a time, alone on
the cluster; one that still kills its worker is a ``failed`` row. A chunk may thus run twice: only
this client writes rows, keyed by scenario id (the table drops a second row for an id). Workers
keep the prepared model in their per-process cache (:func:`sra_aug.sweep.evaluate.prepared`), so
each compiles a structure once.

Every wait is bounded: Dask holds a task whose workers have all gone in its ``no-worker`` state
for as long as none comes back, so a cluster whose workers died and were not restarted (a nanny
that gave up, a machine too loaded to start them, workers dropped for missed heartbeats) would
stop the sweep forever. The runner polls the cluster while it waits; ``worker_wait`` seconds
without a single worker, or a lost scheduler, stop the run with :class:`ClusterLost` (exit 3);
the rows already handed over stay in the journal for ``--resume``.

This module never starts a cluster itself; a script that starts a ``LocalCluster`` must do it
under ``if __name__ == "__main__":`` because Dask spawns its worker processes.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Sequence

from sra_aug.errors import InputError, SraError
from sra_aug.sweep.evaluate import ScenarioModel, evaluate_chunk
from sra_aug.sweep.plan import Scenario
from sra_aug.sweep.runner_local import OnRows, chunks, lost_row


#: Seconds between two looks at the cluster while no chunk completes.
POLL = 2.0


class ClusterLost(SraError):
    """The cluster has lost its scheduler, or all its workers for longer than allowed (exit 3)."""

    exit_code = 3


class DaskRunner:
    """Runs chunks of scenarios on a Dask cluster given by address (``tcp://host:8786``) or Client.

    ``timeout`` bounds connecting to the scheduler; ``worker_wait`` how long the run waits while
    the cluster has no worker at all (a restart of every worker takes seconds, not minutes).
    """

    def __init__(self, scheduler, chunk_size: int = 20, retries: int = 3, timeout: float = 30.0, worker_wait: float = 120.0) -> None:
        self.scheduler = scheduler
        self.chunk_size = chunk_size
        self.retries = retries
        self.timeout = timeout
        self.worker_wait = worker_wait
        self._client = None
        self._own_client = False

    def describe(self) -> str:
        addr = self.scheduler if isinstance(self.scheduler, str) else getattr(self.scheduler, "scheduler", self.scheduler)
        return f"dask cluster at {getattr(addr, 'address', addr)}"

    def __enter__(self) -> "DaskRunner":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self._own_client and self._client is not None:
            self._client.close()
        self._client = None

    def client(self):
        if self._client is None:
            from distributed import Client

            if isinstance(self.scheduler, str):
                try:
                    self._client = Client(self.scheduler, timeout=self.timeout)
                except (OSError, TimeoutError, ValueError) as err:  # ValueError: not an address
                    raise InputError(f"--scheduler: cannot reach the Dask scheduler at {self.scheduler!r}: {err}") from None
                self._own_client = True
            else:
                self._client = self.scheduler
        return self._client

    def run(self, model: ScenarioModel, scenarios: Sequence[Scenario], on_rows: OnRows) -> None:
        """Submit all chunks, hand rows to ``on_rows`` as chunks complete (in this process)."""
        if not scenarios:
            return
        from concurrent.futures import CancelledError

        from distributed import KilledWorker, wait

        client = self.client()

        def submit(chunk: tuple[Scenario, ...], alone: bool):
            fut = client.submit(evaluate_chunk, model, chunk, retries=self.retries, pure=False)
            in_flight[fut] = (chunk, alone)

        # at least 8 tasks per worker keep them all busy to the end, but never under 10 scenarios
        # per task, where Dask's per-task cost would start to show
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = min(self.chunk_size, max(10, -(-len(scenarios) // (8 * workers))))
        in_flight: dict = {}
        for c in chunks(scenarios, size):
            submit(c, False)
        suspects: deque[Scenario] = deque()
        watch = _WorkerWatch(client, self.worker_wait, self.describe())
        try:
            while in_flight:
                try:
                    done = wait(list(in_flight), timeout=POLL, return_when="FIRST_COMPLETED").done
                except TimeoutError:
                    watch.check(len(in_flight))
                    continue
                for fut in done:
                    chunk, alone = in_flight.pop(fut)
                    try:
                        on_rows(fut.result())
                    except KilledWorker:
                        # every task on a dying worker is blamed; rerun them one at a time, alone
                        if alone:
                            on_rows([lost_row(model, chunk[0], "it killed its Dask workers")])
                        else:
                            suspects.extend(chunk)
                    except CancelledError:
                        raise ClusterLost(f"the {self.describe()} cancelled a task: the scheduler was lost "
                                          f"({len(in_flight) + 1} tasks unfinished; --resume continues)") from None
                if suspects and not in_flight:
                    submit((suspects.popleft(),), True)
        except BaseException:
            client.cancel(list(in_flight))
            raise


class _WorkerWatch:
    """Stops a run whose cluster has had no worker for ``limit`` seconds, or lost its scheduler."""

    def __init__(self, client, limit: float, name: str) -> None:
        self.client, self.limit, self.name = client, limit, name
        self.empty_since: float | None = None

    def check(self, unfinished: int) -> None:
        try:
            workers = self.client.nthreads()
        except (OSError, TimeoutError) as err:
            raise ClusterLost(f"lost the {self.name}: {err} ({unfinished} tasks unfinished; --resume continues)") from None
        now = time.monotonic()
        if workers:
            self.empty_since = None
        elif self.empty_since is None:
            self.empty_since = now
        elif now - self.empty_since > self.limit:
            raise ClusterLost(f"the {self.name} has had no worker for {self.limit:g} s: its workers died and were "
                              f"not restarted ({unfinished} tasks unfinished; --resume continues)")
