"""docs/guide.md runs as written: every command of its ``bash`` blocks, in order, in a scratch folder.

Each command must exit with the code the guide promises (a trailing ``# exit N``, else 0), and the
files it says it writes must exist and hold what the guide says they hold.
"""

from __future__ import annotations

import csv
import json
import re
import shlex
import shutil
from pathlib import Path

import pytest
from lxml import etree
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.io import load

ROOT = Path(__file__).resolve().parents[1]
GUIDE = ROOT / "docs/guide.md"
OUT = Path("out/guide")


def guide_commands(text: str) -> list[tuple[list[str], int]]:
    """(argv after ``sra``, expected exit code) of each command in the guide's ``bash`` blocks;
    a line ``NAME=VALUE`` sets a shell variable that later lines use as ``$NAME``."""
    commands = []
    variables: dict[str, str] = {}
    for block in re.findall(r"^```bash\n(.*?)^```", text, flags=re.S | re.M):
        for line in block.replace("\\\n", " ").splitlines():
            code, _, comment = line.partition("#")
            if not code.strip():
                continue
            assignment = re.fullmatch(r"\s*([A-Za-z_]\w*)=(\S+)\s*", code)
            if assignment:
                variables[assignment[1]] = assignment[2]
                continue
            argv = shlex.split(re.sub(r"\$([A-Za-z_]\w*)", lambda m: variables[m[1]], code))
            assert argv[0] == "sra", f"the guide's commands are sra commands: {line!r}"
            expected = re.search(r"exit (\d+)", comment)
            commands.append((argv[1:], int(expected.group(1)) if expected else 0))
    return commands


def test_the_guide_parser_reads_continuations_and_exit_codes():
    text = "x\n```bash\nsra a b \\\n   c   # exit 1\n\nF=x.yaml\nsra d 'e f' $F\n```\n```\nsra not-bash\n```\n"
    assert guide_commands(text) == [(["a", "b", "c"], 1), (["d", "e f", "x.yaml"], 0)]


def rows_of(path: Path) -> list[dict]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """The guide's commands run one after the other; returns the folder and each command's result."""
    work = tmp_path_factory.mktemp("guide")
    shutil.copytree(ROOT / "examples", work / "examples")
    cli = CliRunner()
    results = {}
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(work)
        for argv, expected in guide_commands(GUIDE.read_text()):
            res = cli.invoke(app, argv)
            assert res.exit_code == expected, f"sra {shlex.join(argv)}: exit {res.exit_code}\n{res.stderr}"
            assert "Traceback" not in res.stderr
            results.setdefault(argv[0], []).append(res)
    return work, results


def test_the_guide_walks_the_whole_study(study):
    _, results = study
    assert list(results) == ["augment", "faults", "set", "simulate", "check", "scale", "sweep", "plot", "report", "fmea"]


def test_augment_places_the_figure_14_faults_neutral(study):
    work, results = study
    assert "30 faults added" in results["augment"][0].stdout
    faults = {f.name: f for f in load(work / OUT / "aug.yaml").faults}
    named = {"leakage1", "sticking1", "gainError1", "brake_fl.pad_friction_loss", "car.mu"}
    assert named <= set(faults) and len(faults) == 30
    assert all(name in results["faults"][0].stdout for name in named)
    assert all(f.intensity in (None, 0) and not f.active for f in faults.values())


def test_simulations_show_the_leak_locking_a_wheel_and_closing_on_a_cone(study):
    work, _ = study
    nominal, leak = rows_of(work / OUT / "nominal.csv"), rows_of(work / OUT / "leak.csv")
    assert list(nominal[0]) == ["time", "car.x", "car.y", "car.v", "cones.margin", "car.kappa_fr"]
    assert 130 < float(nominal[-1]["car.x"]) < 140
    nominal_margin = min(float(r["cones.margin"]) for r in nominal)
    assert nominal_margin == pytest.approx(0.08, abs=0.01)
    assert 0 < min(float(r["cones.margin"]) for r in leak) < nominal_margin / 4  # pulled towards a cone
    assert min(float(r["car.kappa_fr"]) for r in leak) < -0.9


def test_check_prints_results_margins_and_deciding_assertions(study):
    _, results = study
    nominal, leak = results["check"]
    assert re.search(r"displ\s+fulfilled\s+0\.08\d+\s+min\(cones\.margin\) > 0", nominal.stdout)
    assert re.search(r"displ\s+fulfilled", leak.stdout)
    assert all(re.search(rf"{req}\s+violated", leak.stdout) for req in ("slip", "general"))


def test_scale_grows_the_leak_and_the_jam_as_stated(study):
    work, results = study
    faults = {f.name: f for f in load(work / OUT / "scaled.yaml").faults}
    assert faults["leakage1"].scale == pytest.approx(9.2e-11, rel=0.05)
    assert faults["sticking1"].scale == pytest.approx(4200, rel=0.05)
    assert "verification: 5 of 5 passed" in results["scale"][0].stderr


def test_sweep_table_and_thresholds_are_the_promised_ones(study):
    work, results = study
    assert "one-at-a-time, 3 faults, 13 scenarios plus the threshold search" in results["sweep"][0].stderr
    rows = rows_of(work / OUT / "sweep.csv")
    faults = ["leakage1.intensity", "car.mu.intensity", "brake_fl.pad_friction_loss.intensity"]
    reqs = ["displ", "slip", "general"]
    assert list(rows[0]) == ["scenario", *faults, *(f"{r}.check" for r in reqs), *(f"{r}.margin" for r in reqs), "status", "reason"]
    grid = {r["scenario"]: r for r in rows if r["scenario"].startswith("s")}
    assert sorted(grid) == [f"s{i:06d}" for i in range(13)]
    assert all(r["status"] == "ok" for r in rows)
    # the ids the guide names
    assert all(float(grid["s000000"][f]) == 0 for f in faults) and all(grid["s000000"][f"{r}.check"] == "1" for r in reqs)
    assert float(grid["s000004"]["leakage1.intensity"]) == 1 and float(grid["s000007"]["car.mu.intensity"]) == 0.75
    assert grid["s000004"]["displ.check"] == grid["s000007"]["displ.check"] == "0"
    assert all(float(grid[f"s{9 + i:06d}"]["brake_fl.pad_friction_loss.intensity"]) == 0.25 * (i + 1) for i in range(4))
    crit = {(t["fault"], t["requirement"]): t["critical_intensity"] for t in rows_of(work / OUT / "sweep.thresholds.csv")}
    assert float(crit[("leakage1", "slip")]) < 0.05
    assert float(crit[("leakage1", "displ")]) == pytest.approx(0.14, abs=0.03)
    assert float(crit[("car.mu", "slip")]) == pytest.approx(0.23, abs=0.03)
    assert float(crit[("car.mu", "displ")]) == pytest.approx(0.58, abs=0.03)
    # scale 1 (all friction lost at 1); displ flips only when nearly all of it is gone
    assert float(crit[("brake_fl.pad_friction_loss", "slip")]) == pytest.approx(0.39, abs=0.03)
    assert float(crit[("brake_fl.pad_friction_loss", "displ")]) == pytest.approx(0.98, abs=0.03)
    manifest = json.loads((work / OUT / "sweep.manifest.json").read_text())
    assert manifest["model"]["path"].endswith("scaled.yaml")


def test_plot_writes_the_effects_and_the_trajectory(study):
    work, results = study
    written = results["plot"][0].stdout.split()
    stems = {"trajectory", *(f"effect_{c}.intensity" for c in ("leakage1", "car.mu", "brake_fl.pad_friction_loss"))}
    assert sorted(written) == sorted(f"{OUT}/sweep_plots/{s}.{ext}" for s in stems for ext in ("png", "svg"))
    for path in written:
        data = (work / path).read_bytes()
        if path.endswith(".png"):
            assert data[:8] == b"\x89PNG\r\n\x1a\n"
        else:
            assert etree.fromstring(data).tag.endswith("svg")
    svg = (work / OUT / "sweep_plots/trajectory.svg").read_text()
    assert "s000004 leakage1.intensity=1: violates displ" in svg and "nominal: fulfils all" in svg


def test_report_and_fmea(study):
    work, results = study
    page = (work / OUT / "report.html").read_text()
    assert page.startswith("<!DOCTYPE html>") or page.lower().startswith("<!doctype html>")
    # self-contained: nothing is fetched from elsewhere
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "<img" in page and "leakage1" in page
    lines = rows_of(work / OUT / "fmea.csv")
    pairs = {(ln["fault"], ln["requirement"]) for ln in lines}
    assert {("leakage1", "displ"), ("car.mu", "displ"), ("brake_fl.pad_friction_loss", "slip"),
            ("brake_fl.pad_friction_loss", "displ")} <= pairs
    assert {"effect", "severity", "occurrence", "detection", "action"} <= set(lines[0])


def test_trajectory_option_errors_are_located_and_write_nothing(study):
    work, _ = study
    table = str(work / OUT / "sweep.csv")
    cli = CliRunner()
    cases = [
        (["--trajectory", "car.x"], "X,Y or X,Y,YAW"),
        (["--trajectory", "car.x,car.y"], "--scenarios"),
        (["--trajectory", "car.x,car.q", "--scenarios", "s000004"], "no signal 'car.q'"),
        (["--trajectory", "car.x,car.y", "--scenarios", "s999999"], "no scenario 's999999'"),
    ]
    for extra, message in cases:
        res = cli.invoke(app, ["plot", table, "-o", str(work / "refused"), *extra])
        assert res.exit_code == 2 and message in res.stderr and res.stdout == "", (extra, res.stderr)
        assert "Traceback" not in res.stderr
    assert not (work / "refused").exists()
