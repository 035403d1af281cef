"""The `sra` process ends without the interpreter's teardown (sra_aug.cli.process_end): the exit
status is the command's, atexit handlers still run, everything written to the standard streams
arrives (also through a pipe that is read to its end), and a thread still at work is waited for."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from sra_aug.cli.process_end import exit_status

MODEL = Path(__file__).resolve().parents[1] / "examples" / "models" / "rc_lowpass.yaml"

#: `sra ARGS` as the console script runs it, with an atexit handler and (argv[1] == "thread") a
#: non-daemon thread that finishes after the command
_MAIN = ("import atexit, sys, threading, time\nfrom sra_aug.cli import main\n"
         "atexit.register(lambda: print('atexit handler ran', file=sys.stderr))\n"
         "if sys.argv[1] == 'thread':\n"
         "    threading.Thread(target=lambda: (time.sleep(0.3), print('thread done', flush=True))).start()\n"
         "sys.argv = ['sra'] + sys.argv[2:]\nmain()")


def _sra(*args: str, thread: bool = False) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _MAIN, "thread" if thread else "-", *args],
                          capture_output=True, text=True, timeout=120)


def test_the_status_is_the_commands_and_the_streams_and_atexit_handlers_are_complete():
    ok = _sra("show", str(MODEL))
    assert ok.returncode == 0, ok.stderr
    assert "R1" in ok.stdout and "C1" in ok.stdout
    assert ok.stderr.endswith("atexit handler ran\n")
    bad = _sra("validate", str(MODEL.with_name("no-such-model.yaml")))
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    assert bad.stderr.endswith("atexit handler ran\n")
    usage = _sra("valdate")
    assert usage.returncode == 2 and "No such command" in usage.stderr


def test_a_thread_still_at_work_is_waited_for():
    done = _sra("validate", str(MODEL), thread=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[-1] == "thread done"


@pytest.mark.parametrize("code, status", [(None, 0), (0, 0), (3, 3), ("a message", 1)])
def test_the_exit_status_of_a_code_is_what_sys_exit_gives(code, status, capsys):
    assert exit_status(code) == status
    assert capsys.readouterr().err == ("a message\n" if isinstance(code, str) else "")
