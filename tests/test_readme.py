"""The README's usage examples run as a new user would paste them: every ``sra`` command of its
``bash`` blocks, in order, in one scratch folder holding the repository's examples.

Each must exit with the code the README gives it (a trailing ``# exit N``, else 0) and leave the
files it names. Left out, each for its reason: the install blocks (``pip install``, run by
``.ci/run``; with it the studio, a server), the Dask block (it needs a running cluster at a placeholder address) and the vehicle
study's section together with the opening one-liner (the same study, a minute of sweeping, which
tests/test_guide.py runs command by command from docs/guide.md).
"""

from __future__ import annotations

import re
import shutil
import tomllib
from pathlib import Path

from test_guide import guide_commands
from typer.testing import CliRunner

from sra_aug.cli import app

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
SKIPPED_SECTIONS = ("Running a sweep on a Dask cluster", "The vehicle double-lane-change study")


def usage_blocks(text: str) -> str:
    """The README's ``bash`` blocks that are run, as the text of those blocks only."""
    kept = []
    for section in re.split(r"^#+ ", text, flags=re.M):
        heading = section.splitlines()[0] if section else ""
        if heading.startswith(SKIPPED_SECTIONS):
            continue
        for block in re.findall(r"^```bash\n(.*?)^```", section, flags=re.S | re.M):
            if "pip install" not in block:
                kept.append(f"```bash\n{block}```\n")
    return "".join(kept)


COMMANDS = guide_commands(usage_blocks(README))


def test_every_usage_section_is_run():
    names = [argv[0] for argv, _ in COMMANDS]
    for command in ("validate", "show", "convert", "ssp", "library", "rules", "augment", "diff", "faults", "set",
                    "scale", "check", "sweep", "plot", "report", "fmea"):
        assert command in names, command
    assert len(COMMANDS) >= 25


def test_the_readme_examples_run_in_order(tmp_path, monkeypatch):
    shutil.copytree(ROOT / "examples", tmp_path / "examples")
    for data in ("tests/data/rules/fig2", "tests/data/subsys", "tests/data/msl/Mechanics.Rotational.Examples.First"):
        shutil.copytree(ROOT / data, tmp_path / data)
    monkeypatch.chdir(tmp_path)
    cli = CliRunner()
    for argv, expected in COMMANDS:
        res = cli.invoke(app, argv)
        assert res.exit_code == expected, f"sra {' '.join(argv)}: exit {res.exit_code}\n{res.stderr}"
    for written in ("rc.xml", "rc.ssp", "rc.ssd", "rc.yaml", "augmented.yaml", "fig2.yaml", "diff.html", "aug.yaml",
                    "scenario.yaml", "scaled.yaml", "sweep.csv", "sweep.thresholds.csv", "report.html", "fmea.csv",
                    "first.csv", "first_aug.yaml", "first_sweep.csv"):
        assert (tmp_path / written).is_file(), written
    assert any((tmp_path / "sweep_plots").glob("*.svg"))


def test_the_licence_pyproject_names_is_there():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License") and "Permission is hereby granted" in text
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
