"""The `sra` command line: a thin typer app that parses, calls the library and maps errors.

Exit codes: 0 ok; 1 a requirement violated (or a comparison outside its tolerance); 2 bad input
or usage; 3 a simulation failed; 4 an internal error. ``--json`` puts only JSON on stdout;
messages and progress go to stderr. Each command group lives in its own module below and
registers itself on :data:`app`; heavy imports happen inside the commands.
"""

from __future__ import annotations

import sys

import typer

from sra_aug.cli.common import app, report_bug

# Command modules register their commands on `app` at import (one line per module).
from sra_aug.cli import model_cmds  # noqa: F401,E402  validate, show, convert, library
from sra_aug.cli import sweep_cmds  # noqa: F401,E402  sweep, plot, report, fmea
from sra_aug.cli import check_cmds  # noqa: F401,E402  check
from sra_aug.cli import fault_cmds  # noqa: F401,E402  faults, set
from sra_aug.cli import augment_cmds  # noqa: F401,E402  augment, rules, diff
from sra_aug.cli import sim_cmds  # noqa: F401,E402  simulate, compile, compare
from sra_aug.cli import ssp_cmds  # noqa: F401,E402  ssp export
from sra_aug.cli import scale_cmds  # noqa: F401,E402  scale
from sra_aug.cli import studio_cmds  # noqa: F401,E402  studio
from sra_aug.cli import tyre_cmds  # noqa: F401,E402  tyre


def main() -> None:
    """Console-script entry point: run the app; internal errors exit 4, the traceback in a log file."""
    import os

    os.environ.setdefault("SRA_CACHE", "on")  # one-shot processes reuse compilations (sra_aug.sim.cache)
    # pydantic's plugin discovery scans every installed distribution's entry points at the first
    # model it builds (20 ms of each `sra validate`); the command uses no pydantic plugin
    os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "1")
    try:
        app()
    except SystemExit:
        raise
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except Exception as err:  # last line of defence: a bug outside a command, reported briefly
        sys.exit(report_bug(err))
