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


def _only_the_named(whole, argv: list[str]):
    """The app with only the command or group that ``argv`` names (the whole app where it names
    none: options first, a typo, no command). Typer builds the parameters of every command
    before it runs one (40 ms of each `sra validate`); click dispatches to the named one alone,
    so its parsing, help and errors are the same."""
    import copy

    if not isinstance(whole, typer.Typer) or len(argv) < 2:
        return whole
    commands = [c for c in whole.registered_commands
                if (c.name or typer.main.get_command_name(c.callback.__name__)) == argv[1]]
    groups = [g for g in whole.registered_groups if g.name == argv[1]]
    if not commands and not groups:
        return whole
    one = copy.copy(whole)
    one.registered_commands, one.registered_groups = commands, groups
    return one


def main() -> None:
    """Console-script entry point: run the command, then end the process without the
    interpreter's teardown (:mod:`sra_aug.cli.process_end`)."""
    from sra_aug.cli.process_end import end_process

    end_process(run(sys.argv))


def run(argv: list[str]) -> int:
    """Run the command that ``argv`` names; its exit status (internal errors 4, the traceback
    in a log file)."""
    import os

    from sra_aug.cli.process_end import exit_status

    os.environ.setdefault("SRA_CACHE", "on")  # one-shot processes reuse compilations (sra_aug.sim.cache)
    # pydantic's plugin discovery scans every installed distribution's entry points at the first
    # model it builds (20 ms of each `sra validate`); the command uses no pydantic plugin
    os.environ.setdefault("PYDANTIC_DISABLE_PLUGINS", "1")
    command = _only_the_named(app, argv)
    if command is not app:  # a command runs (not the app's own help): its parameters are coerced by pydantic
        from sra_aug.import_window import pydantic_plugin_loader

        pydantic_plugin_loader()
    try:
        command(args=argv[1:], prog_name="sra")
    except SystemExit as done:
        return exit_status(done.code)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as err:  # last line of defence: a bug outside a command, reported briefly
        return report_bug(err)
    return 0
