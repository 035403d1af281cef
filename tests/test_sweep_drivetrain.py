"""A real sweep: the drivetrain with brake pad friction loss, against the hand-computed threshold.

Brake torque mu·r_eff·n·F = 0.4·0.1·2·28 kN = 2240 N·m decelerates m + J/r² = 1200 + 1/0.3² kg
through r = 0.3 m: a = 2240/0.3/1211.1 = 6.165 m/s². The pad friction loss scales mu by
(1 - 0.5·intensity). The requirement "speed 7 s after the pedal is below 1 km/h" from 100 km/h
needs a > (100 - 1)/3.6/7 m/s², so it flips at intensity 2·(1 - a_needed/a_nominal) = 0.7256.
"""

import pytest

pytest.importorskip("sra_aug.scenario")

from sra_aug.netlist.io import load  # noqa: E402
from sra_aug.rules.pipeline import augment  # noqa: E402
from sra_aug.rules.selection import Selection  # noqa: E402
from sra_aug.sweep.evaluate import NetlistModel  # noqa: E402
from sra_aug.sweep.execute import run_sweep  # noqa: E402
from sra_aug.sweep.plan import make_plan, parse_fault_option  # noqa: E402
from sra_aug.sweep.runner_local import LocalRunner  # noqa: E402

from pathlib import Path  # noqa: E402

MODEL = Path(__file__).resolve().parents[1] / "examples/models/drivetrain_brake.yaml"
M_EFF = 1200 + 1 / 0.3**2
A_NOM = 0.4 * 0.1 * 2 * 28000 / 0.3 / M_EFF
A_NEED = (100 - 1) / 3.6 / 7
CRITICAL = 2 * (1 - A_NEED / A_NOM)


@pytest.fixture(scope="module")
def model():
    sel = Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",))
    aug = augment(load(MODEL), sel)
    return NetlistModel(aug.netlist)


def test_threshold_of_the_pad_friction_loss(model, tmp_path):
    (fault,) = model.faults()
    plan = make_plan([parse_fault_option(f"{fault}=0:1:0.25")], "one-at-a-time")
    with LocalRunner(2) as runner:
        out = run_sweep(model, plan, tmp_path / "s.csv", runner, threshold_tol=0.005)
    (t,) = out.thresholds
    assert (t.below, t.above) == ("1", "0")
    assert t.lower < CRITICAL <= t.upper + 2e-3  # solver tolerance on the crossing time
    assert abs(t.critical - CRITICAL) < 0.005
    assert all(r.status == "ok" for r in out.rows)


def test_a_worker_compiles_the_structure_once(model, tmp_path, monkeypatch):
    from sra_aug.sim import build as sim_build
    from sra_aug.sim import compile as sim_compile
    from sra_aug.sweep import evaluate

    builds = []
    real = sim_build.build_structure
    monkeypatch.setattr(sim_build, "build_structure", lambda *a: builds.append(1) or real(*a))
    sim_compile.clear_cache()
    monkeypatch.setattr(evaluate, "_PREPARED", {})  # an earlier test prepared the same model in this process
    (fault,) = model.faults()
    plan = make_plan([parse_fault_option(f"{fault}=0.1:0.5:0.1")], "one-at-a-time")
    with LocalRunner(1) as runner:
        out = run_sweep(model, plan, tmp_path / "s.csv", runner)
    assert out.computed == 6
    # nominal + five intensities share at most two structures (a neutral fault may be elided)
    assert 1 <= len(builds) <= 2


def test_cli_sweep_and_overlay_on_the_real_model(model, tmp_path):
    from typer.testing import CliRunner

    from sra_aug.cli import app
    from sra_aug.netlist.io import save
    from sra_aug.sweep.table import read_table

    aug = tmp_path / "aug.yaml"
    save(model.netlist, aug)
    (fault,) = model.faults()
    out = tmp_path / "s.csv"
    cli = CliRunner()
    res = cli.invoke(app, ["sweep", str(aug), "-f", f"{fault}=0,0.5,1", "-j", "2", "-o", str(out)])
    assert res.exit_code == 0, res.stderr
    checks = {dict(r.values)[f"{fault}.intensity"]: r.check("stop_within_7s") for r in read_table(out).rows}
    # below and above the hand-computed critical intensity 0.7256
    assert checks == {0.0: 1, 0.5: 1, 1.0: 0}
    res = cli.invoke(app, ["plot", str(out), "-o", str(tmp_path / "p"), "--format", "png", "--signals", "vehicle.v", "--scenarios", "s000002"])
    assert res.exit_code == 0, res.stderr
    assert (tmp_path / "p" / "overlay.png").read_bytes().startswith(b"\x89PNG")
    res = cli.invoke(app, ["plot", str(out), "--signals", "vehicle.vv", "--scenarios", "s000002"])
    assert res.exit_code == 2 and "vehicle.vv" in res.stderr


def test_real_tables_are_identical_across_processes(model, tmp_path):
    """Two processes with different string-hash seeds (as spawned Dask workers have) write the
    same bytes: the compiled code must not depend on set iteration order."""
    import os
    import subprocess
    import sys

    from sra_aug.netlist.io import save

    aug = tmp_path / "aug.yaml"
    save(model.netlist, aug)
    (fault,) = model.faults()
    tables = []
    for seed in ("1", "3"):
        out = tmp_path / f"s{seed}.csv"
        code = "import sys; from sra_aug.cli import main; sys.argv = sys.argv[1:]; main()"
        args = ["sra", "sweep", str(aug), "-f", f"{fault}=0.6:0.8:0.05", "-j", "1", "-q", "-o", str(out)]
        env = {**os.environ, "PYTHONHASHSEED": seed}
        subprocess.run([sys.executable, "-c", code, *args], check=True, env=env, timeout=120)
        tables.append(out.read_bytes())
    assert tables[0] == tables[1]
