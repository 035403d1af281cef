"""The CLI's I/O contract beyond the hostile corpus: OS errors that a test cannot provoke for real
(full disk, read-only file system, permission as root) are exit 2 naming the output, with the old
file intact and no temporary file left; a bug is exit 4 with its traceback in a log file; --in-place
is the one way to rewrite an input; a random seed is an integer however it is given."""

from __future__ import annotations

import errno
import json
import os
import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.io import load

ROOT = Path(__file__).resolve().parents[1]
HOSTILE = ROOT / "tests/data/hostile"
runner = CliRunner()


@pytest.fixture
def work(tmp_path, monkeypatch):
    for name in ("nom.yaml", "aug.yaml"):
        shutil.copy(HOSTILE / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    return tmp_path


@pytest.mark.parametrize("code, where", [
    (errno.ENOSPC, "fsync"), (errno.EROFS, "mkstemp"), (errno.EACCES, "mkstemp"), (errno.EDQUOT, "replace"),
])
def test_an_os_error_on_output_is_exit_2_naming_it_and_keeps_the_old_file(work, monkeypatch, code, where):
    import sra_aug.atomic as atomic

    (work / "out.xml").write_text("old")

    def fail(*args, **kwargs):
        raise OSError(code, os.strerror(code))

    target = {"fsync": (atomic.os, "fsync"), "mkstemp": (atomic.tempfile, "mkstemp"), "replace": (atomic.os, "replace")}[where]
    monkeypatch.setattr(*target, fail)
    res = runner.invoke(app, ["convert", "nom.yaml", "-o", "out.xml"])
    assert res.exit_code == 2, res.stderr
    assert res.stderr.startswith(f"out.xml:1:1: cannot write: {os.strerror(code)}")
    assert (work / "out.xml").read_text() == "old"
    assert sorted(p.name for p in work.iterdir()) == ["aug.yaml", "nom.yaml", "out.xml"]  # no temporary file left


def test_an_unreadable_input_is_exit_2_naming_it(work, monkeypatch):
    import builtins

    real_open = builtins.open

    def guarded_open(path, *args, **kwargs):
        if str(path) == "nom.yaml":
            raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(path))
        return real_open(path, *args, **kwargs)

    monkeypatch.setattr(builtins, "open", guarded_open)
    res = runner.invoke(app, ["validate", "nom.yaml"])
    assert res.exit_code == 2 and res.stderr.startswith("nom.yaml:1:1: cannot read: Permission denied")


def test_a_bug_is_exit_4_with_the_traceback_in_a_named_log(work, monkeypatch):
    import sra_aug.cli.model_cmds as model_cmds

    def broken(*args):
        return {}["no such key"]  # a genuine bug, not bad input

    monkeypatch.setattr(model_cmds, "_load_resolved", broken)
    monkeypatch.setenv("SRA_LOG_DIR", str(work))
    res = runner.invoke(app, ["validate", "nom.yaml"])
    assert res.exit_code == 4 and "Traceback" not in res.stderr
    log = Path(re.search(r"the traceback is in (\S+);", res.stderr).group(1))
    assert log.parent == work and log.name.startswith("sra-crash-")
    text = log.read_text()
    assert "KeyError: 'no such key'" in text and "in broken" in text


def test_set_writes_over_its_model_only_with_in_place_and_keeps_the_mode(work):
    os.chmod(work / "aug.yaml", 0o640)
    before = (work / "aug.yaml").read_bytes()
    for argv in (["-o", "aug.yaml"], ["-o", "./aug.yaml"], []):
        res = runner.invoke(app, ["set", "aug.yaml", "open1.active=true", *argv])
        assert res.exit_code == 2 and res.stderr.startswith("<option --out>:1:1: ")
    assert (work / "aug.yaml").read_bytes() == before
    res = runner.invoke(app, ["set", "aug.yaml", "open1.active=true", "--in-place"])
    assert res.exit_code == 0, res.stderr
    assert {f.name: f for f in load(work / "aug.yaml").faults}["open1"].active is True
    assert (work / "aug.yaml").stat().st_mode & 0o777 == 0o640


def test_convert_in_place_rewrites_the_model_in_canonical_form(work):
    from sra_aug.netlist.io import dumps

    messy = (work / "nom.yaml").read_text().replace("{V: 10, t_start: 0.1}", "{t_start: 0.1,   V: 10}")
    (work / "messy.yaml").write_text(messy)
    canonical = dumps(load(work / "messy.yaml"))
    assert canonical != messy
    res = runner.invoke(app, ["convert", "messy.yaml", "--in-place"])
    assert res.exit_code == 0, res.stderr
    assert (work / "messy.yaml").read_text() == canonical


def test_a_report_over_its_own_sweep_model_is_refused(work):
    """The sweep's model (named by the manifest) is an input of `sra report` too."""
    for name in ("sweep.csv", "sweep.thresholds.csv"):
        shutil.copy(HOSTILE / name, work / name)
    manifest = (HOSTILE / "sweep.manifest.json").read_text().replace("@HERE@", str(work))
    (work / "sweep.manifest.json").write_text(manifest)
    before = (work / "aug.yaml").read_bytes()
    res = runner.invoke(app, ["report", "sweep.csv", "-o", str(work / "aug.yaml")])
    assert res.exit_code == 2 and res.stderr.startswith("<option --out>:1:1: ")
    assert (work / "aug.yaml").read_bytes() == before


RANDOM = ["--set", "shortToGround2.profile=random", "--set", "shortToGround2.period=0.2", "--set",
          "shortToGround2.duty=0.5", "--set", "shortToGround2.intensity=1", "--vars", "C1.v", "--json"]


def final_voltage(argv: list[str]) -> float:
    res = runner.invoke(app, ["simulate", *argv])
    assert res.exit_code == 0, res.stderr
    return json.loads(res.stdout)["signals"]["C1.v"]["final"]


def test_a_seed_is_an_integer_from_the_command_line_from_set_and_from_the_file(work):
    # --set reads numbers as floats: seed=1 arrives as 1.0 and must mean seed 1
    by_option = final_voltage(["aug.yaml", *RANDOM, "--set", "shortToGround2.seed=1"])
    assert by_option == final_voltage(["aug.yaml", *RANDOM, "--set", "shortToGround2.seed=1.0"])
    assert by_option != final_voltage(["aug.yaml", *RANDOM, "--set", "shortToGround2.seed=2"])
    res = runner.invoke(app, ["set", "aug.yaml", "shortToGround2.seed=1", "-o", "seeded.yaml"])
    assert res.exit_code == 0, res.stderr
    assert {f.name: f for f in load(work / "seeded.yaml").faults}["shortToGround2"].profile.seed == 1
    assert final_voltage(["seeded.yaml", *RANDOM]) == by_option
    for bad in ("1.5", "-1", "one"):
        res = runner.invoke(app, ["simulate", "aug.yaml", *RANDOM, "--set", f"shortToGround2.seed={bad}"])
        assert res.exit_code == 2 and "seed takes a non-negative integer" in res.stderr


def test_a_bug_outside_any_command_is_exit_4_with_a_log_too(tmp_path, monkeypatch, capsys):
    import sra_aug.cli as cli

    def broken_app(**_):
        raise RuntimeError("the app itself broke")

    monkeypatch.setattr(cli, "app", broken_app)
    monkeypatch.setenv("SRA_LOG_DIR", str(tmp_path))
    assert cli.run(["sra"]) == 4
    err = capsys.readouterr().err
    assert err.startswith("internal error: RuntimeError: the app itself broke (the traceback is in ")
    assert "RuntimeError: the app itself broke" in next(tmp_path.glob("sra-crash-*.log")).read_text()
