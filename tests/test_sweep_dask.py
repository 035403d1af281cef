"""The Dask runner on a LocalCluster: the same table as the local pool; a killed worker loses no rows."""

import os
import signal
import time

import pytest

distributed = pytest.importorskip("distributed")

from sra_aug.sweep.evaluate import FunctionModel  # noqa: E402
from sra_aug.sweep.execute import run_sweep  # noqa: E402
from sra_aug.sweep.plan import make_plan, parse_fault_option  # noqa: E402
from sra_aug.sweep.runner_dask import DaskRunner  # noqa: E402
from sra_aug.sweep.runner_local import LocalRunner  # noqa: E402
from sweep_toy import toy  # noqa: E402

REQS = ("pressure", "supply")


@pytest.fixture(scope="module")
def cluster():
    import dask
    from distributed import Client, LocalCluster

    # a task on a killed worker is not retried on another (KilledWorker at once): the runner's
    # isolation of crashing scenarios is then exercised without waiting for several restarts
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=40) as c:
            with Client(c) as client:
                yield client


def test_dask_gives_the_same_table_as_the_local_pool(tmp_path, cluster):
    model = FunctionModel(toy, REQS)
    plan = make_plan([parse_fault_option("leak=0:1:0.05"), parse_fault_option("stuck.active")], "grid")
    with LocalRunner(2) as runner:
        run_sweep(model, plan, tmp_path / "pool.csv", runner, threshold_tol=0.01)
    with DaskRunner(cluster, chunk_size=7) as runner:
        out = run_sweep(model, plan, tmp_path / "dask.csv", runner, threshold_tol=0.01)
    assert out.computed > len(plan.scenarios)  # the threshold search ran on the cluster too
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "pool.csv").read_bytes()
    assert (tmp_path / "dask.thresholds.csv").read_bytes() == (tmp_path / "pool.thresholds.csv").read_bytes()


def test_a_worker_killed_mid_sweep_loses_no_rows(tmp_path, cluster):
    model = FunctionModel(toy, REQS, (("sleep", 0.01),))
    plan = make_plan([parse_fault_option("leak=0:1:0.01")], "one-at-a-time")
    pids = list(cluster.run(os.getpid).values())
    seen = []

    def on_rows(rows):
        seen.extend(rows)
        if pids and len(seen) >= 20:
            os.kill(pids.pop(), signal.SIGKILL)  # the nanny restarts it; its chunk runs again

    with DaskRunner(cluster, chunk_size=10) as runner:
        runner.run(model, plan.scenarios, on_rows)
    assert not pids
    ids = sorted({r.scenario for r in seen})
    assert ids == [s.id for s in plan.scenarios]
    with LocalRunner(1) as ref_runner:
        ref = []
        ref_runner.run(FunctionModel(toy, REQS), plan.scenarios, ref.extend)
    by_id = {r.scenario: r for r in seen}
    assert all(by_id[r.scenario] == r for r in ref)


def test_a_scenario_that_kills_its_dask_worker_becomes_a_failed_row(tmp_path, cluster):
    model = FunctionModel(toy, REQS, (("die_at", 0.5),))
    plan = make_plan([parse_fault_option("leak=0:1:0.1")], "one-at-a-time")
    rows = []
    # the workers killed by the test before are back (bounded: a nanny too slow fails here, not hangs)
    cluster.wait_for_workers(2, timeout=120)
    # a cluster whose nannies stop restarting the killed workers ends the run with ClusterLost
    with DaskRunner(cluster, chunk_size=4, worker_wait=60) as runner:
        runner.run(model, plan.scenarios, rows.extend)
    by_x = {dict(r.values)["leak.intensity"]: r for r in rows}
    assert len(rows) == len(by_x) == 11
    assert by_x[0.5].status == "failed" and "killed its Dask workers" in by_x[0.5].reason
    assert all(r.status == "ok" for x, r in by_x.items() if x != 0.5)


def test_a_cluster_without_workers_stops_the_run_instead_of_waiting_forever(monkeypatch):
    from distributed import Client, LocalCluster

    from sra_aug.sweep import runner_dask
    from sra_aug.sweep.runner_dask import ClusterLost

    monkeypatch.setattr(runner_dask, "POLL", 0.2)
    plan = make_plan([parse_fault_option("leak=0:1:0.5")], "one-at-a-time")
    rows = []
    with LocalCluster(n_workers=0, processes=False, dashboard_address=":0", silence_logs=40) as c, Client(c) as client:
        with DaskRunner(client, worker_wait=1.0) as runner:
            with pytest.raises(ClusterLost, match="no worker for 1 s") as err:
                runner.run(FunctionModel(toy, REQS), plan.scenarios, rows.extend)
            assert err.value.exit_code == 3 and not rows
            deadline = time.monotonic() + 10  # the cancelled tasks leave the scheduler (asynchronously)
            while c.scheduler.tasks and time.monotonic() < deadline:
                time.sleep(0.05)
            assert not c.scheduler.tasks


def test_unreachable_scheduler_is_an_input_error():
    from sra_aug.errors import InputError

    with pytest.raises(InputError, match="cannot reach the Dask scheduler"):
        DaskRunner("tcp://127.0.0.1:9", timeout=0.5).client()
