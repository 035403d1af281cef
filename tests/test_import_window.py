"""pydantic's plugin loader loaded without importlib.metadata (sra_aug.import_window): the
stand-in is gone after the import, models validate, plugins disabled scan nothing, plugins
enabled scan the real entry points, and a later ``import importlib.metadata`` is the real module;
an ``sra validate`` process loads no importlib.metadata."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_LOADER = r"""
import os, sys
from sra_aug import import_window
import_window.pydantic_plugin_loader()
assert "importlib.metadata" not in sys.modules, "stand-in left or real module loaded"
assert "metadata" not in vars(sys.modules["importlib"])
import pydantic.plugin._loader as loader
assert loader.entry_points is import_window.entry_points
from pydantic import BaseModel
class Pump(BaseModel):
    flow: float
    name: str
assert Pump.model_validate({"flow": "2.5", "name": "p1"}).flow == 2.5
try:
    Pump.model_validate({"flow": "fast", "name": "p1"})
except Exception as err:
    assert "flow" in str(err)
else:
    raise AssertionError("a bad value validated")
if os.environ.get("PYDANTIC_DISABLE_PLUGINS"):
    assert "importlib.metadata" not in sys.modules, "plugins disabled: no scan"
else:
    assert "importlib.metadata" in sys.modules, "plugins enabled: the real entry points scanned"
import importlib.metadata
assert not isinstance(importlib.metadata, import_window.StandIn) and callable(importlib.metadata.version)
assert importlib.metadata.version("pydantic")
print("ok")
"""


def _python(code: str, **env: str) -> subprocess.CompletedProcess:
    base = {k: v for k, v in os.environ.items() if k != "PYDANTIC_DISABLE_PLUGINS"}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env={**base, **env}, cwd=ROOT)


def test_plugins_disabled_the_loader_never_loads_importlib_metadata():
    done = _python(_LOADER, PYDANTIC_DISABLE_PLUGINS="1")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


def test_plugins_enabled_the_loader_scans_the_real_entry_points():
    done = _python(_LOADER)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


def test_an_sra_validate_process_loads_no_importlib_metadata():
    code = ("import sys\nfrom sra_aug.cli import run\n"
            "assert run(['sra', 'validate', 'examples/models/vehicle_dlc.yaml']) == 0\n"
            "print('importlib.metadata' in sys.modules)")
    done = _python(code)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "False"
