"""Start-up of the `sra` command (issue 18): what each one-shot command imports, read from
``sys.modules`` of a fresh interpreter (no timings). `sra --help` and `sra validate` load no
numerical, plotting, XML or parallel stack; a warm CVODE run of the vehicle loads neither
scipy.optimize nor scipy.integrate nor scipy.linalg."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

MODELS = Path(__file__).resolve().parents[1] / "examples" / "models"

#: run `sra ARGS` in this interpreter, then print the modules of WATCH that it loaded
_RUN = ("import sys, json\nfrom sra_aug.cli import run\nwatch = json.loads(sys.argv[2])\n"
        "assert run(['sra'] + json.loads(sys.argv[1])) == 0\n"
        "print(json.dumps([m for m in watch if m in sys.modules]))")

HEAVY = ["numpy", "scipy", "sksundae", "ruamel.yaml", "lxml.etree", "dask", "matplotlib", "pymoca", "rich",
         "sra_aug.sim", "sra_aug.scenario"]


def _loaded(args: list[str], watch: list[str], env: dict | None = None) -> list[str]:
    done = subprocess.run([sys.executable, "-c", _RUN, json.dumps(args), json.dumps(watch)], capture_output=True,
                          text=True, env=env)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


def test_help_and_validate_load_no_heavy_module():
    assert _loaded(["--help"], HEAVY) == []
    assert _loaded(["validate", str(MODELS / "vehicle_dlc.yaml")], HEAVY) == []


def test_a_warm_cvode_run_loads_no_scipy_optimize_integrate_or_linalg(tmp_path):
    env = {**os.environ, "SRA_CACHE_DIR": str(tmp_path), "SRA_CACHE": "on"}
    watch = ["scipy.optimize", "scipy.integrate", "scipy.linalg", "scipy.sparse.csgraph", "sksundae.cvode"]
    args = ["simulate", str(MODELS / "vehicle_dlc.yaml"), "--json"]
    _loaded(args, [], env)  # cold: compiles, computes the band order, writes both entries
    assert _loaded(args, watch, env) == ["sksundae.cvode"]

