"""Sweeps that must not lie or linger: plan sizes counted before building, failed scenarios as rows
(and programming errors as crashes), the per-scenario time limit, one writer per output, workers
that die with their coordinator, and the CLI's exit status 3 when scenarios failed."""

import os
import re
import signal
import subprocess
import sys
import textwrap
import time
import tracemalloc
from pathlib import Path

import psutil
import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.errors import InputError
from sra_aug.sweep.evaluate import FunctionModel
from sra_aug.sweep.execute import run_sweep
from sra_aug.sweep.plan import MAX_AXIS_VALUES, Axis, check_plan_size, make_plan, parse_fault_option, plan_size
from sra_aug.sweep.runner_local import LocalRunner
from sra_aug.sweep.table import read_table, sidecar
from sweep_toy import toy

HERE = Path(__file__).parent
ROOT = HERE.parent
REQS = ("pressure", "supply")
cli = CliRunner()

AXES = [parse_fault_option("leak=0:1:0.25"), parse_fault_option("clog=0.5,1"), Axis("stuck", "active", (False, True))]


@pytest.mark.parametrize("mode", ["one-at-a-time", "pruned-pairs", "grid", "pairs"])
def test_plan_size_is_counted_exactly_without_building(mode):
    # one-at-a-time: nominal + 4 leak + 2 clog + 1 stuck; pairs add 4*2 + 4*1 + 2*1
    expected = {"one-at-a-time": 8, "pruned-pairs": 8, "grid": 5 * 2 * 2, "pairs": 8 + 14}[mode]
    assert plan_size(AXES, mode) == len(make_plan(AXES, mode).scenarios) == expected


def test_huge_plans_are_refused_instantly_and_without_memory():
    tracemalloc.start()
    t0 = time.perf_counter()
    with pytest.raises(InputError, match="gives 1000000001 values"):
        parse_fault_option("sticking1=0:1:1e-9")
    big = [Axis(f"f{k}", "intensity", tuple(i / 1000 for i in range(1001))) for k in range(4)]
    with pytest.raises(InputError, match="1004006004001 scenarios"):  # 1001**4, never built
        check_plan_size(plan_size(big, "grid"), 2000, yes=True)
    with pytest.raises(InputError, match="over --limit 2000"):
        check_plan_size(plan_size(big, "one-at-a-time"), 2000, yes=False)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert time.perf_counter() - t0 < 0.5 and peak < 5e6
    assert len(parse_fault_option(f"f=0:1:{1 / (MAX_AXIS_VALUES - 1)}").values) == MAX_AXIS_VALUES


def _bad_code(values):
    return [("pressure", 1, values["no such column"])]  # a bug: KeyError, not a scenario outcome


def test_a_programming_error_stops_the_sweep_instead_of_becoming_a_failed_row(tmp_path):
    plan = make_plan([parse_fault_option("leak=0:1:0.5")])
    with LocalRunner(1) as runner, pytest.raises(KeyError, match="no such column"):
        run_sweep(FunctionModel(_bad_code, ("pressure",)), plan, tmp_path / "s.csv", runner)
    assert sidecar(tmp_path / "s.csv", "journal.jsonl").exists()  # kept: it is no bad input


def test_a_scenario_over_its_time_limit_is_a_failed_row(tmp_path):
    model = FunctionModel(toy, REQS, (("sleep", 5.0),), time_limit=0.2)
    t0 = time.monotonic()
    with LocalRunner(1) as runner:
        result = run_sweep(model, make_plan([parse_fault_option("leak=0.5")]), tmp_path / "s.csv", runner)
    assert time.monotonic() - t0 < 2.0
    assert [r.status for r in result.rows] == ["failed", "failed"] and result.failed == 2
    assert all("time limit of 0.2 s" in r.reason and r.checks == (("pressure", -1), ("supply", -1)) for r in result.rows)


SCRIPT = textwrap.dedent(
    """
    import sys
    sys.path.insert(0, {here!r})
    from sweep_toy import toy
    from sra_aug.sweep.evaluate import FunctionModel
    from sra_aug.sweep.execute import run_sweep
    from sra_aug.sweep.plan import make_plan, parse_fault_option
    from sra_aug.sweep.runner_local import LocalRunner
    plan = make_plan([parse_fault_option("leak=0:1:0.1")], "one-at-a-time")
    with LocalRunner({workers}) as runner:
        run_sweep(FunctionModel(toy, ("pressure", "supply"), (("gate", {gate!r}),)), plan, {out!r}, runner)
    """
)


@pytest.fixture
def held_sweep(tmp_path):
    """A sweep in its own process group, held at the gate (leak > 0.5) with rows in its journal."""
    out = tmp_path / "sweep.csv"
    code = SCRIPT.format(here=str(HERE), out=str(out), workers=2, gate=str(tmp_path / "gate"))
    proc = subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE, start_new_session=True)
    journal = sidecar(out, "journal.jsonl")
    try:
        t0 = time.monotonic()
        while not (journal.exists() and journal.read_bytes().count(b"\n") >= 5):
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() - t0 < 30, "no rows appeared"
            time.sleep(0.02)
        yield proc, out
    finally:  # never leave a busy process group behind, whatever the test found
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()


def test_a_second_writer_and_a_concurrent_resume_are_refused_at_once(held_sweep):
    proc, out = held_sweep
    plan = make_plan([parse_fault_option("leak=0:1:0.1")], "one-at-a-time")
    model = FunctionModel(toy, REQS)
    before = sidecar(out, "journal.jsonl").read_bytes()
    for resume in (False, True):
        t0 = time.monotonic()
        with LocalRunner(1) as runner, pytest.raises(InputError, match="another sweep is writing"):
            run_sweep(model, plan, out, runner, resume=resume)
        assert time.monotonic() - t0 < 1.0
    assert sidecar(out, "journal.jsonl").read_bytes().startswith(before)  # the first sweep's rows are intact
    assert proc.poll() is None


def test_pool_workers_die_with_a_killed_coordinator(held_sweep):
    proc, _ = held_sweep
    workers = psutil.Process(proc.pid).children(recursive=True)
    assert workers
    os.kill(proc.pid, signal.SIGKILL)  # the coordinator alone: no chance to stop its pool
    proc.wait()
    gone, alive = psutil.wait_procs(workers, timeout=5)
    assert not alive, f"orphaned workers still running: {[p.pid for p in alive]}"


FAULTS = """
faults:
  - {name: wheel.radius, class: component, kind: parametric, domain: rotational, target: wheel, element: wheel, parameter: radius, function: multiplicative, coefficients: {c0: 1.0, n: 1.0}, scale: 1.0, intensity: 0.0}
"""


def _faulted_drivetrain(folder: Path) -> Path:
    """The drivetrain with a wheel-radius fault on the wheel's fault-augmented counterpart."""
    model = folder / "m.yaml"
    text = (ROOT / "examples/models/drivetrain_brake.yaml").read_text()
    model.write_text(text.replace("type: rotational.IdealRollingWheel", "type: faults.rotational.IdealRollingWheel") + FAULTS)
    return model


def test_cli_records_an_initialisation_failure_and_exits_3_with_the_count(tmp_path):
    model = _faulted_drivetrain(tmp_path)
    out = tmp_path / "s.csv"
    res = cli.invoke(app, ["sweep", str(model), "-f", "wheel.radius=0,0.5", "-j", "1", "-q", "-o", str(out)])
    assert res.exit_code == 3, res.output
    assert "1 of 2 scenarios failed" in res.stderr
    rows = {r.scenario: r for r in read_table(out).rows}
    assert rows["s000000"].status == "ok"
    bad = rows["s000001"]  # the wheel radius x1.5 contradicts vehicle.v = hub.w * r as given
    assert bad.status == "failed" and "over-specified" in bad.reason and all(v == -1 for _, v in bad.checks)
    # the reason names the components whose inits contradict each other, at their lines in the model
    lines = model.read_text().splitlines()
    for comp in ("vehicle", "hub"):
        line = next(i for i, t in enumerate(lines, start=1) if f"name: {comp}" in t)
        assert re.search(rf"'{comp}' at {re.escape(str(model))}:{line}:\d+", bad.reason), bad.reason


def test_cli_bad_scheduler_address_is_exit_2_and_leaves_nothing(tmp_path):
    model = _faulted_drivetrain(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    res = cli.invoke(app, ["sweep", str(model), "-f", "wheel.radius=0,0.5", "--scheduler", "bogus-address", "-o", str(tmp_path / "s.csv")])
    assert res.exit_code == 2 and "--scheduler" in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_cli_refuses_a_billion_step_range_at_once(tmp_path):
    model = _faulted_drivetrain(tmp_path)
    t0 = time.monotonic()
    res = cli.invoke(app, ["sweep", str(model), "-f", "wheel.radius=0:1:1e-9", "-o", str(tmp_path / "s.csv")])
    assert res.exit_code == 2 and "1000000001 values" in res.stderr
    assert time.monotonic() - t0 < 5


def test_a_coordinator_running_threads_starts_its_workers_by_the_fork_server(tmp_path):
    import threading

    stop = threading.Event()
    helper = threading.Thread(target=stop.wait, daemon=True)  # as a Dask client's or a UI's thread
    helper.start()
    try:
        plan = make_plan([parse_fault_option("leak=0:1:0.25")])
        with LocalRunner(2) as runner:
            result = run_sweep(FunctionModel(toy, REQS), plan, tmp_path / "s.csv", runner)
            assert runner.method == "forkserver"  # forking a threaded process may deadlock the child
    finally:
        stop.set()
    assert result.failed == 0 and len(result.rows) == 5


def test_cli_a_fault_that_cannot_be_set_up_stops_the_sweep_before_it_starts(tmp_path):
    # wheel.radius on the nominal wheel type, which has no fault parameters: bad input, exit 2
    model = tmp_path / "m.yaml"
    model.write_text((ROOT / "examples/models/drivetrain_brake.yaml").read_text() + FAULTS)
    res = cli.invoke(app, ["sweep", str(model), "-f", "wheel.radius=0,0.5", "-j", "1", "-q", "-o", str(tmp_path / "s.csv")])
    assert res.exit_code == 2 and res.stderr.startswith(f"{model}:")
    assert "faults.rotational.IdealRollingWheel" in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.yaml"]
