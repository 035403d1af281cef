"""The on-disk compile cache: a second compilation of a structure loads it (same code, same
results), a corrupt or tampered entry is ignored and rewritten, and the cache can be pointed
elsewhere (SRA_CACHE_DIR) or switched off (SRA_CACHE=off)."""

from __future__ import annotations

import base64
import json
import marshal
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim.compile import clear_cache, compile_model

RC = "examples/models/rc_lowpass.yaml"


@pytest.fixture
def cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("SRA_CACHE", "on")
    monkeypatch.setenv("SRA_CACHE_DIR", str(tmp_path))
    clear_cache()
    yield tmp_path
    clear_cache()


def fresh(model):
    clear_cache()  # the in-memory cache: what a new process starts with
    return compile_model(model)


def test_a_second_compilation_loads_the_entry_and_simulates_the_same(cache_dir):
    model = resolve(load(RC))
    first = fresh(model)
    (entry,) = cache_dir.glob("*.json")
    assert "disk_cache" not in first.structure.stats
    second = fresh(model)
    assert second.cache_hit and second.structure.stats["disk_cache"] == 1
    assert second.structure.source == first.structure.source
    a, b = first.simulate(), second.simulate()
    np.testing.assert_array_equal(a.time, b.time)
    np.testing.assert_array_equal(a["C1.v"], b["C1.v"])
    # the stages are rebuilt from the model on demand
    assert second.emit("blt") == first.emit("blt")
    assert not [p for p in cache_dir.iterdir() if p.suffix != ".json"]  # no temporary file left
    assert json.loads(entry.read_text())["format"] == "sra-compile-cache"


@pytest.mark.parametrize("damage", ["garbage", "tampered", "tampered_code", "other_version", "not_text"])
def test_a_damaged_entry_is_ignored_and_replaced(cache_dir, damage):
    model = resolve(load(RC))
    first = fresh(model)
    (entry,) = cache_dir.glob("*.json")
    if damage == "garbage":
        entry.write_bytes(b"\x80not json{")
    else:
        data = json.loads(entry.read_text())
        if damage == "tampered":  # the source no longer matches its checksum
            data["fields"]["source"] += "\nraise SystemExit('never run')\n"
        elif damage == "tampered_code":  # another code object than the one checksummed
            code = marshal.dumps(compile("raise SystemExit('never run')", "<x>", "exec"))
            data["fields"]["code"] = base64.b64encode(code).decode()
        elif damage == "not_text":  # a source that is no string
            data["fields"]["source"] = 5
        else:
            data["version"] = -1
        entry.write_text(json.dumps(data))
    again = fresh(model)
    assert not again.cache_hit and "disk_cache" not in again.structure.stats
    assert again.structure.source == first.structure.source
    assert fresh(model).structure.stats.get("disk_cache") == 1  # rewritten, readable again


def test_off_writes_nothing(cache_dir, monkeypatch):
    monkeypatch.setenv("SRA_CACHE", "off")
    fresh(resolve(load(RC)))
    assert not list(cache_dir.iterdir())


def test_the_sra_command_uses_the_cache(tmp_path):
    env = {**os.environ, "SRA_CACHE_DIR": str(tmp_path / "c")}
    env.pop("SRA_CACHE", None)
    sra = str(Path(sys.executable).parent / "sra")
    done = subprocess.run([sra, "simulate", RC, "--json"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert len(list((tmp_path / "c").glob("*.json"))) == 1


def test_a_cache_folder_that_cannot_be_written_does_not_fail_the_command(tmp_path):
    """A file where the cache folder should be: the entry is not written, the run succeeds."""
    blocked = tmp_path / "c"
    blocked.write_text("")
    env = {**os.environ, "SRA_CACHE_DIR": str(blocked), "SRA_CACHE": "on"}
    sra = str(Path(sys.executable).parent / "sra")
    done = subprocess.run([sra, "simulate", RC, "--json"], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["status"] == "ok" and blocked.read_text() == ""
