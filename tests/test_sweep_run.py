"""Running sweeps locally: determinism, failures, dead workers, resume after kill -9, Ctrl-C."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from sra_aug.errors import InputError
from sra_aug.sweep.evaluate import FunctionModel
from sra_aug.sweep.execute import run_sweep
from sra_aug.sweep.plan import make_plan, parse_fault_option
from sra_aug.sweep.runner_local import LocalRunner
from sra_aug.sweep.table import read_table, sidecar
from sweep_toy import pressure, toy

HERE = Path(__file__).parent
REQS = ("pressure", "supply")


def plan_of(*specs, mode="one-at-a-time", **kw):
    return make_plan([parse_fault_option(s) for s in specs], mode, **kw)


def sweep(tmp_path, name, model, plan, workers, **kw):
    out = tmp_path / name / "sweep.csv"
    with LocalRunner(workers) as runner:
        result = run_sweep(model, plan, out, runner, **kw)
    return out, result


def test_table_matches_closed_form_and_is_byte_identical_for_1_and_2_workers(tmp_path):
    model = FunctionModel(toy, REQS)
    plan = plan_of("leak=0:1:0.05", "clog=0,0.5,1", "stuck.active", mode="grid")
    one, r1 = sweep(tmp_path, "w1", model, plan, 1)
    two, r2 = sweep(tmp_path, "w2", model, plan, 2)
    assert one.read_bytes() == two.read_bytes()
    assert r1.computed == r2.computed == len(plan.scenarios) == 21 * 3 * 2
    table = read_table(one)
    assert [r.scenario for r in table.rows] == sorted(s.id for s in plan.scenarios)
    for row in table.rows:
        v = dict(row.values)
        p = pressure(v["leak.intensity"], v["clog.intensity"])
        assert row.check("pressure") == (1 if p > 60e5 else 0)
        assert row.margin("pressure") == pytest.approx((p - 60e5) / 60e5, rel=1e-15)
        assert row.check("supply") == (-1 if v["stuck.active"] else 1 if p > 50e5 else 0)
    # the journal is gone, the manifest records the plan
    assert not sidecar(one, "journal.jsonl").exists()
    manifest = json.loads(sidecar(one, "manifest.json").read_text())
    assert manifest["plan"]["digest"] == plan.digest() and manifest["complete"] is True


def test_failing_scenarios_become_failed_rows(tmp_path):
    model = FunctionModel(toy, REQS, (("fail_above", 0.65),))
    plan = plan_of("leak=0:1:0.1")
    out, result = sweep(tmp_path, "f", model, plan, 2)
    rows = {dict(r.values)["leak.intensity"]: r for r in read_table(out).rows}
    assert len(rows) == 11 and result.failed == 4  # 0.7, 0.8, 0.9, 1.0
    for x, row in rows.items():
        if x > 0.65:
            assert row.status == "failed" and "diverged" in row.reason
            assert row.checks == (("pressure", -1), ("supply", -1))
            assert row.margins == (("pressure", None), ("supply", None))
        else:
            assert row.status == "ok" and row.reason == ""


def test_dead_worker_rebuilds_pool_and_loses_nothing(tmp_path):
    marker = tmp_path / "died-once"
    model = FunctionModel(toy, REQS, (("die_at", 0.3), ("die_marker", str(marker)), ("sleep", 0.005)))
    plan = plan_of("leak=0:1:0.02")
    with LocalRunner(2, chunk_size=4) as runner:
        rows = []
        runner.run(model, plan.scenarios, rows.extend)
        assert runner.pools_started == 2  # the first pool broke when its worker died
    assert marker.exists()
    assert sorted(r.scenario for r in rows) == [s.id for s in plan.scenarios]
    assert all(r.status == "ok" for r in rows)


def test_scenario_that_always_kills_its_worker_becomes_a_failed_row(tmp_path):
    model = FunctionModel(toy, REQS, (("die_at", 0.5),))
    plan = plan_of("leak=0:1:0.1")
    with LocalRunner(2, chunk_size=3) as runner:
        rows = []
        runner.run(model, plan.scenarios, rows.extend)
    by_x = {dict(r.values)["leak.intensity"]: r for r in rows}
    assert len(rows) == 11 and len(by_x) == 11
    assert by_x[0.5].status == "failed" and "worker process died" in by_x[0.5].reason
    assert all(r.status == "ok" for x, r in by_x.items() if x != 0.5)


SCRIPT = textwrap.dedent(
    """
    import sys
    sys.path.insert(0, {here!r})
    from sweep_toy import toy
    from sra_aug.sweep.evaluate import FunctionModel
    from sra_aug.sweep.execute import run_sweep
    from sra_aug.sweep.plan import make_plan, parse_fault_option
    from sra_aug.sweep.runner_local import LocalRunner
    plan = make_plan([parse_fault_option("leak=0:1:0.02")], "one-at-a-time")
    model = FunctionModel(toy, ("pressure", "supply"), (("gate", {gate!r}),))
    with LocalRunner({workers}) as runner:
        run_sweep(model, plan, {out!r}, runner, resume={resume})
    """
)


def _start(out, workers, resume=False):
    code = SCRIPT.format(here=str(HERE), out=str(out), workers=workers, resume=resume, gate=str(_gate(out)))
    return subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE, start_new_session=True)


def _gate(out: Path) -> Path:
    return out.parent / "gate"


def _kill_group(proc) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def _wait_rows(journal: Path, n: int, proc, timeout=30.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if journal.exists() and journal.read_bytes().count(b"\n") >= n:
            return
        if proc.poll() is not None:
            raise AssertionError(f"sweep ended early: {proc.stderr.read().decode()}")
        time.sleep(0.02)
    raise AssertionError("no rows appeared")


@pytest.mark.parametrize("workers", [1, 2])
def test_resume_after_kill_9_loses_and_duplicates_nothing(tmp_path, workers):
    out = tmp_path / "sweep.csv"
    journal = sidecar(out, "journal.jsonl")
    proc = _start(out, workers)  # runs leak <= 0.5 (26 scenarios), then waits at the gate
    try:
        _wait_rows(journal, 10, proc)
    finally:
        _kill_group(proc)  # the sweep and its workers, mid-run
    assert not out.exists()
    kept = journal.read_bytes().count(b"\n")
    assert 10 <= kept <= 26
    plan = make_plan([parse_fault_option("leak=0:1:0.02")], "one-at-a-time")
    model = FunctionModel(toy, REQS, (("gate", str(_gate(out))),))
    # a plain rerun refuses to overwrite the unfinished sweep
    with pytest.raises(InputError, match="--resume"):
        with LocalRunner(1) as runner:
            run_sweep(model, plan, out, runner)
    _gate(out).touch()
    with LocalRunner(2) as runner:
        result = run_sweep(model, plan, out, runner, resume=True)
    assert result.resumed == kept and result.resumed + result.computed == 51
    ref, _ = sweep(tmp_path, "ref", FunctionModel(toy, REQS), plan, 1)
    assert out.read_bytes() == ref.read_bytes()


def test_resume_checks_the_plan_and_model(tmp_path):
    model = FunctionModel(toy, REQS)
    out, _ = sweep(tmp_path, "a", model, plan_of("leak=0:1:0.5"), 1)
    with LocalRunner(1) as runner:
        again = run_sweep(model, plan_of("leak=0:1:0.5"), out, runner, resume=True)
        assert again.computed == 0 and again.resumed == 3
        with pytest.raises(InputError, match="different plan"):
            run_sweep(model, plan_of("leak=0:1:0.25"), out, runner, resume=True)
        with pytest.raises(InputError, match="different model"):
            run_sweep(FunctionModel(toy, REQS, (("sleep", 0.0),)), plan_of("leak=0:1:0.5"), out, runner, resume=True)


def test_ctrl_c_stops_at_once_and_keeps_finished_rows(tmp_path):
    out = tmp_path / "sweep.csv"
    journal = sidecar(out, "journal.jsonl")
    proc = _start(out, 2)  # its workers end up waiting at the gate, mid-task
    try:
        _wait_rows(journal, 10, proc)
        time.sleep(0.3)
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
        assert proc.wait(timeout=20) != 0  # it does not wait for the blocked tasks
    finally:  # a failure above must not leave the busy sweep and its workers behind
        _kill_group(proc)
    stderr = proc.stderr.read().decode()
    assert "KeyboardInterrupt" in stderr  # the script has no handler; the CLI prints a hint instead
    assert "concurrent/futures/process.py" not in stderr  # workers ignore SIGINT: no traces from them
    ids = [json.loads(line)["scenario"] for line in journal.read_bytes().splitlines()]
    assert len(ids) == len(set(ids)) and 10 <= len(ids) <= 26
    assert not out.exists()


@pytest.mark.parametrize("workers", [1, 2])
def test_bad_input_stops_the_sweep_instead_of_filling_it_with_failures(tmp_path, workers):
    from sweep_toy import bad_input

    with pytest.raises(InputError, match="needs a function"):
        sweep(tmp_path, "bad", FunctionModel(bad_input, REQS), plan_of("leak=0:1:0.5"), workers)
    assert list((tmp_path / "bad").iterdir()) == []  # no table, no manifest, no journal


def test_pruned_pairs_runs_the_second_stage_from_the_singles(tmp_path):
    plan = plan_of("leak=0:1:0.25", "clog=0:1:0.25", mode="pruned-pairs")
    assert len(plan.scenarios) == 9  # stage one: nominal + 4 + 4 singles
    out, result = sweep(tmp_path, "pp", FunctionModel(toy, REQS), plan, 2)
    rows = read_table(out).rows
    # alone, leak and clog fulfil both requirements only at 0.25 (thresholds 5/12): one pair
    (pair,) = [r for r in rows if all(v != 0.0 for _, v in r.values)]
    assert pair.scenario == "s000009" and dict(pair.values) == {"leak.intensity": 0.25, "clog.intensity": 0.25}
    # p = 100 bar / (1 + 2 * 0.5) = 50 bar: below 60, and exactly 50 is not above 50
    assert pair.checks == (("pressure", 0), ("supply", 0))
    assert result.computed == 10


def _freeze_probe(values):
    """1 where the objects from before the sweep are frozen while this scenario runs."""
    import gc

    return [("frozen", int(gc.get_freeze_count() > 0), None)]


def test_sweep_keeps_the_older_heap_out_of_collections_and_hands_it_back(tmp_path):
    import gc

    before = gc.get_freeze_count()
    assert before == 0
    out, result = sweep(tmp_path, "gc", FunctionModel(_freeze_probe, ("frozen",)), plan_of("leak=0,0.5,1"), 1)
    assert [r.check("frozen") for r in result.rows] == [1, 1, 1]
    assert gc.get_freeze_count() == 0  # unfrozen: what became garbage meanwhile can be collected
