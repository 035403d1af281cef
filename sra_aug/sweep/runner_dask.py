"""The distributed runner: the same plan on an existing ``dask.distributed`` cluster.

Scenarios travel in chunks (10-50 per task: Dask costs a few milliseconds per task against tens
of milliseconds per simulation). A chunk whose worker is lost is rescheduled by the scheduler, and
``retries`` reruns a chunk whose task raised. Dask's ``KilledWorker`` (a task was on workers that
kept dying) blames every task on the dying worker, so those scenarios rerun one at a time, alone on
the cluster; one that still kills its worker is a ``failed`` row. A chunk may thus run twice: only
this client writes rows, keyed by scenario id (the table drops a second row for an id). Workers
keep the prepared model in their per-process cache (:func:`sra_aug.sweep.evaluate.prepared`), so
each compiles a structure once.

This module never starts a cluster itself; a script that starts a ``LocalCluster`` must do it
under ``if __name__ == "__main__":`` because Dask spawns its worker processes.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence

from sra_aug.errors import InputError
from sra_aug.sweep.evaluate import ScenarioModel, evaluate_chunk
from sra_aug.sweep.plan import Scenario
from sra_aug.sweep.runner_local import OnRows, chunks, lost_row


class DaskRunner:
    """Runs chunks of scenarios on a Dask cluster given by address (``tcp://host:8786``) or Client."""

    def __init__(self, scheduler, chunk_size: int = 20, retries: int = 3, timeout: float = 30.0) -> None:
        self.scheduler = scheduler
        self.chunk_size = chunk_size
        self.retries = retries
        self.timeout = timeout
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
        from distributed import KilledWorker, as_completed

        client = self.client()

        def submit(chunk: tuple[Scenario, ...], alone: bool):
            fut = client.submit(evaluate_chunk, model, chunk, retries=self.retries, pure=False)
            in_flight[fut] = (chunk, alone)
            return fut

        # at least 8 tasks per worker keep them all busy to the end, but never under 10 scenarios
        # per task, where Dask's per-task cost would start to show
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = min(self.chunk_size, max(10, -(-len(scenarios) // (8 * workers))))
        in_flight: dict = {}
        pending = as_completed([submit(c, False) for c in chunks(scenarios, size)])
        suspects: deque[Scenario] = deque()
        try:
            for fut in pending:
                chunk, alone = in_flight.pop(fut)
                try:
                    on_rows(fut.result())
                except KilledWorker:
                    # every task on a dying worker is blamed; rerun them one at a time, alone
                    if alone:
                        on_rows([lost_row(model, chunk[0], "it killed its Dask workers")])
                    else:
                        suspects.extend(chunk)
                if suspects and not in_flight:
                    pending.add(submit((suspects.popleft(),), True))
        except KeyboardInterrupt:
            client.cancel(list(in_flight))
            raise
