"""The hostile-input corpus of ``tests/data/hostile/``: one parametrised test over its manifest.

Each case is a command line, run in-process in a copy of the folder (with the symlinks and hard
links the manifest names made there). It must exit with the manifest's code, print no traceback,
start its first stderr line with the manifest's position (``FILE:LINE:COL``, ``PATH:1:1`` for a
whole file, ``<option NAME>:1:COL`` for an option's value), and leave every file of the folder as
it was: no file changed, added or removed (a snapshot of the folder before and after).
"""

from __future__ import annotations

import hashlib
import os
import re
import shlex
import shutil
from pathlib import Path

import pytest
from ruamel.yaml import YAML
from typer.testing import CliRunner

from sra_aug.cli import app

HOSTILE = Path(__file__).parent / "data" / "hostile"
MANIFEST = YAML(typ="safe").load((HOSTILE / "manifest.yaml").read_text())
CASES = MANIFEST["cases"]
runner = CliRunner()
#: The first line of a message: located (``FILE:LINE:COL: ``), unlocated, or a failed simulation.
MESSAGE = re.compile(r"(<[^>]+>|[^\s:][^:]*):\d+:\d+: |error: |internal error: |simulation failed: ")


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """A copy of the corpus with its links; sweep manifests name the copy's model path."""
    copy = tmp_path_factory.mktemp("hostile") / "h"
    shutil.copytree(HOSTILE, copy, symlinks=True)
    for name, target in MANIFEST["links"]["symlink"].items():
        os.symlink(target, copy / name)
    for name, target in MANIFEST["links"]["hardlink"].items():
        os.link(copy / target, copy / name)
    for manifest in copy.glob("*.manifest.json"):
        manifest.write_text(manifest.read_text().replace("@HERE@", str(copy)))
    return copy


def snapshot(root: Path) -> dict[str, tuple]:
    """Every entry under ``root`` (hidden ones too): a link's target, a file's digest and mode."""
    entries: dict[str, tuple] = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            path = Path(dirpath) / name
            rel = str(path.relative_to(root))
            st = path.lstat()
            if path.is_symlink():
                entries[rel] = ("link", os.readlink(path))
            elif path.is_dir():
                entries[rel] = ("dir", st.st_mode)
            else:
                entries[rel] = ("file", st.st_mode, st.st_ino, hashlib.sha256(path.read_bytes()).hexdigest())
    return entries


def test_the_corpus_is_large_and_has_no_duplicate_case():
    runs = [c["run"] for c in CASES]
    assert len(runs) >= 150 and len(set(runs)) == len(runs)


@pytest.mark.parametrize("case", CASES, ids=[c["run"] for c in CASES])
def test_hostile_case(folder, case, monkeypatch, tmp_path):
    monkeypatch.chdir(folder)
    monkeypatch.setenv("SRA_LOG_DIR", str(tmp_path))  # an internal error's log lands outside the folder
    before = snapshot(folder)
    res = runner.invoke(app, shlex.split(case["run"]))
    assert res.exit_code == case["exit"], f"exit {res.exit_code}: {res.stderr}{res.stdout}"
    assert "Traceback" not in res.stderr
    message = next((line for line in res.stderr.splitlines() if MESSAGE.match(line)), "")  # after any progress
    assert re.match(case["at"] + ": ", message), res.stderr
    assert snapshot(folder) == before
